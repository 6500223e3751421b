"""Parking poses (where a robot told to yield goes): free of the cell and of the others' rests, farther from
the tray than home, the same every time, and the cell's own park_q when it declares one."""

import dataclasses

import numpy as np
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.planning.motion import MotionOptions, MotionService
from bt_disasm.planning.parking import dist_to_polygon, parking_pose
from bt_disasm.planning.scene import PlanningScene
from bt_disasm.sim.world import World
from bt_disasm.worldmodel import WorldModel


@pytest.fixture(params=["ur10_x2", "ur10_x4"])
def cell_motion(request):
    cell, pack = load_cell(request.param), load_pack("generated:101")
    world = World(cell, pack)
    scene = PlanningScene(world.fixtures, [(r.name, r.base_xyz, r.base_yaw, r.home_q) for r in cell.robots], floor_z=0.01)
    motion = MotionService(world, scene, WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.15)), MotionOptions())
    yield cell, pack, motion
    scene.close()
    world.close()


def test_every_robot_has_a_free_parking_pose_away_from_the_tray(cell_motion):
    cell, pack, motion = cell_motion
    tray = np.array(pack.tray_corners())
    for rc in cell.robots:
        q = parking_pose(motion, cell, pack, rc.name)
        assert q is not None
        assert motion.scene.state_valid(rc.name, q, motion.others_rest(rc.name), frozenset(), motion.opts.robot_margin)
        park = min(dist_to_polygon(p, tray) for p in motion.scene.link_points(rc.name, q)[:, :2])
        home = min(dist_to_polygon(p, tray) for p in motion.scene.link_points(rc.name, rc.home_q)[:, :2])
        assert park > home + 0.2, (rc.name, park, home)
        assert np.array_equal(q, parking_pose(motion, cell, pack, rc.name))


def test_a_declared_park_q_is_used(cell_motion):
    cell, pack, motion = cell_motion
    mine = (1.0, -2.0, 1.5, -1.0, -1.57, 0.0)
    robots = (dataclasses.replace(cell.robots[0], park_q=mine), *cell.robots[1:])
    assert tuple(parking_pose(motion, dataclasses.replace(cell, robots=robots), pack, cell.robots[0].name)) == mine


def test_a_point_inside_the_polygon_is_at_distance_zero():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    assert dist_to_polygon(np.array([0.5, 0.5]), square) == 0.0
    assert dist_to_polygon(np.array([2.0, 0.5]), square) == pytest.approx(1.0)
