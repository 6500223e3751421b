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
    frame: int = 0  # which rendering this is (a frame reused because nothing in view moved keeps its number)


# the view's edges are widened by this many pixels for the test of what it can show: bounding boxes hold the
# shapes (visual and collision geometry are the same in the UR10 and object models), the margin covers rounding
VIEW_MARGIN_PX = 2.0


@dataclass
class _Frame:
    T: np.ndarray
    state: dict[tuple[int, int], tuple]  # (body, link) -> its world pose then (position + orientation)
    boxes: dict[tuple[int, int], tuple]  # (body, link) -> its world AABB then
    image: CameraImage


class RGBDCamera:
    """``reuse_frames``: when the camera has not moved and nothing that moved since its last frame can be in view
    (every moved body's bounding boxes, before and after, lie outside the view), that frame's pixels are the
    ones a rendering would give: the frame is reused instead of rendered (TinyRenderer costs ~37 ms a frame;
    robots waiting for others look every 0.5 s at a scene that has not changed: over half of four robots' looks).
    ``verify_reuse`` renders anyway and raises if the pixels differ (for tests)."""

    VERIFY_REUSE = False  # the default of ``verify_reuse`` (tests set it)

    def __init__(self, world: World, robot: str, config: CameraConfig, reuse_frames: bool = False, verify_reuse: bool | None = None):
        self.world, self.robot, self.config = world, robot, config
        verify_reuse = self.VERIFY_REUSE if verify_reuse is None else verify_reuse
        c = config
        self.K = np.array([[c.fx, 0.0, c.width / 2], [0.0, c.fy, c.height / 2], [0.0, 0.0, 1.0]])
        self._proj = p.computeProjectionMatrixFOV(c.fov_v_deg, c.width / c.height, c.near, c.far)
        self.reuse_frames, self.verify_reuse = reuse_frames, verify_reuse
        self._last: _Frame | None = None
        self.frames = 0  # renderings
        self.reused = 0  # frames reused
        m = VIEW_MARGIN_PX
        # the view as half-spaces n . x_cam >= 0 (x right, y down, z forward): z >= near, z <= far, and the four
        # sides through the image's edges
        cx, cy = c.width / 2, c.height / 2
        self._planes = np.array([
            [0.0, 0.0, 1.0, -c.near], [0.0, 0.0, -1.0, c.far],
            [1.0, 0.0, (cx + m) / c.fx, 0.0], [-1.0, 0.0, (c.width - cx + m) / c.fx, 0.0],
            [0.0, 1.0, (cy + m) / c.fy, 0.0], [0.0, -1.0, (c.height - cy + m) / c.fy, 0.0],
        ])

    def pose(self) -> np.ndarray:
        pos, quat = self.world.link_pose(self.robot, "camera_link")
        T = np.eye(4)
        T[:3, :3] = matrix_from_quat(quat)
        T[:3, 3] = pos
        return T

    # ------------------------------------------------------------ what the view can show
    def _state(self) -> dict[tuple[int, int], tuple]:
        """Every robot link's and object's world pose (a robot's base is bolted down)."""
        w, c = self.world, self.world.client
        out: dict[tuple[int, int], tuple] = {}
        for r in w.robots.values():
            n = p.getNumJoints(r.body, physicsClientId=c)
            for li, st in enumerate(p.getLinkStates(r.body, list(range(n)), computeForwardKinematics=True, physicsClientId=c)):
                out[(r.body, li)] = st[4] + st[5]
        for o in w.objects.values():
            pos, orn = p.getBasePositionAndOrientation(o.body, physicsClientId=c)
            out[(o.body, -1)] = pos + orn
        return out

    def _aabb(self, key: tuple[int, int]) -> tuple:
        """The world AABB of link ``key`` = (body, link) (-1: the base)."""
        return p.getAABB(key[0], key[1], physicsClientId=self.world.client)

    def _in_view(self, T: np.ndarray, boxes: list) -> bool:
        """Can any of the boxes (world AABBs) show in a view from ``T``? False only when each box lies wholly
        outside one of the view's half-spaces."""
        R, t = T[:3, :3], T[:3, 3]
        for lo, hi in boxes:
            corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
            cam = (corners - t) @ R  # world -> camera: R^T (x - t)
            side = cam @ self._planes[:, :3].T + self._planes[:, 3]
            if not (side < 0).all(axis=0).any():
                return True
        return False

    def _reusable(self, T: np.ndarray, state: dict[tuple[int, int], tuple]) -> bool:
        last = self._last
        if last is None or not np.array_equal(last.T, T) or state.keys() != last.state.keys():
            return False
        return not any(self._in_view(T, [last.boxes[k], self._aabb(k)]) for k, s in state.items() if last.state[k] != s)

    def capture(self) -> CameraImage:
        T = self.pose()
        if self.reuse_frames:
            state = self._state()
            if self._reusable(T, state):
                self.reused += 1
                img = self._last.image
                if self.verify_reuse:
                    fresh = self._render(T, img.frame)
                    if not (np.array_equal(fresh.rgb, img.rgb) and np.array_equal(fresh.depth_m, img.depth_m)
                            and np.array_equal(fresh.seg_body, img.seg_body) and np.array_equal(fresh.seg_link, img.seg_link)):
                        raise AssertionError(f"{self.robot}: a reused frame differs from a fresh rendering at t={self.world.time:.3f}")
                return CameraImage(img.rgb, img.depth_m, img.seg_body, img.seg_link, img.K, img.T_world_cam, self.robot, self.world.time, img.frame)
            self.frames += 1
            image = self._render(T, self.frames)
            self._last = _Frame(T, state, {k: self._aabb(k) for k in state}, image)
            return image
        self.frames += 1
        return self._render(T, self.frames)

    def _render(self, T: np.ndarray, frame: int) -> CameraImage:
        c = self.config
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
        return CameraImage(rgba[:, :, :3].copy(), depth_m, body, link, self.K.copy(), T, self.robot, self.world.time, frame)
