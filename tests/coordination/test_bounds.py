"""The speed-up bounds: what must go first, the critical path it forces, and the bound bench prints."""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_disasm.config import pack_from_data
from bt_disasm.coordination.bounds import critical_path_s, must_go_first, scheduled_s, speedup_bound


def _pack():
    box = lambda name, cls, size, xyz, **kw: {"name": name, "class": cls, "size": size, "xyz": xyz, **kw}
    return pack_from_data(
        {
            "name": "tiny",
            "origin": [0.0, 0.0, 0.0],
            "classes": ["battery_top", "screw", "cable", "leaf_cell"],
            "tray": {"outer": [0.5, 0.4, 0.12]},
            "objects": [
                box("Top", "battery_top", [0.5, 0.4, 0.01], [0, 0, 0.125], covers=["*"]),
                box("Cable", "cable", [0.12, 0.03, 0.008], [-0.1, 0, 0.014]),
                {"name": "Screw", "class": "screw", "shape": "cylinder", "size": [0.009, 0.012], "xyz": [-0.1, 0, 0.024], "holds": ["Cable"]},
                box("Cell_low", "leaf_cell", [0.1, 0.1, 0.01], [0.1, 0, 0.015]),
                box("Cell_up", "leaf_cell", [0.1, 0.1, 0.01], [0.1, 0, 0.025]),
                box("Cell_alone", "leaf_cell", [0.1, 0.1, 0.01], [0.1, 0.14, 0.015]),
            ],
        },
        Path("tiny"),
    )


def test_what_covers_fastens_or_rests_on_an_object_goes_first():
    first = must_go_first(_pack())
    assert first["Top"] == set()
    assert first["Cable"] == {"Top", "Screw"}  # held by the screw (and the screw rests on it)
    assert first["Cell_low"] == {"Top", "Cell_up"}  # a stack the file does not declare
    assert first["Cell_alone"] == {"Top"}


def _row(name, t_start, t_grasp, t_end):
    return {"name": name, "t_start": t_start, "t_grasp": t_grasp, "t_end": t_end}


def test_the_critical_path_chains_reach_and_grasp_then_ends_with_the_last_carry():
    first = {"Top": set(), "Screw": {"Top"}, "Cable": {"Top", "Screw"}, "Other": {"Top"}}
    rows = [_row("Top", 0, 2, 6), _row("Screw", 6, 8, 10), _row("Cable", 10, 11.5, 14), _row("Other", 14, 15, 30)]
    # Top grasped at 2, Screw at 2 + 2 = 4, Cable at 4 + 1.5 = 5.5 and dropped 2.5 later: 8; Other: 2 + 1 + 15 = 18
    assert critical_path_s(rows, first) == pytest.approx(18.0)
    rows[3] = _row("Other", 14, 15, 16)
    assert critical_path_s(rows, first) == pytest.approx(8.0)
    # an object never grasped times nothing
    assert critical_path_s(rows[:3] + [_row("Other", 14, None, None)], first) is None


def test_the_bound_is_the_tightest_of_sharing_out_the_serial_part_and_the_critical_path():
    assert speedup_bound(100.0, 4) == pytest.approx(4.0)
    assert speedup_bound(100.0, 4, serial_s=4.0) == pytest.approx(100.0 / (4.0 + 24.0))
    assert speedup_bound(100.0, 4, serial_s=4.0, critical_s=40.0) == pytest.approx(2.5)
    assert speedup_bound(100.0, 2, serial_s=4.0, critical_s=40.0) == pytest.approx(100.0 / 52.0)  # sharing out binds first


def _pick(name, t_start, reach=2.0, lift=1.0, rest=3.0):
    """A row of a one-robot run: reach and grasp ``reach`` s, lift ``lift`` s, then the rest (carry, drop)."""
    return {"name": name, "t_start": t_start, "t_grasp": t_start + reach, "t_lifted": t_start + reach + lift, "t_end": t_start + reach + rest}


def test_a_schedule_shares_out_whole_picks_and_waits_for_the_lift_above():
    # the cover, then a stack of two cells and a cell alone; 5 s a pick, the robot free at t_end
    first = {"Top": set(), "Up": {"Top"}, "Low": {"Top", "Up"}, "Alone": {"Top"}}
    rows = [_pick("Top", 0), _pick("Up", 5), _pick("Low", 10), _pick("Alone", 15)]
    both = {n: ["a", "b"] for n in first}
    # one robot: one pick after the other
    assert scheduled_s(rows, first, both, ["a"]) == pytest.approx(20.0)
    # two: the cover lifted at 3 s; b (free) takes Up at 3 (lifted at 6, free at 8), a (free at 5) the cell
    # alone; Low, once Up is lifted and a robot is free: b at 8, done at 13
    assert scheduled_s(rows, first, both, ["a", "b"]) == pytest.approx(13.0)
    # the longer the lift, the later the cell under it: Up lifted at 3 + 2 + 4 = 9, when b has long been free
    slow = [_pick("Top", 0), _pick("Up", 5, lift=4.0, rest=4.0), _pick("Low", 10), _pick("Alone", 15)]
    assert scheduled_s(slow, first, both, ["a", "b"]) == pytest.approx(9.0 + 5.0)
    # never faster than the bound's critical path, nor than sharing out the work
    t = scheduled_s(rows, first, both, ["a", "b", "c"])
    assert t >= max(critical_path_s(rows, first), 20.0 / 3)


def test_a_schedule_gives_each_object_only_to_robots_that_may_take_it():
    first = {"Top": set(), "Up": {"Top"}, "Low": {"Top", "Up"}, "Alone": {"Top"}}
    rows = [_pick("Top", 0), _pick("Up", 5), _pick("Low", 10), _pick("Alone", 15)]
    only_a = {n: ["a"] for n in first}
    assert scheduled_s(rows, first, only_a, ["a", "b"]) == pytest.approx(20.0)  # b has a bin for nothing
    assert scheduled_s(rows, first, {**only_a, "Alone": []}, ["a", "b"]) is None  # nobody may take it
    unfinished = rows[:3] + [{**_pick("Alone", 15), "t_lifted": None}]
    assert scheduled_s(unfinished, first, only_a, ["a", "b"]) is None
    # the same inputs, the same schedule
    assert scheduled_s(rows, first, {n: ["a", "b"] for n in first}, ["a", "b", "c"], seed=3) == scheduled_s(
        rows, first, {n: ["a", "b"] for n in first}, ["a", "b", "c"], seed=3)


def test_takers_are_the_robots_with_a_bin_and_the_reach():
    from bt_disasm.config import load_cell
    from bt_disasm.coordination.bounds import takers

    who = takers(load_cell("ur10_x4"), _pack(), 0.85)
    assert who["Top"] == ["ur10_1"]  # the one cover bin of the four-robot cell
    assert set(who["Cell_up"]) <= {"ur10_1", "ur10_2", "ur10_3", "ur10_4"} and who["Cell_up"]
