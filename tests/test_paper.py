"""The paper's Tables 1 and 2 as data, and the comparison bench --paper writes."""

from __future__ import annotations

import pytest

from bt_disasm.paper import PLANNERS, TABLE1, TABLE1_TOTAL_S, TABLE2, TABLE2_TOTAL_CM, compare, markdown, paper_rows
from bt_disasm.report import speed_note


@pytest.mark.parametrize("k,planner", list(enumerate(PLANNERS)))
def test_transcribed_tables_add_up_to_the_papers_totals(k, planner):
    assert abs(sum(r[2 + k] for r in TABLE1) - TABLE1_TOTAL_S[planner]) < 0.05
    for robot, total in TABLE2_TOTAL_CM[planner].items():
        assert abs(sum(r[2 + k] for r in TABLE2 if r[1] == robot) - total) < 1.2  # the paper's own rounding
    assert [r[0] for r in TABLE1] == [r[0] for r in TABLE2] and len(TABLE1) == 24


def _result(tree: str, planner: str, scale: float, charge: bool = False) -> dict:
    objs = [{"name": p["object"], "robot": p["robot"], "removal_time_s": round(p["removal_time_s"] * scale, 3), "path_length_m": p["path_cm"] / 100 * scale}
            for p in paper_rows(planner)]
    return {"tree": tree, "planner": planner, "charge_compute": charge, "makespan_s": 500.0 * scale, "objects": objs, "removed": 24, "total": 24,
            "collisions": 0, "path_m": {"ur10_1": 30.0 * scale, "ur10_2": 29.0 * scale}, "compute_charged_s": {"ur10_1": 1.0} if charge else None}


def test_compare_sets_ours_beside_the_paper_with_ratios():
    results = [_result("paper_alternating", "RRT", 0.9), _result("disassembly", "RRT", 0.5), _result("paper_alternating", "RRT", 0.95, charge=True)]
    doc = compare(results)
    e = doc["planners"]["RRT"]
    assert set(doc["planners"]) == {"RRT"}
    assert e["paper_makespan_s"] == 543.06
    assert e["alternating_makespan_s"] == 450.0 and e["concurrent_makespan_s"] == 250.0
    assert e["alternating_vs_paper"] == round(450.0 / 543.06, 3) and e["concurrent_vs_alternating"] == round(250 / 450, 3)
    assert e["alternating_charged_makespan_s"] == 475.0
    row = e["rows"][0]
    assert row["object"] == "Battery_Top" and row["paper"]["removal_time_s"] == 26.79
    assert row["alternating"]["time_ratio"] == 0.9 and row["concurrent"]["path_ratio"] == 0.5
    md = markdown(doc)
    assert "| RRT | 543.06 | 450.00 |" in md and "| Battery_Top | ur10_1 | 26.79 |" in md
    assert "compute charged" in md


def test_the_run_summary_says_when_speeds_differ():
    assert "speeds differ" in speed_note({"velocity_scaling": 1.0, "tree": "disassembly.yaml"})
    assert "like with like" in speed_note({"velocity_scaling": 0.1, "tree": "paper_alternating.yaml"})
    assert "concurrently" in speed_note({"velocity_scaling": 0.1, "tree": "disassembly.yaml"})
