"""Oracle detections go through mask -> depth -> deprojection and land within 5 mm of the true top centre."""

import numpy as np
import pybullet as p
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.perception.oracle import OraclePerception
from bt_disasm.sim.camera import RGBDCamera
from bt_disasm.sim.world import World


@pytest.fixture(scope="module")
def world():
    w = World(load_cell("ur10_x2"), load_pack("nissan_env200"))
    yield w
    w.close()


def _true_top(w, name):
    pos, orn = w.object_pose(name)
    top = pos.copy()
    top[2] += w.objects[name].spec.half_height
    return top


def test_cover_hides_everything_then_detections_are_accurate(world):
    w = world
    cell = w.cell
    orc = OraclePerception({o.body: o.spec.object_class for o in w.objects.values()}, {r.body for r in w.robots.values()})
    for robot in w.robots:
        dets = orc.detect(RGBDCamera(w, robot, cell.camera).capture())
        assert [w.body_to_object[d.instance_hint] for d in dets] == ["Battery_Top"]
    p.resetBasePositionAndOrientation(w.objects["Battery_Top"].body, [0, 2.0, 0.5], [0, 0, 0, 1], physicsClientId=w.client)
    seen = set()
    for robot in w.robots:
        image = RGBDCamera(w, robot, cell.camera).capture()
        for d in orc.detect(image):
            name = w.body_to_object[d.instance_hint]
            seen.add(name)
            err = np.linalg.norm(d.grasp_point - _true_top(w, name))
            assert err < 0.005, f"{robot} {name}: {err * 1000:.1f} mm"
            assert d.object_class == w.objects[name].spec.object_class
    # every object on top of its stack is seen; cells below the top of a stack are not (side faces only)
    assert {"Screw_1", "Screw_2", "Screw_3", "Screw_4", "Cable_1", "Cable_2", "Battery_Module"} <= seen
    assert {"Leaf_Cell_1_1", "Leaf_Cell_1_5", "Leaf_Cell_2_1", "Leaf_Cell_2_5"} <= seen
    assert not seen & {"Leaf_Cell_1_2", "Leaf_Cell_2_4"}
