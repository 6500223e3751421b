"""Eye-in-hand RGB-D camera with Kinect-like intrinsics, rendered by PyBullet.

Conventions: the optical frame is OpenCV's (x right, y down, z forward) and coincides with the axes of the
``camera_link`` (flange axes); depth is metric z-depth; segmentation holds PyBullet body ids (-1 background)
plus a link-index image so robot pixels can be told apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from bt_disasm.sim._pybullet import p

from bt_disasm.config import CameraConfig

from .kinematics import matrix_from_quat
from .world import World


@dataclass
class CameraImage:
    rgb: np.ndarray  # (H, W, 3) uint8
    depth_m: np.ndarray  # (H, W) float32, z-depth in metres
    seg_body: np.ndarray  # (H, W) int32 PyBullet body id, -1 background
    seg_link: np.ndarray  # (H, W) int32 link index (-1 base)
    K: np.ndarray  # 3x3 intrinsics
    T_world_cam: np.ndarray  # 4x4 pose of the optical frame in the world
    robot: str
    time: float


class RGBDCamera:
    def __init__(self, world: World, robot: str, config: CameraConfig):
        self.world, self.robot, self.config = world, robot, config
        c = config
        self.K = np.array([[c.fx, 0.0, c.width / 2], [0.0, c.fy, c.height / 2], [0.0, 0.0, 1.0]])
        self._proj = p.computeProjectionMatrixFOV(c.fov_v_deg, c.width / c.height, c.near, c.far)

    def pose(self) -> np.ndarray:
        pos, quat = self.world.link_pose(self.robot, "camera_link")
        T = np.eye(4)
        T[:3, :3] = matrix_from_quat(quat)
        T[:3, 3] = pos
        return T

    def capture(self) -> CameraImage:
        c = self.config
        T = self.pose()
        eye = T[:3, 3]
        fwd, down = T[:3, 2], T[:3, 1]
        view = p.computeViewMatrix(eye.tolist(), (eye + fwd).tolist(), (-down).tolist())
        w, h, rgba, depth, seg = p.getCameraImage(
            c.width,
            c.height,
            view,
            self._proj,
            renderer=p.ER_TINY_RENDERER,
            flags=p.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX,
            physicsClientId=self.world.client,
        )
        rgba = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)
        zbuf = np.asarray(depth, dtype=np.float32).reshape(h, w)
        depth_m = (c.far * c.near / (c.far - (c.far - c.near) * zbuf)).astype(np.float32)
        seg = np.asarray(seg, dtype=np.int64).reshape(h, w)
        body = np.where(seg >= 0, seg & ((1 << 24) - 1), -1).astype(np.int32)
        link = np.where(seg >= 0, (seg >> 24) - 1, -1).astype(np.int32)
        return CameraImage(rgba[:, :, :3].copy(), depth_m, body, link, self.K.copy(), T, self.robot, self.world.time)
