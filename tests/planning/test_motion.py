"""Planned motions in the real cell: every state of a planned path is collision-free, and a motion that
would meet another robot's committed trajectory is delayed instead of colliding."""

import numpy as np
import pytest

from bt_disasm.planning.motion import MotionOptions, MotionService
from bt_disasm.sim.kinematics import pose_matrix, tool_down_rotation


@pytest.fixture()
def setup(planning_cell):
    _, _, world, scene, model = planning_cell
    return world, scene, MotionService(world, scene, model, MotionOptions(), seed=3)


def _goal(motion, robot, xyz):
    return motion.ik_goal(robot, motion.tool_poses_down(robot, np.array(xyz), 0.0), motion.start_q(robot))


def test_every_state_of_a_planned_path_is_collision_free(setup):
    world, scene, motion = setup
    # from home to a pose behind a bin wall and back over the pack: the direct segment would not do
    for goal_xyz in ([-0.12, 0.62, 0.22], [0.2, 0.0, 0.25], [-0.85, -0.6, 0.2]):
        goal = _goal(motion, "ur10_1", goal_xyz)
        traj = motion.plan_to("ur10_1", goal, "test")
        ts = np.arange(0.0, traj.duration, 0.005)
        others = motion.others_rest("ur10_1")
        bad = [t for t, q in zip(ts, traj.sample_many(ts)) if not scene.state_valid("ur10_1", q, others)]
        assert not bad, f"{len(bad)} states in collision, first at t={bad[0]:.3f}"
        assert np.allclose(traj.positions[-1], goal)
        motion.controller("ur10_1").truncate(world.time, goal)


def test_conflicting_motion_is_delayed_not_collided(setup):
    world, scene, motion = setup
    # ur10_1 reaches to the middle of the pack; ur10_2 wants the same spot at the same time
    g1 = _goal(motion, "ur10_1", [0.0, 0.05, 0.22])
    seg1 = motion.commit("ur10_1", motion.plan_to("ur10_1", g1, "reach"), "reach")
    # ur10_1 goes home again right after, so ur10_2's goal is free once it has left
    back = motion.plan_to("ur10_1", np.asarray(world.cell.robot("ur10_1").home_q), "home")
    motion.commit("ur10_1", back, "home")
    g2 = _goal(motion, "ur10_2", [0.02, -0.02, 0.22])
    traj2 = motion.plan_to("ur10_2", g2, "reach")
    seg2 = motion.commit("ur10_2", traj2, "reach")
    assert seg2.start > world.time + 1e-9, "the second robot should have been delayed"
    assert motion.stats.delays_s[-1] > 0
    # sampled over the whole timeline, the arms never come closer than the safety distance
    ts = np.arange(0.0, seg2.end + 0.5, 0.01)
    q1 = motion.controller("ur10_1").q_many(ts)
    q2 = motion.controller("ur10_2").q_many(ts)
    d = min(scene.min_robot_distance({"ur10_1": a, "ur10_2": b}, 1.0) for a, b in zip(q1, q2))
    assert d >= motion.opts.safety_distance_m
    assert seg1.end > seg1.start


def test_a_claimed_pick_corridor_keeps_the_other_robot_out_until_released(setup):
    world, scene, motion = setup
    # ur10_1 will descend to (0, 0.05) and lift from there; ur10_2 wants to hover just beside that column
    down = _goal(motion, "ur10_1", [0.0, 0.05, 0.05])
    up = _goal(motion, "ur10_1", [0.0, 0.05, 0.20])
    column = (0.0, 0.05, 0.10, 0.10, 0.0, 0.02, 0.15)
    beside = _goal(motion, "ur10_2", [0.02, 0.02, 0.12])
    others = motion.others_rest("ur10_2")
    assert scene.state_valid("ur10_2", beside, others, robot_margin=motion.opts.robot_margin)
    assert scene.claim_blocked("ur10_1", [down, up], column, {"ur10_2": beside}, motion.opts.robot_margin)
    scene.claim("ur10_1", [down, up], column)
    assert not scene.state_valid("ur10_2", beside, others, robot_margin=motion.opts.robot_margin)
    scene.release("ur10_1")
    assert scene.state_valid("ur10_2", beside, others, robot_margin=motion.opts.robot_margin)


def test_a_goal_blocked_only_by_another_robot_raises_blocked_not_unreachable(setup):
    from bt_disasm.planning.errors import BlockedError, MotionError

    world, scene, motion = setup
    g1 = _goal(motion, "ur10_1", [0.0, 0.0, 0.12])
    motion.commit("ur10_1", motion.plan_to("ur10_1", g1, "reach"), "reach")  # it will rest there
    poses = motion.tool_poses_down("ur10_2", np.array([0.0, 0.0, 0.12]), 0.0)
    with pytest.raises(BlockedError):
        motion.ik_goal("ur10_2", poses, motion.start_q("ur10_2"))
    # a pose below the table is out of reach whatever the others do: a plain MotionError
    with pytest.raises(MotionError) as info:
        motion.ik_goal("ur10_2", motion.tool_poses_down("ur10_2", np.array([0.0, 0.0, -0.2]), 0.0), motion.start_q("ur10_2"))
    assert not isinstance(info.value, BlockedError)


def _ur10_2_at_distance(motion, scene, q1, target_m):
    """A configuration of ur10_2 reaching towards ur10_1 (resting at ``q1``) that is ``target_m`` from it."""
    tip = scene.arms["ur10_1"].kin.tool_pose(q1)[:3, 3]
    start = motion.start_q("ur10_2")

    def at(f):  # from 0.35 m beside ur10_1's tool, towards it, 0.15 m up
        arm = scene.arms["ur10_2"]  # IK alone: ik_goal keeps out of the margin
        T = motion.tool_poses_down("ur10_2", tip + np.array([0.35 * (1 - f), 0.0, 0.15]), 0.0)[0]
        q = arm.kin.ik_tool_candidates(T, start, arm.lower, arm.upper)[0]
        return q, scene.min_robot_distance({"ur10_1": q1, "ur10_2": q}, 1.0)

    lo, hi = 0.0, 1.0  # distance falls as f grows
    for _ in range(30):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if at(mid)[1] > target_m else (lo, mid)
    return at(lo)


def test_a_graze_of_a_robot_at_rest_that_the_planner_let_pass_is_not_waited_on(setup):
    # generated:103, four robots: a straight move to the bin came 0.5 mm inside the margin of a robot at rest,
    # between two states the planner had checked; the commitment check then refused it every retry, and
    # waiting could not help (the other was not going anywhere): the run stalled
    from bt_disasm.planning.errors import ConflictError
    from bt_disasm.planning.trajectory import time_parameterize

    world, scene, motion = setup
    g1 = _goal(motion, "ur10_1", [0.0, 0.05, 0.22])
    motion.commit("ur10_1", motion.plan_to("ur10_1", g1, "reach"), "reach")
    margin, graze = motion.opts.robot_margin, motion.opts.rest_graze_m
    start = motion.start_q("ur10_2")
    near, d = _ur10_2_at_distance(motion, scene, g1, margin - graze / 2)
    assert margin - graze < d < margin
    seg = motion.commit("ur10_2", time_parameterize(np.vstack([start, near]), motion.opts.vmax, motion.opts.amax, method="trapezoid"), "reach")
    assert seg.start == pytest.approx(world.time)  # at once: ur10_1 is at rest by then, and the graze is within the tolerance
    motion.controller("ur10_2").truncate(world.time, start)
    closer, d = _ur10_2_at_distance(motion, scene, g1, margin - 2 * graze)
    assert d < margin - graze
    with pytest.raises(ConflictError):
        motion.commit("ur10_2", time_parameterize(np.vstack([start, closer]), motion.opts.vmax, motion.opts.amax, method="trapezoid"), "reach")
