"""Vacuum gripper: no attach without contact; attach carries the object; release lets it fall."""

import numpy as np
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.sim.gripper import VacuumGripper
from bt_disasm.sim.kinematics import pose_matrix, tool_down_rotation
from bt_disasm.sim.world import World


class _Hold:
    """A trajectory stand-in that holds one configuration (the controller only needs these members)."""

    def __init__(self, q):
        self.positions = np.array([q, q])
        self.duration = 1e-3

    def sample(self, t):
        return self.positions[0]

    def sample_many(self, ts):
        return np.repeat(self.positions[:1], len(ts), axis=0)


@pytest.fixture()
def world():
    w = World(load_cell("ur10_x2"), load_pack("nissan_env200"))
    yield w
    w.close()


def _move_tool(w, robot, xyz):
    r = w.robots[robot]
    T = pose_matrix(xyz, tool_down_rotation(0.0))
    sols = r.kin.ik_tool_candidates(T, r.q, np.full(6, -2 * np.pi), np.full(6, 2 * np.pi))
    r.controller.truncate(w.time, sols[0])
    w.step(1 / 30)


def test_attach_needs_contact_then_carries_and_releases(world):
    w = world
    g = VacuumGripper(w, "ur10_1")
    top = w.object_pose("Battery_Top")[0]
    _move_tool(w, "ur10_1", top + [0, 0, 0.05])
    assert g.sense() is None
    assert not g.attach("Battery_Top")
    _move_tool(w, "ur10_1", top + [0, 0, 0.005 + 0.002])
    assert g.sense() == "Battery_Top"
    assert g.attach("Battery_Top")
    assert g.held == "Battery_Top"
    # lift 15 cm: the cover comes along
    for k in range(1, 16):
        _move_tool(w, "ur10_1", top + [0, 0, 0.007 + 0.01 * k])
    for _ in range(10):
        w.step(1 / 30)
    lifted = w.object_pose("Battery_Top")[0]
    assert lifted[2] > top[2] + 0.13
    assert g.release() == "Battery_Top"
    assert g.held is None
    for _ in range(60):
        w.step(1 / 30)
    assert w.object_pose("Battery_Top")[0][2] < lifted[2] - 0.05  # it fell back onto the tray


def test_an_object_resting_on_an_arm_is_not_frozen_in_place(world):
    """Objects that come to rest are frozen (made static) to keep the physics cheap, but not one that rests
    on an arm: a cable left on the cup at release used to freeze in mid-air once the arm had moved on."""
    import pybullet as p

    w = world
    r = w.robots["ur10_1"]
    lo, hi = p.getAABB(r.body, -1, physicsClientId=w.client)  # the base
    on_arm = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] + 0.01]
    on_table = [on_arm[0], on_arm[1] - 0.25, 0.02]  # beside the base, clear of the tray and the bins
    for name, xyz in (("Screw_1", on_arm), ("Screw_2", on_table)):
        w.wake(name)
        body = w.objects[name].body
        p.resetBasePositionAndOrientation(body, xyz, [0, 0, 0, 1], physicsClientId=w.client)
    for _ in range(90):  # 3 s
        w.step(1 / 30)
    assert w.objects["Screw_2"].dynamic is False  # at rest on the table: frozen
    assert w.objects["Screw_1"].dynamic is True
    assert w.object_pose("Screw_1")[0][2] > hi[2] - 0.01  # it rests on the base, not sunk through it
