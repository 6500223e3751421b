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


def _one_down() -> Coordinator:
    """ur10_1 went down and stands still; ur10_2 waits on it for track 7."""
    co = Coordinator(CoordinationParams(yield_after_s=1.0, stall_s=10.0), ROBOTS)
    co.robot_down("ur10_1", 0.0)
    co.update(0.0, set(ROBOTS), set(ROBOTS), 0)
    co.update(1.5, set(ROBOTS), set(ROBOTS), 0)  # it has stood still the bound and waits on nobody
    co.blocked("ur10_2", {"ur10_1"}, "pregrasp (battery_top#7)", "rest pose", 1.5)
    return co


def test_a_target_only_a_downed_robot_stands_in_the_way_of_is_left_for_good():
    co = _one_down()
    co.hold_off("ur10_2", 7, 1.5, blocked=True, blockers=frozenset({"ur10_1"}))
    assert co.holdoffs.is_held_by_down("ur10_2", 7)
    assert co.left_to_down(7, ["ur10_2"])
    assert not co.left_to_down(7, ["ur10_2", "ur10_3"])  # a third robot that has not tried still may
    assert not co.left_to_down(7, [])  # nobody could take it anyway: that is another reason
    co.update(100.0, set(ROBOTS), set(ROBOTS), 0)
    assert co.left_to_down(7, ["ur10_2"])  # no expiry while the downed robot stands where it is
    assert co.yield_order("ur10_1") is None  # a downed robot is never told to yield


def test_a_downed_robot_that_moves_again_frees_what_it_stood_in_the_way_of():
    co = _one_down()
    co.hold_off("ur10_2", 7, 1.5, blocked=True, blockers=frozenset({"ur10_1"}))
    said = co.update(2.0, {"ur10_2"}, set(ROBOTS), 0)  # ur10_1 moves (its withdrawal)
    assert not co.holdoffs.is_held_by_down("ur10_2", 7) and any("moved" in s for s in said)


def test_a_live_robot_in_the_way_keeps_the_hold_off_short():
    co = _one_down()
    co.hold_off("ur10_2", 7, 1.5, blocked=True, blockers=frozenset({"ur10_1", "ur10_3"}))
    assert not co.holdoffs.is_held_by_down("ur10_2", 7) and co.holdoffs.is_blocked("ur10_2", 7, 1.6)


def test_a_downed_robot_still_waiting_for_its_way_out_is_no_fixed_obstacle():
    co = Coordinator(CoordinationParams(yield_after_s=1.0, stall_s=10.0), ROBOTS)
    co.robot_down("ur10_1", 0.0)
    co.blocked("ur10_1", {"ur10_2"}, "park", "rest pose", 0.0)  # its withdrawal waits on ur10_2
    co.update(0.0, set(ROBOTS), set(ROBOTS), 0)
    co.update(1.5, set(ROBOTS), set(ROBOTS), 0)
    co.hold_off("ur10_2", 7, 1.5, blocked=True, blockers=frozenset({"ur10_1"}))
    assert not co.holdoffs.is_held_by_down("ur10_2", 7)
    assert co.yield_order("ur10_2") is not None  # ur10_2 makes room for the downed robot to withdraw


def test_with_a_robot_down_a_target_the_others_keep_failing_to_reach_is_left_to_it():
    co = _one_down()
    tries = int(co.params.down_give_up_tries)
    for k in range(tries - 1):
        co.hold_off("ur10_2", 9, 2.0 + 4 * k, blocked=False)
        assert not co.holdoffs.is_held_by_down("ur10_2", 9) and co.holdoffs.is_unreachable("ur10_2", 9, 2.1 + 4 * k)
    co.hold_off("ur10_2", 9, 2.0 + 4 * tries, blocked=False)
    assert co.left_to_down(9, ["ur10_2"])
    co.update(50.0, {"ur10_2"}, set(ROBOTS), 0)  # the downed robot moves: it may have been in the way of the plan
    assert not co.left_to_down(9, ["ur10_2"]) and ("ur10_2", 9) not in co.holdoffs.tries


def test_without_a_robot_down_failures_to_reach_only_hold_off_for_a_while():
    co = Coordinator(CoordinationParams(), ROBOTS)
    for k in range(10):
        co.hold_off("ur10_2", 9, 4.0 * k, blocked=False, from_home=False)
    assert not co.holdoffs.is_held_by_down("ur10_2", 9) and not co.holdoffs.is_unreachable("ur10_2", 9, 40.0)
    assert not co.holdoffs.is_given_up("ur10_2", 9)  # from elsewhere than home: says little about the target


def test_a_target_every_robot_keeps_failing_to_reach_from_home_is_left_until_something_is_removed():
    """A "screw" seen on a tray wall's rim (generated:131, alternating tree): no cup can reach it, and retrying
    every 3 s kept the run going until the watchdog ended it FAILURE with every object in its bin."""
    co = Coordinator(CoordinationParams(), ROBOTS)
    tries = int(co.params.give_up_tries)
    for k in range(tries - 1):
        co.hold_off("ur10_2", 9, 4.0 * k, blocked=False)
        assert not co.holdoffs.is_given_up("ur10_2", 9) and co.holdoffs.is_unreachable("ur10_2", 9, 4.0 * k + 0.1)
    co.hold_off("ur10_2", 9, 4.0 * tries, blocked=False)
    assert co.holdoffs.is_given_up("ur10_2", 9)
    assert not co.left_by_all(9, list(ROBOTS))  # ur10_1 may yet reach it
    for k in range(tries):
        co.hold_off("ur10_1", 9, 20.0 + 4.0 * k, blocked=False)
    assert co.left_by_all(9, list(ROBOTS))  # nobody's work now: the run may end
    co.update(40.0, set(ROBOTS), set(ROBOTS), 0)
    assert co.left_by_all(9, list(ROBOTS))
    co.update(41.0, set(ROBOTS), set(ROBOTS), 1)  # something was removed: what kept the cup out may be gone
    assert not co.left_by_all(9, list(ROBOTS)) and not co.holdoffs.tries
    co.hold_off("ur10_1", 9, 45.0, blocked=True, blockers=frozenset({"ur10_2"}))  # blocked by a robot: not a try
    assert not co.holdoffs.tries


def test_an_object_held_down_is_left_by_every_robot_at_once_until_something_is_removed():
    """Upright cells under a bus bar whose screws perception read as part of the bar: the cup sealed on the
    bar and it stayed down. Every look found it again as a new track and both robots came down on it every
    3 s until the watchdog. One try says it for all: it is held down whoever pulls."""
    co = Coordinator(CoordinationParams(), ROBOTS)
    co.held_fast(5, 6.5)
    assert co.left_by_all(5, list(ROBOTS)) and co.held_down == {5}
    assert not co.left_by_all(6, list(ROBOTS))
    co.update(7.0, set(ROBOTS), set(ROBOTS), 0)
    assert co.left_by_all(5, list(ROBOTS))
    co.update(8.0, set(ROBOTS), set(ROBOTS), 1)  # a screw came out: the bar may come up now
    assert not co.left_by_all(5, list(ROBOTS)) and not co.held_down


def test_a_robot_may_not_wait_where_it_has_just_failed_to_reach_a_target():
    co = Coordinator(CoordinationParams(), ROBOTS)
    here, home = b"at the bin", b"home"
    assert co.may_wait_at("ur10_2", here)
    co.failed_from("ur10_2", here)
    assert not co.may_wait_at("ur10_2", here) and co.may_wait_at("ur10_2", home) and co.may_wait_at("ur10_1", here)


def test_failures_to_reach_from_elsewhere_than_home_do_not_count_towards_leaving_a_target():
    co = _one_down()
    for k in range(10):
        co.hold_off("ur10_2", 9, 2.0 + 4 * k, blocked=False, from_home=False)  # wound round at a bin
    assert not co.left_to_down(9, ["ur10_2"])


def test_a_robot_out_of_work_stops_only_when_every_robot_still_up_is_too():
    # a robot whose tree ends stands where it stopped and cannot yield: on generated:156 the alternating tree's
    # ur10_1 ended at home while ur10_2 went on, and ur10_1's arm stood in ur10_2's way until the watchdog
    c = Coordinator(CoordinationParams(), ("ur10_1", "ur10_2", "ur10_3"))
    c.robot_down("ur10_3", 0.0)
    assert c.no_work_left("ur10_1") == ["ur10_2"]
    c.committed("ur10_1", 1.0)  # it moves again (told to yield, or new work): it is no longer out of work
    assert c.no_work_left("ur10_2") == ["ur10_1"]
    assert c.no_work_left("ur10_1") == []  # both say so, the downed robot does not count: all may stop


def test_a_blocked_target_stays_last_in_line_until_a_robot_in_its_way_commits_a_motion():
    c = Coordinator(CoordinationParams(), ("ur10_1", "ur10_2", "ur10_3"))
    c.hold_off("ur10_1", 7, now=0.0, blocked=True, blockers=frozenset({"ur10_2"}))
    assert c.holdoffs.is_stuck("ur10_1", 7)
    c.committed("ur10_3", 1.0)
    c.committed("ur10_1", 1.0)  # its own moves do not move the robot in the way
    assert c.holdoffs.is_stuck("ur10_1", 7)
    c.committed("ur10_2", 2.0)
    assert not c.holdoffs.is_stuck("ur10_1", 7)


def test_a_robot_in_the_way_that_found_nothing_to_take_yields_at_once_and_choosing_again_ends_that():
    co = Coordinator(CoordinationParams(yield_after_s=1.5, stall_s=10.0), ROBOTS)
    both = set(ROBOTS)
    co.chose("ur10_2", found=False)  # the cover is ur10_1's alone: ur10_2 has nothing to take
    co.blocked("ur10_1", {"ur10_2"}, "pregrasp (battery_top#1)", "rest pose", 0.0)
    said = co.update(0.0, both, both, 0)
    assert said and co.yield_order("ur10_2").beneficiary == "ur10_1"
    # a robot that chose a target again is given the bound like any other
    co2 = Coordinator(CoordinationParams(yield_after_s=1.5, stall_s=10.0), ROBOTS)
    co2.chose("ur10_2", found=False)
    co2.chose("ur10_2", found=True)
    co2.blocked("ur10_1", {"ur10_2"}, "pregrasp (battery_top#1)", "rest pose", 0.0)
    assert co2.update(0.0, both, both, 0) == [] and co2.yield_order("ur10_2") is None
    assert co2.update(1.6, both, both, 0) and co2.yield_order("ur10_2") is not None
    # and so is one that moved since it found nothing
    co3 = Coordinator(CoordinationParams(yield_after_s=1.5, stall_s=10.0), ROBOTS)
    co3.chose("ur10_2", found=False)
    co3.committed("ur10_2", 0.0)
    co3.blocked("ur10_1", {"ur10_2"}, "pregrasp (battery_top#1)", "rest pose", 0.1)
    assert co3.update(0.1, both, both, 0) == []
