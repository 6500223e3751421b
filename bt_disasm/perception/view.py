"""What one camera image shows of a world point: where it projects, and whether it is in sight.

Why a module: the look that fuses detections (``Perceive``: is a track gone, is a lifted object's place seen
again?) and the decision whether a waiting robot's view covers what awaits a look ask the same question of the
same image; one answer keeps them from drifting apart.
"""

from __future__ import annotations

import numpy as np

HIDDEN_IN_FRONT_M = 0.01  # a surface this much nearer the camera than a point hides it
NEAR_M = 0.05  # points nearer the camera than this are not in its view


class ImageView:
    """One image (``sim.camera.CameraImage``) and the bodies that count as arms (what they cover is not seen)."""

    def __init__(self, image, robot_bodies: frozenset[int] | set[int]):
        self.image = image
        self.robot_bodies = robot_bodies
        self._T_cw = np.linalg.inv(image.T_world_cam)

    def pixel(self, point: np.ndarray) -> tuple[int, int, float] | None:
        """Where the camera sees ``point`` (u, v, its z-depth), None if out of view or behind an arm."""
        im, T_cw = self.image, self._T_cw
        pc = T_cw[:3, :3] @ point + T_cw[:3, 3]
        if pc[2] <= NEAR_M:
            return None
        h, w = im.depth_m.shape
        u = int(im.K[0, 0] * pc[0] / pc[2] + im.K[0, 2])
        v = int(im.K[1, 1] * pc[1] / pc[2] + im.K[1, 2])
        if not (0 <= u < w and 0 <= v < h) or im.seg_body[v, u] in self.robot_bodies:
            return None
        return u, v, float(pc[2])

    def sees(self, point: np.ndarray) -> bool:
        """``point``, or what lies below it, is in view and unhidden: nothing nearer the camera than the point
        (a carried object over the place it came from, an arm)."""
        px = self.pixel(point)
        return px is not None and bool(self.image.depth_m[px[1], px[0]] > px[2] - HIDDEN_IN_FRONT_M)

    def sees_below(self, point: np.ndarray, margin_m: float) -> bool:
        """The camera looks through ``point`` at a surface more than ``margin_m`` beyond it: nothing is there."""
        px = self.pixel(point)
        return px is not None and bool(self.image.depth_m[px[1], px[0]] > px[2] + margin_m)
