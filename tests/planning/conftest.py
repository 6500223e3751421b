"""The planning tests' cell: the two-robot cell and the shipped pack in PyBullet, a planning scene and an empty
world model, closed after the test."""

import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.planning.scene import PlanningScene
from bt_disasm.sim.world import World
from bt_disasm.worldmodel import WorldModel


@pytest.fixture()
def planning_cell():
    """(cell, pack, world, scene, model) of ur10_x2 with nissan_env200; a test builds its MotionService on them."""
    cell, pack = load_cell("ur10_x2"), load_pack("nissan_env200")
    world = World(cell, pack)
    scene = PlanningScene(world.fixtures, [(r.name, r.base_xyz, r.base_yaw, r.home_q) for r in cell.robots], floor_z=0.01)
    model = WorldModel((-0.33, -0.23, 0.0), (0.33, 0.23, 0.15))
    yield cell, pack, world, scene, model
    scene.close()
    world.close()
