"""The bench: its summary (ratios taken pack by pack, the speed-up the packs leave room for; no simulator) and its
input checks before the first episode."""

from __future__ import annotations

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
