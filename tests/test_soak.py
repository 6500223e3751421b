"""``bt-disasm soak``: which episodes it runs, how it sums them up, and one short soak from the command line."""

import json
from pathlib import Path

from bt_disasm.cli import main
from bt_disasm.soak import FAULT_FREE, FAULTY, episodes, summarize

# small packs of generator version 1 (the numbers below are theirs), kept as files: tests/data/v1packs
V1 = {s: str(Path(__file__).resolve().parent / "data" / "v1packs" / f"generated_v1_{s}.yaml") for s in (0, 1, 5)}


def test_episodes_over_generated_packs_or_the_given_packs_seed_by_seed():
    assert episodes(3, None) == [("generated:0", 0), ("generated:1", 0), ("generated:2", 0)]
    assert episodes(5, ["a", "b"]) == [("a", 0), ("b", 0), ("a", 1), ("b", 1), ("a", 2)]


def _run(label, pack, seed, makespan, removed=6, grasp=0):
    return {"label": label, "pack": pack, "seed": seed, "makespan_s": makespan, "removed": removed, "total": 6, "in_correct_bin": removed,
            "collisions": 0, "protective_stops": 0, "stall": None, "wall_s": 1.0,
            "fault_summary": {"grasp": {"injected": grasp, "recovered": grasp}} if grasp else {}}


def test_summary_counts_faults_and_the_makespan_penalty_on_the_same_episodes():
    rs = [_run(FAULTY, "p0", 0, 22.0, grasp=2), _run(FAULTY, "p1", 0, 33.0, removed=5, grasp=1),
          _run(FAULT_FREE, "p0", 0, 20.0), _run(FAULT_FREE, "p1", 0, 30.0)]
    rows = summarize(rs)
    f, b = rows[FAULTY], rows[FAULT_FREE]
    assert (f["episodes"], f["completed"], f["removed"], f["total"]) == (2, 1, 11, 12)
    assert f["faults"]["grasp"] == {"injected": 3, "recovered": 3} and f["faults_injected"] == 3
    assert b["faults_injected"] == 0 and b["completed"] == 2
    assert abs(f["makespan_penalty"] - 27.5 / 25.0) < 1e-9
    assert abs(f["makespan_penalty_per_episode_median"] - 1.1) < 1e-9  # the incomplete episode is left out


def test_a_short_soak_writes_its_summary(tmp_path, capsys):
    out = tmp_path / "soak.json"
    rc = main(["soak", "--episodes", "1", "--packs", V1[1], "--faults", "grasp=0.5", "--perception", "oracle", "--jobs", "1", "--out", str(out)])
    data = json.loads(out.read_text())
    assert rc == 0, capsys.readouterr().out
    assert data["faults"] == "grasp=0.5" and data["episodes"] == [[V1[1], 0]]
    assert set(data["summary"]) == {FAULTY, FAULT_FREE} and len(data["runs"]) == 2
    assert data["summary"][FAULTY]["removed_pct"] == 100.0 and data["summary"][FAULTY]["collisions"] == 0
    assert data["summary"][FAULTY]["makespan_penalty"] >= 1.0
    assert "makespan median" in capsys.readouterr().out
    # each episode's objects keep where they ended and why not in their bin (None: they are)
    objects = [o for r in data["runs"] for o in r["objects"]]
    assert objects and all(o["bin"] is not None and o["reason"] is None and o["held_by"] is None for o in objects)


def test_soak_refuses_bad_input(capsys):
    assert main(["soak", "--episodes", "0"]) == 2
    assert main(["soak", "--faults", "robot_down=nobody@1"]) == 2
    assert "nobody" in capsys.readouterr().err


def test_soak_refuses_a_bad_tree_at_its_line_before_the_first_episode(capsys, tmp_path):
    # it used to run the episodes, and the first one ended the soak in a worker's traceback
    tree = tmp_path / "mine.yaml"
    tree.write_text("trees:\n  Main:\n    Sequence:\n      children:\n        - Perceive: {robot: \"{robot}\", colour: red}\n")
    assert main(["soak", "--tree", str(tree), "--episodes", "2", "--out", str(tmp_path / "soak.json")]) == 2
    err = capsys.readouterr().err
    assert f"{tree}:5:40: error: 'Perceive' has no port or argument 'colour'" in err and "Traceback" not in err
    assert not (tmp_path / "soak.json").exists()
