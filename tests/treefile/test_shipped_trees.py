"""Every shipped tree file loads for the shipped cells, and a broken file is rejected with its line."""

from pathlib import Path

import py_trees
import pytest

import bt_disasm.behaviours as behaviours
from bt_disasm.cli import main
from bt_disasm.treefile import TreeFileError, load_tree

TREES = sorted(Path(__file__).resolve().parents[2].joinpath("trees").glob("*.yaml"))
MAIN_TREES = [t for t in TREES if t.name != "robot_worker.yaml"]


@pytest.mark.parametrize("path", MAIN_TREES, ids=lambda p: p.name)
def test_shipped_tree_loads_with_one_worker_per_robot(path):
    root = load_tree(path, ["ur10_1", "ur10_2"], behaviours.registry())
    assert isinstance(root, py_trees.composites.Parallel)
    workers = [c.name for c in root.children]
    assert workers == ["robots.ur10_1.unless_down", "robots.ur10_2.unless_down"]
    kinds = {type(n).__name__ for n in root.iterate()}
    assert {"Perceive", "RankTargets", "ReserveZone", "PlanMove", "VacuumGrasp", "Drop"} <= kinds


def test_cli_rejects_a_broken_tree_with_its_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "trees:\n"
        "  Main:\n"
        "    Sequence:\n"
        "      children:\n"
        "        - Perceiv: {robot: ur10_1}\n"
    )
    code = main(["run", str(bad), "--no-rrd", "--quiet", "--report", str(tmp_path / "r.json")])
    err = capsys.readouterr().err
    assert code == 2
    assert f"{bad}:5:" in err and "Perceiv" in err and "Perceive" in err
    assert "Traceback" not in err
    with pytest.raises(TreeFileError):
        load_tree(bad, ["ur10_1"], behaviours.registry())
