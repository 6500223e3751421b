"""Oracle perception: instance masks straight from PyBullet's segmentation buffer.

Why it exists: a reference for the learned model and a fast default for planning research. It still goes
through the same mask -> depth -> deprojection path as the learned model, so its errors are real geometry
errors, not a copy of ground truth.
"""

from __future__ import annotations

import numpy as np

from bt_disasm.sim.camera import CameraImage

from .detection import Detection, detection_from_mask


class OraclePerception:
    name = "oracle"

    def __init__(self, body_classes: dict[int, str], robot_bodies: set[int]):
        self.body_classes = body_classes
        self.robot_bodies = robot_bodies

    def detect(self, image: CameraImage) -> list[Detection]:
        seg = image.seg_body
        blocked = np.isin(seg, list(self.robot_bodies))
        out: list[Detection] = []
        for body in np.unique(seg):
            cls = self.body_classes.get(int(body))
            if cls is None:
                continue
            det = detection_from_mask(
                seg == body, image.depth_m, image.K, image.T_world_cam, cls, 1.0, image.robot, blocked, int(body)
            )
            if det is not None:
                out.append(det)
        return out
