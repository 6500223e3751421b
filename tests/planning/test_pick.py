"""Pick geometry that needs no simulator: what the cup passes over at a grasp."""

import numpy as np
import pytest

from bt_disasm.config import BinConfig
from bt_disasm.planning.pick import CUP_EDGE_M, diagonal_turn, drop_spot, drop_spots, grasp_pose, passed_over, pregrasp_points
from bt_disasm.sim.urdf import CUP_RADIUS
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


def test_tall_objects_spread_over_a_finer_grid_before_a_pile_stands_above_the_walls():
    # cylindrical cells standing 65 mm tall in a bin with 12 cm walls: four spots held 14 of them two high
    base = (-0.56, 0.0, 0.0)
    earlier: list[tuple[float, float, float]] = []
    for _ in range(14):
        spot, several = drop_spot(LEAF_BIN, 0.021, 0.021, earlier, base, height_m=0.065)
        assert several
        earlier.append((float(spot[0]), float(spot[1]), 0.065))
    piles = {}
    for x, y, h in earlier:
        piles[(round(x, 4), round(y, 4))] = piles.get((round(x, 4), round(y, 4)), 0.0) + h
    assert max(piles.values()) <= LEAF_BIN.size[2]  # none above the walls
    assert len(piles) == 14  # each on the floor: a 2 x 2 grid, then 3 x 3, then 4 x 4
    # flat objects stay on the 2 x 2 grid (the old spots, away from the walls), however many
    flat: list[tuple[float, float, float]] = []
    for _ in range(16):
        spot, _ = drop_spot(LEAF_BIN, 0.03, 0.03, flat, base, height_m=0.0095)
        flat.append((float(spot[0]), float(spot[1]), 0.0095))
    assert len({(round(x, 4), round(y, 4)) for x, y, _ in flat}) == 4
    # a big object has one spot whatever the pile
    only, several = drop_spot(LEAF_BIN, 0.30, 0.30, [(*LEAF_BIN.center, 0.1)] * 3, base, height_m=0.05)
    assert not several and np.allclose(only, LEAF_BIN.center)


def test_picks_go_over_the_centre_first_then_off_it_as_far_as_the_cup_seals_on_the_face():
    # a 7 cm x 26 cm cell turned 30 degrees: across it the cup can move 35 - 22 - 3 = 10 mm, along it no farther
    # than its radius (the object's centre stays under the cup's face)
    import math
    from types import SimpleNamespace

    cell = SimpleNamespace(approach_height_m=0.1)
    yaw = math.radians(30)
    t = Track(1, "leaf_cell", np.array([0.2, -0.1, 0.02]), (0.2, -0.1, 0.07, 0.26, yaw), 0.02, 1.0, 0.0, 0.0)
    pts = pregrasp_points(cell, t)
    assert np.allclose(pts[0], [0.2, -0.1, 0.12])
    assert len(pts) == 9 and all(abs(p[2] - 0.12) < 1e-12 for p in pts)
    c, s = math.cos(yaw), math.sin(yaw)
    local = [(c * (p[0] - 0.2) + s * (p[1] + 0.1), -s * (p[0] - 0.2) + c * (p[1] + 0.1)) for p in pts[1:]]
    across = 0.035 - CUP_RADIUS - CUP_EDGE_M
    assert max(abs(x) for x, _ in local) == pytest.approx(across)
    assert max(abs(y) for _, y in local) == pytest.approx(CUP_RADIUS)
    # every point keeps the cup's rim on the face
    assert all(abs(x) + CUP_RADIUS <= 0.035 - CUP_EDGE_M + 1e-9 and abs(y) + CUP_RADIUS <= 0.13 for x, y in local)
    # a screw's top is narrower than the cup: only its centre
    screw = Track(2, "screw", np.array([0, 0, 0.06]), (0, 0, 0.009, 0.009, 0.0), 0.06, 1.0, 0.0, 0.0)
    assert len(pregrasp_points(cell, screw)) == 1


def test_the_grasp_goes_straight_down_from_a_pregrasp_off_centre_and_to_the_centre_from_elsewhere():
    t = Track(1, "leaf_cell", np.array([0.2, -0.1, 0.02]), (0.2, -0.1, 0.07, 0.26, 0.0), 0.02, 1.0, 0.0, 0.0)
    above = np.eye(4)
    above[:3, 3] = [0.21, -0.1, 0.12]  # 10 mm off the centre
    assert np.allclose(grasp_pose(t, above, HOVER)[:3, 3], [0.21, -0.1, 0.022])
    above[:3, 3] = [0.5, 0.3, 0.4]  # not over the cell (a tree that grasps without a pregrasp)
    assert np.allclose(grasp_pose(t, above, HOVER)[:3, 3], [0.2, -0.1, 0.022])


@pytest.fixture()
def cell_motion(planning_cell):
    from bt_disasm.planning.motion import MotionOptions, MotionService

    cell, pack, world, scene, model = planning_cell
    return cell, pack, model, MotionService(world, scene, model, MotionOptions(), seed=0)


def test_the_lift_goes_back_up_past_what_the_descent_was_let_pass(cell_motion):
    # generated:183: a look took part of a cable for a plate 12 mm above it, overlapping it. The descent passes
    # through it (what overlaps a target counts as its stack); the lift must too, or the cable stays on the cup
    from bt_disasm.planning.errors import MotionError
    from bt_disasm.planning.pick import lift, lift_pose, stack_bodies
    from bt_disasm.sim.kinematics import pose_matrix, tool_down_rotation
    from bt_disasm.worldmodel import TrackState

    cell, pack, model, motion = cell_motion
    target = Track(1, "cable", np.array([-0.05, 0.05, 0.07]), (-0.05, 0.05, 0.15, 0.03, 0.0), 0.07, 1.0, 0.0, 0.0)
    phantom = Track(2, "plate", np.array([-0.05, 0.05, 0.082]), (-0.05, 0.05, 0.12, 0.05, 0.0), 0.082, 1.0, 0.0, 0.0)
    model.tracks.update({1: target, 2: phantom})
    robot = "ur10_1"
    T = pose_matrix(target.grasp_point + [0, 0, HOVER], tool_down_rotation(0.0))
    q = motion.ik_goal(robot, [T], motion.start_q(robot), ignore=stack_bodies(motion, model, target, HOVER))
    motion.controller(robot).truncate(motion.world.time, q)  # the cup is down on the cable
    model.set_state(1, TrackState.GRASPED, robot)
    motion.scene.attach(robot, target, q)
    motion.sync()

    traj = lift(motion, cell, pack, model, robot, target, HOVER)
    top = motion.scene.arms[robot].kin.tool_pose(traj.positions[-1])
    assert top[2, 3] == pytest.approx(lift_pose(cell, pack, T)[2, 3], abs=1e-3)
    assert np.allclose(top[:2, 3], T[:2, 3], atol=1e-3)  # straight up
    with pytest.raises(MotionError, match="in collision"):  # checked against the phantom, the lift had no way up
        motion.cartesian(robot, [lift_pose(cell, pack, T)], frozenset(), "lift", check_held=False)


def test_the_lift_column_of_a_piece_holds_every_piece_it_may_be_one_object_with(cell_motion):
    # generated:102: the column of a cover piece 8 cm short of ur10_2's side let ur10_1 lift the real cover 2.9 cm
    # from ur10_2's arm
    from bt_disasm.perception.detection import Detection
    from bt_disasm.planning.pick import pick_corridor, stack_bodies
    from bt_disasm.sim.kinematics import pose_matrix, tool_down_rotation

    cell, pack, model, motion = cell_motion

    def strip(cy: float) -> Detection:
        return Detection("battery_top", 0.9, "cam", (0.0, 0.0), (0, 0, 1, 1), np.array([0.0, cy, 0.13]), (0.0, cy, 0.6, 0.2, 0.0), 0.13, 900, True)

    (near,) = model.update([strip(0.1)], 0.0, tools=[], seen_empty=lambda p: False)
    (far,) = model.update([strip(-0.1)], 0.0, tools=[], seen_empty=lambda p: False)
    assert near.maybe_same == {far.id}
    robot = "ur10_1"
    T_pre = pose_matrix(near.grasp_point + [0, 0, cell.approach_height_m], tool_down_rotation(0.0))
    ignore = stack_bodies(motion, model, near, HOVER)
    q_pre = motion.ik_goal(robot, [T_pre], motion.start_q(robot), ignore=ignore)
    _, column = pick_corridor(motion, cell, pack, robot, near, q_pre, T_pre, ignore, HOVER)
    assert column[:5] == pytest.approx(model.extent(near))
    assert column[3] == pytest.approx(0.4)  # both strips, not the near one's 0.2 m


def test_an_object_longer_than_its_bin_fits_along_the_diagonal_if_it_is_narrow_enough():
    # a 36 cm bus bar, 2.5 cm wide, in a 30 cm square bin: 45 degrees, 1 cm from the walls; 45 cm does not fit
    assert np.degrees(diagonal_turn(0.36, 0.025, 0.30, 0.30)) == pytest.approx(45.0)
    assert diagonal_turn(0.36, 0.06, 0.30, 0.30) is None  # too wide for the diagonal
    assert diagonal_turn(0.45, 0.02, 0.30, 0.30) is None
    assert diagonal_turn(0.20, 0.10, 0.30, 0.30) == 0.0  # what fits square on stays square on
    # an oblong bin: the turn that leaves the most room, under 45 degrees, and the object really fits there
    turn = diagonal_turn(0.48, 0.03, 0.46, 0.30)
    assert 0.0 < np.degrees(turn) < 45.0
    c, s = np.cos(turn), np.sin(turn)
    assert 0.48 * c + 0.03 * s <= 0.46 - 0.02 and 0.48 * s + 0.03 * c <= 0.30 - 0.02
