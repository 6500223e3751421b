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
