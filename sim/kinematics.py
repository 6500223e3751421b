"""UR10 kinematics in world coordinates: analytic FK/IK (ur-analytic-ik) plus the robot's base placement.

Why a module of its own: the planner, the behaviours and the tests need tool poses and IK solutions without
a PyBullet client. The URDF in assets/ is built from the same DH table, so the solver's base frame *is* the
URDF base_link frame (no offset; verified by tests/sim/test_kinematics.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from ur_analytic_ik import ur10

from .urdf import TOOL_LENGTH


def rot_z(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def pose_matrix(position, rotation: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = rotation
    T[:3, 3] = position
    return T


def tool_down_rotation(yaw: float) -> np.ndarray:
    """Tool z pointing down (world -z), tool x at ``yaw`` in the world xy plane."""
    x = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    z = np.array([0.0, 0.0, -1.0])
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """Quaternion (x, y, z, w) of a rotation matrix."""
    m = R
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    q = np.array([x, y, z, w])
    return q / np.linalg.norm(q)


def matrix_from_quat(q) -> np.ndarray:
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


TCP = pose_matrix((0.0, 0.0, TOOL_LENGTH), np.eye(3))
TCP_INV = np.linalg.inv(TCP)


@dataclass
class ArmKinematics:
    """FK and IK of one UR10 placed at ``base`` (4x4 world pose of base_link)."""

    base: np.ndarray

    def __post_init__(self) -> None:
        self.base_inv = np.linalg.inv(self.base)

    @classmethod
    def at(cls, xyz, yaw: float) -> ArmKinematics:
        return cls(pose_matrix(xyz, rot_z(yaw)))

    def flange_pose(self, q) -> np.ndarray:
        return self.base @ ur10.forward_kinematics(*[float(v) for v in q])

    def tool_pose(self, q) -> np.ndarray:
        return self.flange_pose(q) @ TCP

    def ik_tool(self, T_tool_world: np.ndarray) -> list[np.ndarray]:
        """All IK solutions (in [-pi, pi]) placing the tool tip at the world pose; [] if unreachable."""
        T = self.base_inv @ T_tool_world @ TCP_INV
        return [np.asarray(s, dtype=float) for s in ur10.inverse_kinematics(T)]

    def ik_tool_candidates(self, T_tool_world: np.ndarray, q_ref, lower, upper) -> list[np.ndarray]:
        """IK solutions with every 2*pi-equivalent inside the bounds, sorted by distance to ``q_ref``."""
        q_ref = np.asarray(q_ref, dtype=float)
        out: list[np.ndarray] = []
        for sol in self.ik_tool(T_tool_world):
            # for each joint pick the 2*pi-shift closest to the reference that stays inside the bounds
            q = sol.copy()
            ok = True
            for j in range(6):
                best = None
                for k in (-2, -1, 0, 1, 2):
                    v = sol[j] + 2 * math.pi * k
                    if lower[j] - 1e-9 <= v <= upper[j] + 1e-9 and (best is None or abs(v - q_ref[j]) < abs(best - q_ref[j])):
                        best = v
                if best is None:
                    ok = False
                    break
                q[j] = best
            if ok:
                out.append(q)
        out.sort(key=lambda q: float(np.max(np.abs(q - q_ref))))
        return out
