"""The plain data a recording is made of: geometry, camera frames, 2-D detections.

Why apart from ``recorder``: the episode builds these without importing Rerun (about 0.4 s), and sends them to
the recorder process (``process``), which does.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np


@dataclass
class Geometry:
    """One collision/visual primitive of a link or object, expressed in the link/object frame.

    kind: "box" (size = full extents xyz) | "cylinder" (radius, length along local z) | "sphere" (radius) |
    "capsule" (radius, length between the cap centres, along local z; centred like PyBullet's capsule).
    """

    kind: str
    size: tuple[float, ...]
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quaternion_xyzw: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    color: tuple[int, int, int] = (180, 180, 180)


@dataclass
class Detection2D:
    """One detection in a camera image (pixels), with its deprojected world point when known."""

    label: str
    box_xyxy: Sequence[float]
    centroid_uv: Sequence[float]
    score: float = 1.0
    world_point: Sequence[float] | None = None


@dataclass
class CameraFrame:
    """One RGB-D(+segmentation) frame of a camera whose pose is given in the world (OpenCV axes: RDF)."""

    rgb: np.ndarray  # (H, W, 3) uint8 (an alpha channel is dropped)
    depth_m: np.ndarray  # (H, W) float32, metres
    segmentation: np.ndarray  # (H, W) int32 instance ids, 0 = background
    fx: float
    fy: float
    cx: float
    cy: float
    position: Sequence[float]
    quaternion_xyzw: Sequence[float]
    detections: list[Detection2D] = field(default_factory=list)
