"""The world's physics: what falls into a bin comes to rest on its floor (no object tunnels through it)."""

import numpy as np
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.sim.world import World
from bt_disasm.sim._pybullet import p


@pytest.fixture(scope="module")
def cell_pack():
    return load_cell("ur10_x2"), load_pack("nissan_env200")


@pytest.mark.parametrize("name", ["Screw_1", "Leaf_Cell_1_1", "Cable_1", "Battery_Top"])
def test_an_object_dropped_from_high_over_a_bin_rests_on_its_floor(cell_pack, name):
    # 0.4 m: faster than any drop the robots make (3 m/s at the floor, 5 cm a step at 60 Hz)
    cell, pack = cell_pack
    w = World(cell, pack)
    try:
        b = next(b for b in cell.bins if b.robot == "ur10_1" and b.object_class == w.objects[name].spec.object_class)
        o = w.objects[name]
        w.wake(name)
        p.resetBasePositionAndOrientation(o.body, [b.center[0], b.center[1], 0.4], [0, 0, 0, 1], physicsClientId=w.client)
        for _ in range(120):
            w.step(w.physics_dt)
        z = w.object_pose(name)[0][2]
        floor_top = 0.01
        assert z == pytest.approx(floor_top + o.spec.half_height, abs=0.002)
        assert not o.dynamic and not o.fallen  # settled and frozen where it lies
    finally:
        w.close()


UPRIGHT, ON_ITS_SIDE = [0, 0, 0, 1], list(p.getQuaternionFromEuler([np.pi / 2, 0, 0.3]))


@pytest.mark.parametrize("height", [0.12, 0.162, 0.25, 0.4])
@pytest.mark.parametrize("orientation", [UPRIGHT, ON_ITS_SIDE], ids=["upright", "on_its_side"])
def test_a_screw_dropped_off_the_bins_centre_rests_on_the_floor_whatever_its_height_and_way_up(cell_pack, height, orientation):
    # stepped half its 12 mm diameter at a time, a screw's flat face went into the 1 cm floor and stayed there
    # (generated:115), or through it (from 0.12 m here); the bins' drop spots lie off their centres like this
    cell, pack = cell_pack
    w = World(cell, pack)
    try:
        b = next(b for b in cell.bins if b.robot == "ur10_1" and b.object_class == "screw")
        o = w.objects["Screw_1"]
        w.wake("Screw_1")
        x, y = b.center[0] + b.size[0] / 4, b.center[1] + b.size[1] / 4
        p.resetBasePositionAndOrientation(o.body, [x, y, height], orientation, physicsClientId=w.client)
        for _ in range(150):
            w.step(w.physics_dt)
        lowest = p.getAABB(o.body, physicsClientId=w.client)[0][2]
        assert lowest == pytest.approx(0.01, abs=0.002)  # on the floor's top, not in it
        assert not o.dynamic and not o.fallen
    finally:
        w.close()


def test_an_object_below_the_table_is_out_of_the_world_and_frozen(cell_pack):
    cell, pack = cell_pack
    w = World(cell, pack)
    try:
        o = w.objects["Screw_1"]
        w.wake("Screw_1")
        p.resetBasePositionAndOrientation(o.body, [1.3, 1.1, -0.2], [0, 0, 0, 1], physicsClientId=w.client)  # off the table's edge
        for _ in range(5):
            w.step(w.physics_dt)
        assert o.fallen and not o.dynamic
        z = w.object_pose("Screw_1")[0][2]
        w.step(0.5)
        assert w.object_pose("Screw_1")[0][2] == pytest.approx(z)
    finally:
        w.close()
