"""Activity spans (what each robot did when) and the wall-time clock."""

from __future__ import annotations

import time

from bt_disasm.activity import ActivityLog, active_label, summarize
from bt_disasm.removals import ObjectRecord
from bt_disasm.walltime import WallClock


def test_samples_merge_into_spans_by_kind_and_object():
    rec = ObjectRecord(track_id=3, object_class="screw", robot="r1", t_start=0.0)
    log = ActivityLog(["r1"])
    dt = 0.1
    for k in range(3):
        log.sample(k * dt, dt, "r1", "pregrasp", True, "PlanMove", rec)  # moving
    for k in range(3, 5):
        log.sample(k * dt, dt, "r1", "approach", True, "VacuumGrasp", rec)  # a grasp segment
    rec.name = "Screw_2"  # grasped: the earlier spans are named after it too
    log.sample(0.5, dt, "r1", None, True, "Drop", rec)
    log.sample(0.6, dt, "r1", None, True, "AwaitLook", None)
    log.sample(0.7, dt, "r1", None, False, None, None)
    log.instant("r1", "plan", 0.0, 0.02, rec)
    log.instant("r1", "plan", 0.0, 0.03, rec)  # same tick: one instant
    spans = log.report()
    kinds = [(s["kind"], s["object"]) for s in spans if s["kind"] != "plan"]
    assert kinds == [("move", "Screw_2"), ("grasp", "Screw_2"), ("drop", "Screw_2"), ("wait", None), ("idle", None)]
    move = spans[1] if spans[0]["kind"] == "plan" else spans[0]
    assert (move["t0"], move["t1"]) == (0.0, 0.3)
    plans = [s for s in spans if s["kind"] == "plan"]
    assert len(plans) == 1 and abs(plans[0]["wall_s"] - 0.05) < 1e-9 and plans[0]["t1"] == plans[0]["t0"]
    total = summarize(spans)["r1"]
    assert abs(total["move"] - 0.3) < 1e-9 and abs(total["grasp"] - 0.2) < 1e-9 and total["plan"] == 0.0


def test_an_unnamed_removal_is_shown_by_class_and_track():
    rec = ObjectRecord(track_id=7, object_class="leaf_cell", robot="r1", t_start=0.0)
    log = ActivityLog(["r1"])
    log.sample(0.0, 0.1, "r1", "pregrasp", True, "PlanMove", rec)
    assert log.report()[0]["object"] == "leaf_cell#7"


def test_active_label_is_the_segment_under_way():
    class Seg:
        def __init__(self, start, end, label):
            self.start, self.end, self.label = start, end, label

    class Ctrl:
        segments = [Seg(0.0, 1.0, "home"), Seg(1.0, 2.0, "")]

    assert active_label(Ctrl, 0.5) == "home"
    assert active_label(Ctrl, 1.5) == "move"
    assert active_label(Ctrl, 2.5) is None


def test_wall_clock_counts_nested_calls_once():
    class Service:
        def outer(self, robot):
            time.sleep(0.01)
            return self.inner(robot)

        def inner(self, robot):
            time.sleep(0.01)
            return robot

    s = Service()
    clock = WallClock()
    calls = []
    clock.wrap(s, ("outer", "inner"), "planning", lambda name, args, dt: calls.append((name, args[0])))
    assert s.outer("r1") == "r1"
    assert calls == [("outer", "r1")]  # the nested inner call is inside outer's time
    assert 0.02 <= clock.seconds["planning"] < 0.5
    s.inner("r2")
    assert calls[-1] == ("inner", "r2")
    b = clock.breakdown(total_s=10.0, tick_s=1.0)
    assert b["tree"] == round(max(0.0, 1.0 - clock.seconds["planning"]), 3)
    assert abs(sum(b[k] for k in ("startup", "tree", "planning", "perception", "physics", "recording", "other")) - 10.0) < 0.01


def test_an_attempt_given_up_is_named_so():
    kept = ObjectRecord(track_id=1, object_class="screw", robot="r1", t_start=0.0, name="Screw_1")
    dropped = ObjectRecord(track_id=2, object_class="leaf_cell", robot="r1", t_start=0.2)
    log = ActivityLog(["r1"])
    log.sample(0.0, 0.1, "r1", "pregrasp", True, "PlanMove", kept)
    log.sample(0.1, 0.1, "r1", None, True, "PlanMove", dropped)
    names = [s["object"] for s in log.report(kept=[kept])]
    assert names == ["Screw_1", "leaf_cell#2 (given up)"]
