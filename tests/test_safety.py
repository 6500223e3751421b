"""Scripted worst case: two robots ordered into the same region at once. The time-aware check serialises
them, execution in the simulator shows no contact, and the separation never drops below the safety distance.
A protective stop holds the later-starting robot when arms do get too close."""

import numpy as np
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.monitor import SafetyMonitor
from bt_disasm.planning.motion import MotionOptions, MotionService
from bt_disasm.planning.scene import PlanningScene
from bt_disasm.planning.trajectory import time_parameterize
from bt_disasm.sim.world import World
from bt_disasm.worldmodel import WorldModel


@pytest.fixture()
def cell_world():
    cell, pack = load_cell("ur10_x2"), load_pack("nissan_env200")
    world = World(cell, pack)
    scene = PlanningScene(world.fixtures, [(r.name, r.base_xyz, r.base_yaw, r.home_q) for r in cell.robots], floor_z=0.01)
    motion = MotionService(world, scene, WorldModel((-0.33, -0.23, 0.0), (0.33, 0.23, 0.15)), MotionOptions(), seed=1)
    monitor = SafetyMonitor(world, cell.safety_distance_m)
    world.on_physics_step = monitor
    yield world, motion, monitor
    scene.close()
    world.close()


def _to(motion, robot, xyz):
    q = motion.ik_goal(robot, motion.tool_poses_down(robot, np.array(xyz), 0.0), motion.start_q(robot))
    return motion.plan_to(robot, q, "test")


def test_two_robots_sent_to_the_same_spot_never_collide(cell_world):
    world, motion, monitor = cell_world
    home = {n: np.asarray(world.cell.robot(n).home_q) for n in world.robots}
    for round_ in range(3):
        # both want the middle of the pack, now; each then returns home
        for robot, dx in (("ur10_1", -0.01), ("ur10_2", 0.01)):
            motion.commit(robot, _to(motion, robot, [dx, 0.02 * round_, 0.16]), "reach")
            motion.commit(robot, motion.plan_to(robot, home[robot], "home"), "home")
        end = max(r.controller.busy_until for r in world.robots.values())
        while world.time < end + 0.2:
            world.step(1 / 30)
    assert monitor.collisions == []
    assert monitor.min_separation_m >= world.cell.safety_distance_m
    assert sum(1 for d in motion.stats.delays_s if d > 0) >= 3  # the second robot waited every round
    assert monitor.protective_stops == []


def test_protective_stop_holds_the_later_robot(cell_world):
    world, motion, monitor = cell_world
    # bypass the planner's conflict check: command both straight into the same spot
    goals = {
        r: motion.ik_goal(r, motion.tool_poses_down(r, np.array([0.0, 0.0, 0.16]), 0.0), motion.start_q(r))
        for r in ("ur10_1", "ur10_2")
    }
    for robot, start in (("ur10_1", 0.0), ("ur10_2", 0.3)):
        path = np.vstack([motion.start_q(robot), goals[robot]])
        world.robots[robot].controller.commit(start, time_parameterize(path, motion.opts.vmax, motion.opts.amax, method="trapezoid"))
    while world.time < 4.0:
        world.step(1 / 30)
    assert monitor.protective_stops, "the arms should have come too close"
    t, victim, other, d = monitor.protective_stops[0]
    assert victim == "ur10_2" and other == "ur10_1"
    assert monitor.collisions == []


def test_an_arm_left_inside_the_others_margin_backs_out_without_a_stop(cell_world):
    """Where a protective stop can leave two arms: closer than the margin, not touching. The robot still plans
    its way out (keeping at least the gap it has), and the monitor lets a motion that takes the arms apart go
    on: no stop, no contact."""
    world, motion, monitor = cell_world
    q1 = motion.ik_goal("ur10_1", motion.tool_poses_down("ur10_1", np.array([-0.02, 0.0, 0.16]), 0.0), motion.start_q("ur10_1"))
    for dx in np.arange(0.30, 0.0, -0.005):  # ur10_2's tool nearer and nearer: stop 1-2.5 cm apart
        q2 = motion.ik_goal("ur10_2", motion.tool_poses_down("ur10_2", np.array([dx, 0.0, 0.16]), 0.0), motion.start_q("ur10_2"))
        gap = motion.scene.min_robot_distance({"ur10_1": q1, "ur10_2": q2}, 0.3)
        if gap < 0.025:
            break
    assert 0.008 < gap < 0.025
    for robot, q in (("ur10_1", q1), ("ur10_2", q2)):
        world.robots[robot].controller.truncate(world.time, q)  # held there, as after a protective stop
    world.step(1 / 30)
    assert not motion.scene.state_valid("ur10_2", q2, motion.others_rest("ur10_2"), frozenset(), motion.opts.robot_margin)
    home = np.asarray(world.cell.robot("ur10_2").home_q, dtype=float)
    motion.commit("ur10_2", motion.plan_to("ur10_2", home, "home"), "home")  # was: "start state is invalid"
    while world.time < world.robots["ur10_2"].controller.busy_until + 0.2:
        world.step(1 / 30)
    assert np.allclose(world.robots["ur10_2"].q, home)
    assert monitor.protective_stops == [] and monitor.collisions == []
    assert monitor.below_safety_steps > 0  # it did start inside the safety distance
