"""Cell and pack files checked like tree files: the corpus of broken files in tests/data/bad_cells and bad_packs,
each error at its line with its message, all of a file's errors at once; and the shipped and generated files
passing the same checks."""

from __future__ import annotations

import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bt_disasm.config import load_cell
from bt_disasm.validation import InputError, cell_pack_warnings, check_together, load_inputs, load_pack_checked
from bt_disasm.validation.source import parse_yaml

DATA = Path(__file__).parent / "data"
BAD_CELLS = sorted((DATA / "bad_cells").glob("*.yaml"))
BAD_PACKS = sorted((DATA / "bad_packs").glob("*.yaml"))
EXPECT = re.compile(rb"^\s*# expect: (.*)$")


def expectations(path: Path) -> list[tuple[int, str]]:
    """(line, text) for each `# expect: TEXT` comment: the error is on the next line that is no such comment."""
    lines = path.read_bytes().split(b"\n")
    out, pending = [], []
    for i, line in enumerate(lines, 1):
        m = EXPECT.match(line)
        if m:
            pending.append(m.group(1).decode().strip())
        elif pending:
            out += [(i, text) for text in pending]
            pending = []
    assert not pending, f"{path}: an # expect: comment at the end of the file"
    return out


def corpus_mismatches(path: Path, errors) -> list[str]:
    """How the errors reported for a corpus file differ from its `# expect:` comments (empty: they agree)."""
    want = expectations(path)
    if not want:
        return [f"{path} expects nothing"]
    got = [(d.line, str(d)) for d in errors if Path(d.file).resolve() == path.resolve()]
    out = [f"an error in another file: {d}" for d in errors if Path(d.file).resolve() != path.resolve()]
    out += [f"{path.name}:{line}: no error with {text!r}; got {got}" for line, text in want
            if not any(gl == line and text in g for gl, g in got)]
    if len(got) != len(want):
        out.append(f"{path.name}: {len(got)} errors for {len(want)} expected: {got}")
    out += [f"not FILE:LINE:COL: error: {text}" for _, text in got if not re.match(rf"^{re.escape(str(path))}:\d+:\d+: error: ", text)]
    return out


@pytest.mark.parametrize("path", BAD_CELLS, ids=lambda p: p.stem)
def test_every_broken_cell_is_refused_at_its_lines(path):
    _, _, errors = load_inputs(path, "nissan_env200")
    assert corpus_mismatches(path, errors) == []


@pytest.mark.parametrize("path", BAD_PACKS, ids=lambda p: p.stem)
def test_every_broken_pack_is_refused_at_its_lines(path):
    _, _, errors = load_inputs("ur10_x2", path)
    assert corpus_mismatches(path, errors) == []


def test_the_corpus_covers_the_issue_cases():
    assert len(BAD_CELLS) >= 10 and len(BAD_PACKS) >= 10
    texts = " ".join(t for p in BAD_CELLS + BAD_PACKS for _, t in expectations(p))
    for needle in ("did you mean", "duplicate key", "got a boolean", "should be > 0", "finite", "not UTF-8",
                   "overlap", "reaches", "floats", "below the tray floor", "cycle", "no robot has a bin", "not one of"):
        assert needle in texts, needle


def test_a_tree_naming_a_robot_the_cell_lacks_is_refused(tmp_path):
    tree = tmp_path / "t.yaml"
    tree.write_text("trees:\n  Main:\n    Sequence:\n      children:\n        - Perceive: {robot: ur10_3}\n")
    done = subprocess.run([sys.executable, "-m", "bt_disasm", "validate", "--cell", "ur10_x2", "--pack", "nissan_env200", str(tree)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done.stdout + done.stderr
    assert f"{tree}:5:22: error: robot 'ur10_3' is not in the cell" in done.stderr


def test_validate_prints_everything_at_once_fast_and_without_a_traceback():
    cell, pack = DATA / "bad_cells" / "ranges.yaml", DATA / "bad_packs" / "sizes_and_positions.yaml"
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "bt_disasm", "validate", "--cell", str(cell), "--pack", str(pack), "disassembly"],
                          capture_output=True, text=True, timeout=120)
    elapsed = time.perf_counter() - t0
    assert done.returncode == 2
    assert "Traceback" not in done.stderr + done.stdout
    lines = [x for x in done.stderr.splitlines() if ": error: " in x]
    assert len(lines) == len(expectations(cell)) + len(expectations(pack))
    assert "disassembly.yaml: ok" in done.stdout  # the tree is checked against the robots the cell names
    assert elapsed < 15  # a few seconds at most, most of it Python's start on a loaded machine


def test_a_duplicate_key_in_a_tree_file_is_an_error(tmp_path):
    tree = tmp_path / "t.yaml"
    tree.write_text("trees:\n  Main:\n    WaitSim: {seconds: 1, seconds: 2}\n")
    done = subprocess.run([sys.executable, "-m", "bt_disasm", "validate", str(tree)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and f"{tree}:3:27: error: duplicate key 'seconds'" in done.stderr
    assert done.stderr.count(": error: ") == 1


def test_a_tree_file_that_is_not_utf8_is_named_at_the_bad_byte(tmp_path):
    tree = tmp_path / "t.yaml"
    tree.write_bytes(b"trees:\n  Main:\n    WaitSim: {seconds: 1}  # \xff\n")
    done = subprocess.run([sys.executable, "-m", "bt_disasm", "validate", str(tree)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and f"{tree}:3:30: error: the file is not UTF-8 text: byte 0xFF" in done.stderr


@pytest.mark.parametrize("cell", ["ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4"])
def test_shipped_cells_and_packs_pass(cell):
    c = load_cell(cell)
    for pack in ("nissan_env200", str(DATA / "wide_tray_deadlock.yaml")):
        assert check_together(c, load_pack_checked(pack)) == []


def test_generated_packs_pass_the_validator_in_every_shipped_cell():
    cells = [load_cell(c) for c in ("ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4")]
    for seed in range(100, 150):
        pack = load_pack_checked(f"generated:{seed}")
        for c in cells:
            assert check_together(c, pack) == [], (seed, c.name)


def test_errors_in_a_generated_pack_point_at_the_generated_text():
    src = parse_yaml("a: 1\na: 2\n", "generated:7")
    assert [str(d) for d in src.errors] == ["generated:7:2:1: error: duplicate key 'a' (hint: first given at line 1)"]


def test_input_error_is_a_config_error_with_every_diagnostic():
    with pytest.raises(InputError) as e:
        load_cell(DATA / "bad_cells" / "ranges.yaml")
    assert len(e.value.errors) == len(expectations(DATA / "bad_cells" / "ranges.yaml"))
    assert str(e.value).count(": error: ") == len(e.value.errors)


def test_a_zone_the_tree_reserves_must_be_in_the_pack(capsys):
    from bt_disasm.cli import main

    code = main(["validate", "--pack", str(DATA / "wide_tray_deadlock.yaml"), "trees/paper_alternating.yaml"])
    err = capsys.readouterr().err
    assert code == 2 and "paper_alternating.yaml:13:39: error: zone 'pack' is not in pack wide_tray_deadlock" in err
    assert err.count(": error: ") == 1  # once, though PerRobot makes one SubTree per robot
    assert main(["validate", "--pack", "nissan_env200", "trees/paper_alternating.yaml"]) == 0


@pytest.mark.parametrize("argv, message", [
    (["--pack", "generated:abc"], "generated:abc:1:1: error: 'generated:abc': a generated pack is named generated:SEED"),
    (["--pack", "generated:-5"], "the SEED of generated:SEED is a whole number >= 0"),
    (["--cell", "no_such_cell"], "no cell file or shipped name 'no_such_cell'"),
    (["--groot2", "99999"], "error: --groot2 99999: a port is 1-65534"),
], ids=["generated-abc", "generated-neg", "no-cell", "groot2-port"])
def test_run_refuses_unusable_names_before_the_run(argv, message, capsys):
    from bt_disasm.cli import main

    assert main(["run", "--perception", "oracle", "--no-rrd", "--quiet", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_input_and_tree_file_errors_cross_process_boundaries_whole():
    """An episode that fails in a worker process (bench's pool, Ray) reaches the parent with every diagnostic:
    these errors are built from their diagnostics, which ``pickle`` did not pass to them (the pool broke)."""
    import pickle

    from bt_disasm.executor import RunOptions, run_episode
    from bt_disasm.treefile.diagnostics import Diagnostic, Location, TreeFileError

    cell = Path(__file__).parent / "data" / "user_cells" / "turned_x2.yaml"
    with pytest.raises(InputError) as info:
        run_episode(RunOptions(cell=str(cell), pack="generated:210"))  # the turned cell's bin lies under this tray
    again = pickle.loads(pickle.dumps(info.value))
    assert type(again) is InputError and again.errors == info.value.errors and str(again) == str(info.value)
    assert re.search(r"turned_x2\.yaml:\d+:\d+: error: the tray overlaps", str(again))
    tree = TreeFileError([Diagnostic.at(Location("t.yaml", 3, 5), "no such node 'Sequnce'", "did you mean 'Sequence'?")])
    again = pickle.loads(pickle.dumps(tree))
    assert again.errors == tree.errors and str(again) == str(tree)


def test_objects_no_home_view_sees_are_warned_of_at_a_home_posture_with_the_pan_that_sees_them(tmp_path):
    aimed = DATA / "user_cells" / "side_by_side_x2.yaml"
    c, p, errors = load_inputs(aimed, "nissan_env200")
    assert errors == [] and cell_pack_warnings(c, p) == []
    # the same cell with the shipped home posture, as a user copies it: both cameras look past the pack
    lines = aimed.read_text().splitlines()
    homes = [i for i, line in enumerate(lines) if "home_q:" in line]
    for i in homes:
        lines[i] = re.sub(r"\[[0-9.]+,", "[2.4593,", lines[i])
    copied = tmp_path / "copied.yaml"
    copied.write_text("\n".join(lines) + "\n")
    done = subprocess.run([sys.executable, "-m", "bt_disasm", "validate", "--cell", str(copied), "--pack", "nissan_env200"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr  # a warning refuses nothing
    (warning,) = [x for x in done.stderr.splitlines() if ": warning: " in x]
    assert warning.startswith(f"{copied}:{homes[0] + 1}:")  # at the home posture of the robot that sees least
    assert "2 of the 24 objects of pack nissan_env200 lie outside every robot's camera view from home" in warning
    pans = re.findall(r"(ur10_\d) sees \d+ of the 24; with home_q\[0\] ([0-9.]+) it would see 24", warning)
    assert [r for r, _ in pans] == ["ur10_1", "ur10_2"]
    for i, (_, q0) in zip(homes, pans):  # the pans the hint gives see every object
        lines[i] = re.sub(r"\[[0-9.]+,", f"[{q0},", lines[i])
    copied.write_text("\n".join(lines) + "\n")
    c, p, errors = load_inputs(copied, "nissan_env200")
    assert errors == [] and cell_pack_warnings(c, p) == []


def test_shipped_cells_see_every_object_from_home():
    packs = [load_pack_checked(p) for p in ("nissan_env200", str(DATA / "wide_tray_deadlock.yaml"), "generated:101")]
    for cell in ("ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4"):
        c = load_cell(cell)
        for pack in packs:
            assert cell_pack_warnings(c, pack) == [], (cell, pack.name)


def test_a_tree_for_several_robots_without_a_yield_node_is_warned_of():
    from bt_disasm.resources import resolve_named
    from bt_disasm.treefile import build_tree, parse_tree_file
    from bt_disasm.treefile.plugins import extended_registry
    from bt_disasm.treefile.validate import tree_warnings

    simple = DATA / "user_trees" / "simple.yaml"
    (warning,) = tree_warnings(parse_tree_file(simple, ["ur10_1", "ur10_2"]))
    assert str(warning).startswith(f"{simple}:7:3: warning: no node of this tree obeys the coordinator's order to yield")
    assert "wait until the watchdog ends the run" in str(warning)
    doc = parse_tree_file(simple, ["ur10_1", "ur10_2"])
    build_tree(doc, extended_registry(entry_points=False))  # what a run builds: the default yield guard goes in
    (warning,) = tree_warnings(doc)
    assert str(warning).startswith(f"{simple}:7:3: warning: no node of this tree obeys the coordinator's order to yield")
    assert "the subtrees of ur10_1, ur10_2 run under the default yield guard" in str(warning)
    assert tree_warnings(parse_tree_file(simple, ["ur10_1"])) == []  # one robot blocks nobody
    for shipped in ("disassembly", "paper_alternating"):
        assert tree_warnings(parse_tree_file(resolve_named(shipped, "trees"), ["ur10_1", "ur10_2", "ur10_3"])) == []
    done = subprocess.run([sys.executable, "-m", "bt_disasm", "validate", str(simple)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stderr.count(": warning: ") == 1 and ": ok (tree 'Main'" in done.stdout


def test_a_class_learned_perception_cannot_tell_is_refused_unless_the_run_looks_with_the_oracle(tmp_path):
    # a bus bar in a cell with a bin for it: with the cell's learned perception the run ended SUCCESS with the
    # bar in a cable bin; the network has no output for the class
    cell = tmp_path / "busbar_x2.yaml"
    cell.write_text((Path(__file__).parents[1] / "assets" / "cells" / "ur10_x2.yaml").read_text().replace(
        "bins:", "bins:\n  - {name: bar_bin_1, class: bus_bar, robot: ur10_1, center: [-1.05, -0.25], size: [0.30, 0.30, 0.10]}", 1))
    pack = tmp_path / "busbar.yaml"
    pack.write_text("name: busbar\nclasses: [leaf_cell, bus_bar]\ntray: {outer: [0.60, 0.44, 0.12], wall: 0.01, floor: 0.01}\nobjects:\n"
                    "  - {name: Lone, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.0, 0.0, 0.015], mass: 0.2}\n"
                    "  - {name: Bar, class: bus_bar, size: [0.20, 0.03, 0.005], xyz: [0.0, 0.12, 0.0125], mass: 0.1}\n")
    _, _, errors = load_inputs(cell, pack)
    (e,) = errors
    assert str(e).startswith(f"{pack}:6:") and "learned perception knows no class 'bus_bar' (1 object: Bar)" in str(e)
    assert "--perception oracle" in str(e)
    assert load_inputs(cell, pack, "oracle")[2] == []
