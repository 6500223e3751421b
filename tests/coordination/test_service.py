"""The coordinator: a deadlock becomes one yield order, the order ends when the robot it served has its
object, and the watchdog says who waits on whom once nothing is removed for stall_s."""

from bt_disasm.coordination import CoordinationParams, Coordinator

ROBOTS = ("ur10_1", "ur10_2")


def _deadlocked() -> Coordinator:
    co = Coordinator(CoordinationParams(yield_after_s=1.0, stall_s=10.0), ROBOTS)
    co.blocked("ur10_1", {"ur10_2"}, "pregrasp (battery_top#1)", "rest pose", 0.0)
    co.blocked("ur10_2", {"ur10_1"}, "pregrasp (battery_top#1)", "rest pose", 0.0)
    return co


def test_a_cycle_of_robots_at_rest_gives_one_yield_order():
    co = _deadlocked()
    both = set(ROBOTS)
    assert co.update(0.0, both, both, 0) == []
    assert co.update(0.5, both, both, 0) == []  # not waited the bound yet
    said = co.update(1.2, both, both, 0)
    assert said and co.yield_order("ur10_2") is not None and co.yield_order("ur10_1") is None
    co.update(1.3, both, both, 0)
    assert co.yield_order("ur10_1") is None  # the cycle is being resolved: no second order


def test_the_yielder_is_released_once_the_other_has_its_object():
    co = _deadlocked()
    both = set(ROBOTS)
    co.update(0.0, both, both, 0)
    co.update(1.2, both, both, 0)
    co.parked("ur10_2", 4.0)
    co.committed("ur10_1", 4.5)  # it moves again: it waits on nobody
    co.update(5.0, {"ur10_2"}, both, 0)
    assert not co.released("ur10_2")
    co.grasped("ur10_1")
    co.update(6.0, {"ur10_2"}, both, 0)
    assert co.released("ur10_2")


def test_a_robot_holding_an_object_is_not_asked_to_yield():
    co = _deadlocked()
    both = set(ROBOTS)
    co.update(0.0, both, {"ur10_1"}, 0)
    co.update(1.2, both, {"ur10_1"}, 0)
    assert co.yield_order("ur10_1") is not None and co.yield_order("ur10_2") is None


def test_the_watchdog_names_who_waits_on_whom():
    co = _deadlocked()
    co.update(0.0, set(), set(), 0)  # both moving: no order
    co.update(9.0, set(), set(), 0)
    assert not co.stalled(9.0)
    for r, other in (("ur10_1", "ur10_2"), ("ur10_2", "ur10_1")):  # each retry reports its wait again
        co.blocked(r, {other}, "pregrasp (battery_top#1)", "rest pose", 9.5)
    co.update(10.0, set(), set(), 0)
    assert co.stalled(10.0)
    report = co.stall_report(10.0, {"ur10_1": "rank", "ur10_2": "rank"})
    assert "ur10_1 waits on ur10_2" in report["message"] and "ur10_2 waits on ur10_1" in report["message"]
    assert len(report["waits"]) == 2


def test_a_removal_resets_the_watchdog():
    co = Coordinator(CoordinationParams(stall_s=10.0), ROBOTS)
    co.update(8.0, set(), set(), 1)
    assert not co.stalled(17.0) and co.stalled(18.0)


def test_waits_nobody_reports_again_are_dropped():
    co = _deadlocked()
    p = co.params
    co.update(p.blocked_hold_s + p.idle_poll_s + 1.5, set(), set(), 0)
    assert co.graph.all_edges() == []
