"""Detections per camera frame: a frame the camera reused (nothing in view moved) gets its first detections.

Why: perception is a function of the pixels, and robots waiting for others look every 0.5 s at a scene that
has not changed (over half of the looks with four robots). The camera reuses such frames
(``sim.camera.RGBDCamera``, ``reuse_frames``); this wrapper skips detecting them again. It hands out copies, so
that what a caller does to a detection (fault injection adds pose noise) does not reach the next look.
"""

from __future__ import annotations

import dataclasses
from typing import Any


class FrameDetections:
    """``detect(image)`` of the wrapped perception, once per camera frame (``CameraImage.frame``; 0: unnumbered,
    always detected); everything else passes through."""

    def __init__(self, inner: Any):
        self.inner = inner
        self._last: dict[str, tuple[int, list]] = {}  # camera -> (frame, its detections)
        self.reused = 0

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.inner, name)

    def detect(self, image) -> list:
        hit = self._last.get(image.robot)
        if image.frame and hit is not None and hit[0] == image.frame:
            self.reused += 1
            return [dataclasses.replace(d) for d in hit[1]]
        dets = self.inner.detect(image)
        if image.frame:
            self._last[image.robot] = (image.frame, [dataclasses.replace(d) for d in dets])
        return dets
