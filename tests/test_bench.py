"""The bench: its summary (ratios taken pack by pack, the speed-up the packs leave room for; no simulator) and its
input checks before the first episode."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bt_disasm.bench import speedup_bound, summarize


def _run(label: str, robots: int, pack: str, makespan: float, serial: float | None = 2.0, removed: int = 5) -> dict:
    return {"label": label, "robots": robots, "pack": pack, "seed": 0, "velocity_scaling": 1.0, "makespan_s": makespan,
            "serial_s": serial, "removed": removed, "total": 5, "in_correct_bin": removed, "idle_fraction": 0.1,
            "protective_stops": 0, "collisions": 0, "min_separation_m": 0.1, "wall_s": 1.0}


def test_speedup_bound_is_amdahls_law_over_the_serial_cover():
    one = [_run("concurrent, 1 robot", 1, "a", 102.0, serial=2.0)]
    assert speedup_bound(one, 2) == pytest.approx(102.0 / (2.0 + 50.0))
    assert speedup_bound(one, 1) == pytest.approx(1.0)
    # with no serial part N robots could gain N; an unfinished run or one without a cover says nothing
    assert speedup_bound([_run("x", 1, "a", 60.0, serial=0.0)], 3) == pytest.approx(3.0)
    assert speedup_bound([_run("x", 1, "a", 60.0, removed=4), _run("x", 1, "b", 60.0, serial=None)], 2) is None


def test_speedup_bound_also_holds_to_the_packs_critical_path():
    # a stack of picks one after the other: 30 s of the 102 cannot be shared out, whatever N is
    one = [{**_run("concurrent, 1 robot", 1, "a", 102.0, serial=2.0), "critical_path_s": 30.0}]
    assert speedup_bound(one, 2) == pytest.approx(102.0 / 52.0)  # sharing out binds first
    assert speedup_bound(one, 4) == pytest.approx(102.0 / 30.0)


def test_summary_takes_speedups_and_bounds_pack_by_pack():
    results = [
        _run("concurrent, 1 robot", 1, "a", 100.0), _run("concurrent, 1 robot", 1, "b", 40.0),
        _run("concurrent, 2 robots", 2, "a", 55.0), _run("concurrent, 2 robots", 2, "b", 25.0),
    ]
    rows = summarize(results)["1.0"]
    two = rows["concurrent, 2 robots"]
    assert two["speedup_vs_1_robot"] == pytest.approx((100 / 55 + 40 / 25) / 2)
    assert two["speedup_bound"] == pytest.approx((100 / 51 + 40 / 21) / 2)
    assert two["speedup_vs_1_robot"] <= two["speedup_bound"]


def test_bench_inputs_are_checked_before_the_first_episode_without_an_out_path(capsys, tmp_path):
    """Every problem at once, exit 2, no traceback. Without --out the check itself raised a TypeError (the
    default path was filled in only later), so any bench without --out ended in a traceback."""
    from bt_disasm.cli import main

    assert main(["bench", "--robots", "1", "--packs", "generated:100", "--planner", "Nope", "--weights", str(tmp_path / "no.pt")]) == 2
    err = capsys.readouterr().err
    assert "--planner Nope: unknown" in err and f"--weights: no weights file at {tmp_path / 'no.pt'}" in err
    assert "Traceback" not in err


def test_a_users_tree_and_cells_make_the_rows_beside_the_papers_protocol():
    from bt_disasm.bench import ALTERNATING, bench_configs

    cells = [("ur10_x1", "ur10_x1", 1), ("mine/tee.yaml", "tee_x3", 3), ("ur10_x2", "ur10_x2", 2)]
    configs = bench_configs("trees/mine.yaml", cells)
    assert [(c.label, c.tree, c.cell) for c in configs] == [
        (ALTERNATING, "paper_alternating", "ur10_x2"),
        ("mine, 1 robot", "trees/mine.yaml", "ur10_x1"),
        ("mine, tee_x3 (3 robots)", "trees/mine.yaml", "mine/tee.yaml"),
        ("mine, 2 robots", "trees/mine.yaml", "ur10_x2"),
    ]
    assert [c.label for c in bench_configs("disassembly", cells, keep={2})] == [ALTERNATING, "concurrent, 2 robots"]


def test_the_speedup_is_over_the_first_one_robot_row_whatever_its_tree():
    results = [_run("mine, 1 robot", 1, "a", 90.0), _run("mine, tee_x3 (3 robots)", 3, "a", 45.0)]
    assert summarize(results)["1.0"]["mine, tee_x3 (3 robots)"]["speedup_vs_1_robot"] == pytest.approx(2.0)


def test_a_bad_tree_or_cell_is_refused_with_its_line_before_the_first_episode(capsys, tmp_path):
    from bt_disasm.cli import main

    tree = tmp_path / "mine.yaml"
    tree.write_text("trees:\n  Main:\n    Sequence:\n      children:\n        - Perceive: {robot: \"{robot}\", colour: red}\n")
    assert main(["bench", "--tree", str(tree), "--cells", f"ur10_x2,{tmp_path / 'no_cell.yaml'}", "--packs", "generated:100"]) == 2
    assert f"{tmp_path / 'no_cell.yaml'}:1:1: error: no cell file" in capsys.readouterr().err
    assert main(["bench", "--tree", str(tree), "--robots", "2", "--packs", "generated:100"]) == 2
    assert f"{tree}:5:40: error: 'Perceive' has no port or argument 'colour'" in capsys.readouterr().err
    assert main(["bench", "--paper", "--tree", str(tree)]) == 2
    assert "--tree, --cells and --robots do not apply to it" in capsys.readouterr().err


def test_bench_runs_the_users_tree(tmp_path):
    from bt_disasm.cli import main

    tree = tmp_path / "mine.yaml"
    tree.write_text((Path(__file__).parent / "data" / "user_trees" / "simple.yaml").read_text())
    out = tmp_path / "b" / "bench.json"
    assert main(["bench", "--tree", str(tree), "--robots", "1", "--packs", "generated:311", "--perception", "oracle", "--jobs", "1", "--out", str(out)]) == 0
    runs = {r["label"]: r for r in json.loads(out.read_text())["runs"]}
    assert set(runs) == {"alternating (paper)", "mine, 1 robot"}
    assert runs["mine, 1 robot"]["tree"] == str(tree) and runs["mine, 1 robot"]["removed"] == runs["mine, 1 robot"]["total"] == 5


def test_summary_shows_what_the_cell_would_reach_if_its_arms_never_met():
    """Beside the bound, the one robot's picks scheduled over the cell's robots (``scheduled_s``): at most the
    bound, more than one robot's, and none for a row without the runs' object times."""
    from bt_disasm.bench import _pack, scheduled_speedup
    from bt_disasm.coordination.bounds import must_go_first

    pack = _pack("generated:100")
    first = must_go_first(pack)
    t, objects = 0.0, []
    for o in sorted(pack.objects, key=lambda o: len(first[o.name])):  # an order that lets each go after what it waits on
        objects.append({"name": o.name, "t_start": t, "t_grasp": t + 2.0, "t_lifted": t + 3.0, "t_end": t + 5.0})
        t += 5.0
    one = {**_run("concurrent, 1 robot", 1, "generated:100", t, removed=len(objects)), "total": len(objects), "objects": objects,
           "cell": "ur10_x1", "critical_path_s": None}
    two = {**_run("concurrent, 2 robots", 2, "generated:100", t / 1.5, removed=len(objects)), "total": len(objects), "cell": "ur10_x2"}
    gain = scheduled_speedup([one], "ur10_x2")
    assert 1.0 < gain <= 2.0
    alt = {**two, "label": "alternating (paper)", "makespan_s": t}
    rows = summarize([alt, one, two])["1.0"]
    assert rows["concurrent, 2 robots"]["speedup_scheduled"] == pytest.approx(gain)
    assert rows["concurrent, 1 robot"]["speedup_scheduled"] is None
    # the paper's protocol takes turns: no bound or schedule of robots at once to hold it to
    assert rows["alternating (paper)"]["speedup_scheduled"] is None and rows["alternating (paper)"]["speedup_bound"] is None
    assert scheduled_speedup([{**one, "objects": []}], "ur10_x2") is None


def test_the_scaling_plot_shows_speed_ups_beside_what_the_packs_and_a_perfect_schedule_allow(tmp_path):
    """``bench_scaling.png``: makespans on top and, once speed-ups are known, a second panel of them below (the
    image twice as tall); without a one-robot row, the makespans alone."""
    import matplotlib.image as mpimg

    from bt_disasm.gantt import plot_scaling

    runs = [_run("concurrent, 1 robot", 1, "a", 100.0), _run("concurrent, 2 robots", 2, "a", 55.0), _run("concurrent, 3 robots", 3, "a", 45.0)]
    with_gains = mpimg.imread(plot_scaling(summarize(runs), tmp_path / "gains.png"))
    alone = mpimg.imread(plot_scaling(summarize(runs[1:]), tmp_path / "alone.png"))
    assert with_gains.shape[0] == pytest.approx(2 * alone.shape[0], rel=0.05) and with_gains.shape[1] == alone.shape[1]
