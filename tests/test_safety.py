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
