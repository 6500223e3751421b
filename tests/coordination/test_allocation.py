"""Allocation on plain tracks: the paper's class precedence, the physical cost's named weights, and the
filters every policy shares (hold-offs, bins, reach, covered, stale)."""

import numpy as np
import pytest

from bt_disasm.coordination import ClassPrecedence, CoordinationParams, HoldOffs, PhysicalCost, RobotSite, policy_named
from bt_disasm.coordination.allocation import rank_candidates
from bt_disasm.worldmodel import Track, TrackState

CLASSES = ("battery_top", "screw", "cable", "plate", "battery_module", "leaf_cell")
ALL = frozenset(CLASSES)
LEFT = RobotSite("left", (-0.56, 0.0, 0.0), ALL)
RIGHT = RobotSite("right", (0.56, 0.0, 0.0), ALL)


def _track(i: int, cls: str, x: float, y: float = 0.0, z: float = 0.05, **kw) -> Track:
    t = Track(i, cls, np.array([x, y, z]), (x, y, 0.1, 0.1, 0.0), z, 1.0, 0.0, 0.0)
    for k, v in kw.items():
        setattr(t, k, v)
    return t


def _rank(tracks, me=LEFT, others=(RIGHT,), policy=None, holdoffs=None, now=0.0, covered=lambda t: False, **kw):
    policy = policy or PhysicalCost()
    return [c.track.id for c in rank_candidates(me, others, tracks, CLASSES, policy, holdoffs or HoldOffs(), now, covered, 1.105, **kw)]


def test_class_precedence_takes_nothing_of_a_lower_class_while_a_higher_remains():
    tracks = [_track(1, "leaf_cell", -0.2), _track(2, "screw", 0.1), _track(3, "screw", 0.0)]
    assert _rank(tracks, policy=ClassPrecedence()) == [3, 2]


def test_physical_cost_is_nearest_first_and_leaves_far_side_targets_to_the_nearer_robot():
    near_me, middle, near_them = _track(1, "leaf_cell", -0.25), _track(2, "leaf_cell", 0.0), _track(3, "leaf_cell", 0.25)
    assert _rank([near_them, middle, near_me]) == [1, 2, 3]
    # alone in the cell nobody is nearer: distance alone orders them
    assert _rank([near_them, middle, near_me], others=()) == [1, 2, 3]
    heavy = PhysicalCost(yield_weight=10.0)
    costs = {
        c.track.id: c.cost for c in rank_candidates(LEFT, [RIGHT], [near_them, middle], CLASSES, heavy, HoldOffs(), 0.0, lambda t: False, 2.0)
    }
    assert costs[3] - costs[2] > 4.0  # 10 per metre the other robot is nearer


def test_crowding_keeps_a_robot_away_from_what_another_is_picking():
    beside = _track(1, "leaf_cell", -0.10, 0.0)
    apart = _track(2, "leaf_cell", -0.10, 0.30)
    busy = _track(3, "leaf_cell", -0.10, -0.05, state=TrackState.CLAIMED, owner="right")
    assert _rank([beside, apart, busy], policy=PhysicalCost(crowd_weight=5.0))[0] == 2
    assert _rank([beside, apart, busy], policy=PhysicalCost(crowd_weight=0.0))[0] == 1


def test_hold_offs_bins_reach_cover_and_stale_views_filter_every_policy():
    h = HoldOffs()
    h.hold_off("left", 1, until=1.0, now=0.0, blocked=True)
    h.hold_off("left", 2, until=5.0, now=0.0, blocked=False)
    tracks = [
        _track(1, "leaf_cell", -0.2),
        _track(2, "leaf_cell", -0.1),
        _track(3, "cable", -0.1, 0.2),
        _track(4, "leaf_cell", 1.2),  # out of reach
        _track(5, "leaf_cell", -0.3, stale=True),
        _track(6, "leaf_cell", -0.3, 0.2, occluded=True),
        _track(7, "leaf_cell", -0.15, 0.1),
    ]
    no_cables = RobotSite("left", LEFT.base_xyz, ALL - {"cable"})
    for policy in (ClassPrecedence(), PhysicalCost()):
        got = _rank(tracks, me=no_cables, policy=policy, holdoffs=h, covered=lambda t: t.id == 7)
        assert got == []  # 1 blocked, 2 unreachable, 3 no bin, 4 too far, 5 stale, 6 occluded, 7 covered
    assert _rank(tracks, me=no_cables, holdoffs=h, include_blocked=True, covered=lambda t: t.id == 7) == [1]
    assert _rank(tracks, me=no_cables, holdoffs=h, now=1.5, covered=lambda t: t.id == 7) == [1]  # expired


def test_policies_are_named_and_tuned_by_the_parameter_set():
    p = CoordinationParams(yield_weight=2.0, crowd_weight=0.5, class_step_m=0.1)
    pol = policy_named("physical", p)
    assert (pol.yield_weight, pol.crowd_weight, pol.class_step_m) == (2.0, 0.5, 0.1)
    assert policy_named("physical", p, class_step_m=0.3).class_step_m == 0.3
    assert isinstance(policy_named("class", p), ClassPrecedence)
    with pytest.raises(ValueError, match="class, physical"):
        policy_named("bogus", p)


def test_a_target_left_to_a_downed_robot_is_no_candidate():
    h = HoldOffs()
    h.hold_for_good("left", 1, frozenset({"right"}))
    tracks = [_track(1, "leaf_cell", -0.2), _track(2, "leaf_cell", 0.0)]
    assert _rank(tracks, holdoffs=h, now=1e6) == [2]  # it has no expiry
    assert _rank(tracks, me=RIGHT, others=(LEFT,), holdoffs=h) == [2, 1]  # another robot may still try it


def test_class_precedence_is_not_held_up_by_what_no_robot_can_take():
    """A higher class that nobody can take does not stop the line: on generated:131 the alternating tree
    stalled for good behind a "screw" seen where no cup could reach it (every robot failed to, over and over)."""
    module = _track(1, "battery_module", -0.1)
    ghost = _track(2, "screw", 0.0, z=0.12)
    assert _rank([module, ghost], policy=ClassPrecedence()) == [2]
    h = HoldOffs()
    h.hold_off("left", 2, until=3.0, now=0.0, blocked=False)
    assert _rank([module, ghost], policy=ClassPrecedence(), holdoffs=h) == []  # the other robot may yet take it
    h.hold_off("right", 2, until=3.0, now=0.0, blocked=False)
    assert _rank([module, ghost], policy=ClassPrecedence(), holdoffs=h) == [1]  # both failed: the module goes
    assert _rank([module, ghost], policy=ClassPrecedence(), holdoffs=h, now=3.5) == [2]  # and it is tried again
    far = _track(3, "screw", 2.5)  # out of every robot's reach
    assert _rank([module, far], policy=ClassPrecedence()) == [1]
    binless = _track(4, "screw", 0.0)
    assert _rank([module, binless], policy=ClassPrecedence(), others=(RobotSite("right", RIGHT.base_xyz, ALL - {"screw"}),),
                 me=RobotSite("left", LEFT.base_xyz, ALL - {"screw"})) == [1]


def test_a_view_that_may_be_the_object_another_robot_has_claimed_is_no_candidate():
    # two strips of one cover, each seen by one robot from home (WorldModel links them: maybe_same)
    north = _track(1, "battery_top", 0.0, 0.147, 0.13, maybe_same={2})
    south = _track(2, "battery_top", 0.0, -0.148, 0.13, maybe_same={1})
    assert sorted(_rank([north, south])) == [1, 2]  # nobody has claimed either
    north.state, north.owner = TrackState.CLAIMED, "right"
    assert _rank([north, south]) == []
    north.owner = "left"  # the robot's own claim keeps nothing from it
    assert _rank([north, south]) == [2]


def test_a_target_the_others_stood_in_the_way_of_ranks_last_until_one_of_them_moves():
    # Why: the timed hold-off (blocked_hold_s) ran out during the robot's wait before its next choice, so it
    # took the same blocked target again and again and never tried the next best (four robots, generated:116)
    near, far = _track(1, "leaf_cell", -0.2), _track(2, "leaf_cell", 0.1)
    h = HoldOffs()
    h.hold_off("left", 1, until=0.5, now=0.0, blocked=True, blockers=frozenset({"right"}))
    assert _rank([near, far], holdoffs=h, now=0.1) == [2]  # the hold-off itself: not a candidate
    assert _rank([near, far], holdoffs=h, now=1.0) == [2, 1]  # after it: still a candidate, but last
    h.moved_on("third")  # a robot that was not in the way moves: nothing changes
    assert _rank([near, far], holdoffs=h, now=1.0) == [2, 1]
    h.moved_on("right")
    assert _rank([near, far], holdoffs=h, now=1.0) == [1, 2]
    # a robot's own marks only: what the left robot found blocked is still the right robot's best
    h.hold_off("left", 2, until=0.5, now=0.0, blocked=True, blockers=frozenset({"third"}))
    assert _rank([near, far], holdoffs=h, now=1.0) == [1, 2]
    assert _rank([near, far], me=RIGHT, others=(LEFT,), holdoffs=h, now=1.0) == [2, 1]
    # an unreachable target (no robot in the way) is held off only for its time
    h2 = HoldOffs()
    h2.hold_off("left", 1, until=0.5, now=0.0, blocked=False)
    assert _rank([near, far], holdoffs=h2, now=1.0) == [1, 2]
