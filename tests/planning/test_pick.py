"""Pick geometry that needs no simulator: what the cup passes over at a grasp."""

import numpy as np

from bt_disasm.config import BinConfig
from bt_disasm.planning.pick import drop_spot, drop_spots, passed_over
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


LEAF_BIN = BinConfig("leaf_cell_bin_1", "leaf_cell", (-0.48, 0.62), (0.34, 0.34, 0.12), "ur10_1")


def test_a_bin_has_as_many_drop_spots_side_by_side_as_objects_fit_inside_its_walls():
    spots = drop_spots(LEAF_BIN, 0.17, 0.13)  # a leaf cell: one along, two across the 0.32 m inside
    assert len(spots) == 2
    for s in spots:
        assert abs(s[0] - LEAF_BIN.center[0]) + 0.13 / 2 <= 0.17 - 0.01 + 1e-9  # inside the walls, with the margin
    assert len(drop_spots(LEAF_BIN, 0.30, 0.30)) == 1  # a big object: the centre only
    assert len(drop_spots(LEAF_BIN, 0.03, 0.03)) == 4  # at most two each way: none by the walls


def test_the_next_drop_goes_where_fewest_lie_nearest_the_robot_on_a_tie():
    base = (-0.56, 0.0, 0.0)
    first, several = drop_spot(LEAF_BIN, 0.17, 0.13, [], base)
    assert several
    near = min(drop_spots(LEAF_BIN, 0.17, 0.13), key=lambda s: np.hypot(s[0] - base[0], s[1] - base[1]))
    assert np.allclose(first, near)
    second, _ = drop_spot(LEAF_BIN, 0.17, 0.13, [tuple(first)], base)
    assert not np.allclose(second, first)  # the first spot has one: the other has none
    third, _ = drop_spot(LEAF_BIN, 0.17, 0.13, [tuple(first), tuple(second)], base)
    assert np.allclose(third, first)  # one each: nearest again
    only, several = drop_spot(LEAF_BIN, 0.30, 0.30, [tuple(first)] * 5, base)
    assert not several and np.allclose(only, LEAF_BIN.center)
