"""WorldModel: lifting an object away makes what lay under it stale (it was seen only in part, from the side)
until a camera sees it again (RankTargets skips stale tracks: a fresh look first)."""

import numpy as np

from bt_disasm.perception.detection import Detection
from bt_disasm.worldmodel import TrackState, WorldModel


def _det(z: float, cx: float = 0.2, cy: float = 0.1) -> Detection:
    return Detection("leaf_cell", 0.9, "r", (0.0, 0.0), (0, 0, 1, 1), np.array([cx, cy, z]), (cx, cy, 0.16, 0.18, 0.0), z, 500, False)


def test_lifting_an_object_makes_the_one_under_it_stale_until_seen_again():
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    top, under = m.update([_det(0.05), _det(0.04)], 1.0, tools=[])
    beside = m.update([_det(0.04, cx=-0.2)], 1.0, tools=[])[0]
    assert m.covered(under) and not under.stale
    m.set_state(top.id, TrackState.GRASPED, "ur10_1")
    assert under.stale and not m.covered(under)
    assert not beside.stale  # not under it
    m.update([_det(0.04)], 2.0, tools=[])  # a fresh look at it
    assert not under.stale and under.last_seen == 2.0


def test_set_for_a_detector_that_misses_a_new_track_waits_for_a_second_sighting_and_a_loss_needs_a_streak():
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    assert not m.update([_det(0.04)], 1.0, tools=[])[0].stale  # default: picked on first sight
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    m.confirm_new, m.misses_to_lose = True, 3
    (tr,) = m.update([_det(0.04)], 1.0, tools=[])
    assert tr.stale
    m.update([_det(0.04)], 2.0, tools=[])
    assert not tr.stale and tr.observations == 2
    for k in range(3):
        m.update([], 3.0 + k, tools=[], view_check=lambda t: True)
        assert (tr.state == TrackState.LOST) == (k == 2)


def test_a_new_track_near_where_a_dropped_object_fell_finds_it_again():
    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    m.missing[7] = ("leaf_cell", np.array([0.2, 0.1]))
    m.update([_det(0.02, cx=-0.2)], 1.0, tools=[])  # another leaf cell, far off
    assert 7 in m.missing
    m.update([_det(0.02, cx=0.25)], 2.0, tools=[])
    assert m.missing == {}
