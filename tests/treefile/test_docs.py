"""Every tree example in docs/trees.md loads (with the real node types and the shipped cell's robots).

A fenced ```yaml or ```xml block whose first line is ``# file: NAME [library] [set: a=1,b=2]`` (or
``<!-- file: ... -->``) is saved as NAME; every block that is not a library is then loaded with its
``set:`` overrides, the shipped trees/ folder serving as include search path.
"""

import re
from pathlib import Path

import py_trees
import pytest

from bt_disasm.treefile import load_tree
from bt_disasm.treefile.plugins import extended_registry

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "trees.md"
BLOCK = re.compile(r"```(yaml|xml)\n(.*?)```", re.S)
HEADER = re.compile(r"^(?:#|<!--)\s*file:\s*(\S+)(.*?)(?:-->)?\s*$")
ROBOTS = ["ur10_1", "ur10_2"]


def examples() -> list[tuple[str, str, dict[str, str], bool]]:
    found = []
    for lang, body in BLOCK.findall(DOC.read_text()):
        m = HEADER.match(body.split("\n", 1)[0])
        assert m, f"a {lang} example without a `file:` line:\n{body}"
        name, rest = m.group(1), m.group(2)
        overrides = {}
        if "set:" in rest:
            pairs = rest.split("set:", 1)[1].strip().split(",")
            overrides = dict(p.split("=", 1) for p in pairs)
        found.append((name, body, overrides, "library" in rest.split("set:")[0]))
    return found


EXAMPLES = examples()


def test_the_doc_has_examples_of_every_feature():
    names = {name for name, *_ in EXAMPLES}
    assert len(EXAMPLES) >= 10
    assert {"decorators.yaml", "conditions.yaml", "subtrees.yaml", "per_robot.yaml", "parameters.yaml",
            "worker.xml", "uses_library.yaml"} <= names


@pytest.mark.parametrize("name, body, overrides, library", EXAMPLES, ids=[e[0] for e in EXAMPLES])
def test_doc_example_loads(tmp_path, name, body, overrides, library):
    for other, text, _, _ in EXAMPLES:
        (tmp_path / other).write_text(text)
    if library:
        pytest.skip("included by another example")
    py_trees.blackboard.Blackboard.clear()
    root = load_tree(tmp_path / name, ROBOTS, extended_registry(entry_points=False), overrides=overrides,
                     search_paths=[ROOT / "trees"])
    assert isinstance(root, py_trees.behaviour.Behaviour)
