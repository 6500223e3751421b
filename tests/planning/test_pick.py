"""Pick geometry that needs no simulator: what the cup passes over at a grasp."""

import numpy as np

from bt_disasm.planning.pick import passed_over
from bt_disasm.worldmodel import Track, WorldModel

HOVER = 0.002


def _model(*tracks: Track) -> WorldModel:
    model = WorldModel((-1, -1, 0), (1, 1, 1))
    for t in tracks:
        model.tracks[t.id] = t
    return model


def _cable(tid: int, y: float, top: float = 0.064, width: float = 0.0296) -> Track:
    return Track(tid, "cable", np.array([0.0, y, top]), (0.0, y, 0.157, width, 0.0), top, 1.0, 0.0, 0.0)


def test_the_cup_passes_over_cables_side_by_side_at_the_same_height():
    # four cables 37 mm apart (generated:27): the 22 mm cup overhangs each neighbour by about 0.2 mm
    cables = [_cable(i, 0.037 * i) for i in range(4)]
    model = _model(*cables)
    assert sorted(passed_over(model, cables[1], HOVER)) == [0, 2]
    assert passed_over(model, cables[0], HOVER) == [1]


def test_a_neighbour_higher_than_the_cup_bottom_is_not_passed_over():
    target = _cable(0, 0.0)
    taller = _cable(1, 0.037, top=target.top_z + HOVER)  # its top is level with the cup's bottom: it is hit
    just_lower = _cable(2, -0.037, top=target.top_z + HOVER / 2)
    model = _model(target, taller, just_lower)
    assert passed_over(model, target, HOVER) == [2]


def test_what_lies_far_from_the_cup_is_not_passed_over():
    target = _cable(0, 0.0)
    far = _cable(1, 0.08)  # edge 65 mm from the grasp point
    model = _model(target, far)
    assert passed_over(model, target, HOVER) == []
