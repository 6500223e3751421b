"""The same episode with each of the paper's planners and with the paper's alternating tree."""

import json

import pytest

from bt_disasm.cli import main
from bt_disasm.probe import without_wall_time


@pytest.mark.parametrize(
    "args",
    [["--planner", "RRT"], ["--planner", "RRTConnect"], ["--planner", "RRTstar"], ["trees/paper_alternating.yaml"]],
    ids=["RRT", "RRTConnect", "RRTstar", "alternating"],
)
def test_episode_variants_complete_without_collision(tmp_path, args):
    out = tmp_path / "r.json"
    code = main(["run", *args, "--seed", "0", "--report", str(out), "--no-rrd", "--quiet"])
    r = json.loads(out.read_text())
    assert code == 0
    assert r["removed"] == r["total"] == 24
    assert r["in_correct_bin"] == 24
    assert r["collisions"] == 0
    assert all(v["objects"] > 0 for v in r["robots"].values())
    if args[0] == "--planner":
        assert r["planner"] == args[1]


def test_same_seed_same_report(tmp_path):
    reports = []
    for k in range(2):
        out = tmp_path / f"r{k}.json"
        main(["run", "--seed", "3", "--time-limit", "25", "--report", str(out), "--no-rrd", "--quiet"])
        r = without_wall_time(json.loads(out.read_text()))
        r.pop("planning")
        reports.append(r)
    assert reports[0] == reports[1]
    assert reports[0]["removed"] > 0
