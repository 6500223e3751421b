"""The URDF (built from the DH table) agrees with the analytic solver, and IK round-trips."""

import math

import numpy as np
import pybullet as p
import pytest
from ur_analytic_ik import ur10

from bt_disasm.sim.kinematics import ArmKinematics, matrix_from_quat, pose_matrix, tool_down_rotation
from bt_disasm.sim.world import load_arm


@pytest.fixture(scope="module")
def arm():
    c = p.connect(p.DIRECT)
    body, links = load_arm(c, (0.3, -0.2, 0.1), 0.7)
    yield c, body, links
    p.disconnect(c)


def _link_T(c, body, link):
    s = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=c)
    return pose_matrix(s[4], matrix_from_quat(s[5]))


def test_urdf_flange_matches_analytic_fk(arm):
    c, body, links = arm
    kin = ArmKinematics.at((0.3, -0.2, 0.1), 0.7)
    rng = np.random.default_rng(0)
    worst_pos, worst_rot = 0.0, 0.0
    for _ in range(200):
        q = rng.uniform(-2 * math.pi, 2 * math.pi, 6)
        for j in range(6):
            p.resetJointState(body, j, q[j], physicsClientId=c)
        T_urdf = _link_T(c, body, links["flange"])
        T_dh = kin.flange_pose(q)
        worst_pos = max(worst_pos, float(np.abs(T_urdf[:3, 3] - T_dh[:3, 3]).max()))
        worst_rot = max(worst_rot, float(np.abs(T_urdf[:3, :3] - T_dh[:3, :3]).max()))
    assert worst_pos < 1e-6
    assert worst_rot < 1e-5  # PyBullet returns float32-rounded quaternions


def test_analytic_solver_base_frame_is_urdf_base_frame():
    T = ur10.forward_kinematics(0, 0, 0, 0, 0, 0)
    assert np.allclose(T[:3, 3], (-1.1843, -0.2561, 0.0116), atol=1e-3)


def test_ik_tool_round_trip_and_tool_offset(arm):
    c, body, links = arm
    kin = ArmKinematics.at((0.3, -0.2, 0.1), 0.7)
    target = pose_matrix((0.9, 0.1, 0.3), tool_down_rotation(0.4))
    sols = kin.ik_tool(target)
    assert sols, "pose should be reachable"
    for q in sols:
        assert np.allclose(kin.tool_pose(q), target, atol=1e-6)
        for j in range(6):
            p.resetJointState(body, j, q[j], physicsClientId=c)
        T_tool = _link_T(c, body, links["tool_link"])
        assert np.allclose(T_tool[:3, 3], target[:3, 3], atol=1e-5)


def test_ik_candidates_respect_bounds_and_sort_by_distance():
    kin = ArmKinematics.at((0, 0, 0), 0.0)
    target = pose_matrix((0.5, 0.3, 0.2), tool_down_rotation(0.0))
    lo, hi = np.full(6, -math.pi), np.full(6, math.pi)
    ref = np.array([2.4, -2.3, 1.7, -1.0, -1.57, -2.2])
    cands = kin.ik_tool_candidates(target, ref, lo, hi)
    assert cands
    d = [float(np.max(np.abs(q - ref))) for q in cands]
    assert d == sorted(d)
    assert all(np.all(q >= lo - 1e-9) and np.all(q <= hi + 1e-9) for q in cands)


def test_unreachable_pose_has_no_solution():
    kin = ArmKinematics.at((0, 0, 0), 0.0)
    assert kin.ik_tool(pose_matrix((3.0, 0, 0), tool_down_rotation(0))) == []
