"""Property: however a valid tree file is mangled, the loader builds a tree or raises TreeFileError
with a location; nothing else escapes (no KeyError, AssertionError, YAML or expat exception ...).

Stronger than "nothing escapes" (build_tree wraps py_trees' own failures in a TreeFileError anyway):
every rejection must be one that *validation* predicted, at a real file position, never the
catch-all "py_trees could not build tree". Seeds are the small files under seeds/ (YAML including
YAML, XML including YAML); 2,000+ examples in all, with a fixed database-free profile so the run is
deterministic in CI.
"""

import os
import re
import tempfile
from pathlib import Path

import py_trees
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from bt_disasm.treefile import TreeFileError, load_tree
from bt_disasm.treefile.plugins import extended_registry

SEEDS = Path(__file__).with_name("seeds")
ROBOTS = ["ur10_1", "ur10_2"]
REGISTRY = extended_registry(entry_points=False)
# What a careless edit puts in: names (node types, attributes, tree IDs), values, and syntax.
WORDS = [
    "Sequence", "Selector", "Parallel", "Retry", "Inverter", "SubTree", "PerRobot", "Compare", "SimTimeout",
    "WaitSim", "PlanMove", "Perceive", "Worker", "Move", "Main", "children", "child", "name", "ID", "_ports",
    "memory", "policy", "num_failures", "seconds", "duration", "robot", "target", "op", "expected", "include",
    "main_tree_to_execute", "sequence", "Repeat", "OneShot", "Timeout", "Drop", "x",
]
VALUES = [
    "{target}", "{pause}", "{tries}", "{robot}", "{/x}", "{a}{b}", "{", "}", "", "null", "true", "false", "-1", "0",
    "0.5", "1e9", "abc", "ur10_1", "success_on_all", "success_on_selected", "ON_COMPLETION", ">=", "=~",
    "library.yaml", "main.yaml", "main.xml", "__const_x", "a__DOT__b", "é", "[1, 2]", "{a: 1}",
]
SYNTAX = ["{", "}", "[", "]", ":", "- ", ",", '"', "'", "<", ">", "/>", "</Sequence>", "=", "&", "#", "\t", "  ",
          "\x00", "!!python/object:os.system", "*alias", "&anchor "]
# Mostly edits that keep the file parseable, so that validation (not just the parser) is exercised.
MUTATIONS = (["rename"] * 4 + ["revalue"] * 4 + ["delete_line", "duplicate_line", "swap_lines", "indent"] * 2
             + ["insert", "delete_span", "truncate"])
NAME_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
VALUE_RE = re.compile(r'(?<=: )[^,{}\[\]\n#]+|(?<==")[^"]*|(?<=: ")[^"]*')


def _replace_match(draw: st.DrawFn, line: str, pattern: re.Pattern[str], choices: list[str]) -> str:
    spans = [m.span() for m in pattern.finditer(line)]
    if not spans:
        return line
    start, end = draw(st.sampled_from(spans))
    return line[:start] + draw(st.sampled_from(choices)) + line[end:]


@st.composite
def mutated(draw: st.DrawFn, text: str) -> str:
    lines = text.split("\n")
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(MUTATIONS))
        i = draw(st.integers(0, max(len(lines) - 1, 0)))
        if kind == "rename":
            lines[i] = _replace_match(draw, lines[i], NAME_RE, WORDS)
        elif kind == "revalue":
            lines[i] = _replace_match(draw, lines[i], VALUE_RE, VALUES)
        elif kind == "delete_line" and len(lines) > 1:
            del lines[i]
        elif kind == "duplicate_line":
            lines.insert(i, lines[i])
        elif kind == "swap_lines" and i + 1 < len(lines):
            lines[i], lines[i + 1] = lines[i + 1], lines[i]
        elif kind == "indent":
            delta = draw(st.sampled_from([-4, -2, -1, 1, 2, 4]))
            lines[i] = " " * delta + lines[i] if delta > 0 else lines[i][-delta:]
        else:
            flat = "\n".join(lines)
            at = draw(st.integers(0, len(flat)))
            if kind == "insert":
                flat = flat[:at] + draw(st.sampled_from(SYNTAX + VALUES)) + flat[at:]
            elif kind == "delete_span":
                flat = flat[:at] + flat[at + draw(st.integers(1, 12)):]
            else:
                flat = flat[:at]
            lines = flat.split("\n")
    return "\n".join(lines)


@pytest.fixture(scope="module")
def workdir():
    """A copy of the seeds: the mutant replaces one file, the others stay valid for its includes."""
    with tempfile.TemporaryDirectory() as d:
        for seed in SEEDS.iterdir():
            (Path(d) / seed.name).write_text(seed.read_text())
        yield Path(d)


def check_loads_or_reports(path: Path) -> str:
    """"built" or "rejected"; anything else escaping the loader fails the test."""
    py_trees.blackboard.Blackboard.clear()
    try:
        root = load_tree(path, ROBOTS, REGISTRY)
    except TreeFileError as e:
        assert e.errors, "a TreeFileError must carry diagnostics"
        event(f"rejected: {e.errors[0].message.split(':')[0].split(chr(39))[0].strip()}")
        for d in e.errors:
            assert os.path.exists(d.file), f"diagnostic without a real file: {d}"
            assert d.line >= 1 and d.col >= 1, f"diagnostic without a position: {d}"
            assert "py_trees could not build" not in d.message, f"validation missed a problem: {d}"
        return "rejected"
    assert isinstance(root, py_trees.behaviour.Behaviour)
    event("built")
    return "built"


def _run(workdir: Path, name: str, text: str) -> str:
    target = workdir / name
    original = (SEEDS / name).read_text()
    target.write_text(text, encoding="utf-8", errors="surrogateescape")
    try:
        return check_loads_or_reports(workdir / ("main.xml" if name == "main.xml" else "main.yaml"))
    finally:
        target.write_text(original)


PROFILE = settings(max_examples=700, deadline=None, database=None, derandomize=True,
                   suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


@PROFILE
@given(text=mutated((SEEDS / "main.yaml").read_text()))
def test_mutated_yaml_main_file(workdir, text):
    assert _run(workdir, "main.yaml", text) in ("built", "rejected")


@PROFILE
@given(text=mutated((SEEDS / "library.yaml").read_text()))
def test_mutated_included_yaml_file(workdir, text):
    assert _run(workdir, "library.yaml", text) in ("built", "rejected")


@PROFILE
@given(text=mutated((SEEDS / "main.xml").read_text()))
def test_mutated_xml_file(workdir, text):
    assert _run(workdir, "main.xml", text) in ("built", "rejected")


@pytest.mark.parametrize("name", ["main.yaml", "main.xml"])
def test_seeds_are_valid(name):
    py_trees.blackboard.Blackboard.clear()
    assert isinstance(load_tree(SEEDS / name, ROBOTS, REGISTRY), py_trees.behaviour.Behaviour)
