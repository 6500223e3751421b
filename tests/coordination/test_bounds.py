"""The speed-up bounds: what must go first, the critical path it forces, and the bound bench prints."""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_disasm.config import pack_from_data
from bt_disasm.coordination.bounds import critical_path_s, must_go_first, speedup_bound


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
