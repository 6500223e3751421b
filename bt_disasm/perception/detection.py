"""From an instance mask to a 3D detection: the paper's path (mask -> centroid, Eq. 1 -> depth -> intrinsics,
Eq. 2-3 -> camera-to-world), made robust to the side faces a tilted camera sees.

Why the top-surface step: a mask of a box seen at an angle includes side faces, which drag the 2-D centroid
away from the point a vacuum cup should touch. Deprojecting every mask pixel and keeping the highest surface
gives the top face; the grasp point is the centre of its minimum-area rectangle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np

TOP_BAND_M = 0.004  # points within this of the top surface belong to it
TOP_PERCENTILE = 98.0  # the top surface's height: this percentile of the mask's heights (a few stray pixels above it)
MIN_TOP_PIXELS = 12
MIN_TOP_EXTENT_M = 0.008
MIN_TOP_FILL = 0.35  # share of its bounding rectangle a top face covers (two side faces seen round a corner: an L)
FILL_CELL_M = 0.005
OCCLUDER_ABOVE_M = 0.05  # a neighbouring pixel this much higher than the top face is something in front of it
# PyBullet's TinyRenderer puts pixel (u, v) at this offset from the pinhole model with the principal point at
# (W/2, H/2); measured on rendered boxes (tests/perception/test_oracle.py keeps it honest).
PIXEL_OFFSET_UV = (0.0, 1.0)  # a vertical side face has ~0 extent across; a screw head is 18 mm


@dataclass
class Detection:
    """One object seen by one camera, in world coordinates."""

    object_class: str
    score: float
    camera: str
    centroid_uv: tuple[float, float]  # Eq. 1: mask centroid, pixels
    box_xyxy: tuple[int, int, int, int]
    grasp_point: np.ndarray  # (3,) top-face centre, world
    footprint: tuple[float, float, float, float, float]  # cx, cy, sx, sy, yaw (world xy, top face)
    top_z: float
    pixels: int
    partial: bool  # touches the image border or a robot: geometry may be incomplete
    occluded: bool = False  # something well above it (an arm, a carried object) hides part of it
    instance_hint: int | None = None  # oracle only: the simulator's body id (never used for association)
    mask: np.ndarray | None = field(default=None, repr=False)
    # the visible top face's outline (convex hull, world x, y): what a view cut at its border really saw. The
    # footprint's rectangle of such a view may be turned along the border and reach past the object
    top_hull_xy: np.ndarray | None = field(default=None, repr=False)


def deproject(us: np.ndarray, vs: np.ndarray, depth: np.ndarray, K: np.ndarray, T_world_cam: np.ndarray) -> np.ndarray:
    """Pixels (u, v) at metric z-depth to world points (Eq. 2 inverted): X = (u - cx) Z / fx, Y = (v - cy) Z / fy."""
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    z = depth
    x = (us + PIXEL_OFFSET_UV[0] - cx) * z / fx
    y = (vs + PIXEL_OFFSET_UV[1] - cy) * z / fy
    pc = np.stack([x, y, z], axis=-1)
    return pc @ T_world_cam[:3, :3].T + T_world_cam[:3, 3]


def percentile(values: np.ndarray, q: float) -> float:
    """``np.percentile(values, q)`` (linear interpolation), to the last bit, in one partition: numpy's own
    spends ~80 us per call in Python around it, and a look asks it twice for each of a dozen masks."""
    n = values.size
    vi = (n - 1) * (q / 100.0)
    lo = math.floor(vi)
    hi = min(lo + 1, n - 1)
    part = np.partition(values, [lo, hi, n - 1])
    if math.isnan(part[-1]):
        return float(np.percentile(values, q))  # numpy's NaN rules
    a, b, t = float(part[lo]), float(part[hi]), vi - lo
    d = b - a
    return b - d * (1 - t) if t >= 0.5 else a + d * t  # numpy's _lerp, both branches


def median(values: np.ndarray) -> float:
    """``np.median(values)``, to the last bit, in one partition (see ``percentile``)."""
    n = values.size
    kth = [n // 2 - 1, n // 2] if n % 2 == 0 else [(n - 1) // 2]
    part = np.partition(values, [*kth, n - 1])
    if math.isnan(part[-1]):
        return float(np.median(values))
    return (float(part[kth[0]]) + float(part[kth[-1]])) / 2.0 if n % 2 == 0 else float(part[kth[0]])


def _occupied_cells(cells: np.ndarray) -> int:
    """How many distinct (i, j) grid cells ``cells`` (N, 2 int) covers: a bitmap over their bounding box,
    linear in N (``np.unique(axis=0)`` sorts rows, tens of ms for a cover's 60 000 points)."""
    lo = cells.min(axis=0)
    span = cells.max(axis=0) - lo + 1
    seen = np.zeros(int(span[0]) * int(span[1]), bool)
    seen[(cells[:, 0] - lo[0]) * span[1] + (cells[:, 1] - lo[1])] = True
    return int(np.count_nonzero(seen))


def detection_from_mask(
    mask: np.ndarray,
    depth: np.ndarray,
    K: np.ndarray,
    T_world_cam: np.ndarray,
    object_class: str,
    score: float,
    camera: str,
    blocked: np.ndarray | None = None,
    instance_hint: int | None = None,
    box: tuple[int, int, int, int] | None = None,
    top_percentile: float = TOP_PERCENTILE,
) -> Detection | None:
    """A Detection from a boolean mask, or None if no usable top face is visible.

    ``blocked`` marks pixels of things that may occlude (robots): a mask touching them or the image border is
    flagged ``partial``. One beside anything well above its top face (an arm, a carried object) is also
    ``occluded``: its footprint and grasp point are likely those of the visible part only. ``box`` (x, y, w,
    h), when known, must contain the whole mask; it only saves scanning the rest of the image.
    ``top_percentile``: which percentile of the mask's heights is taken as its top surface.
    """
    if box is not None:  # (x, y, w, h) that holds every mask pixel: the same pixels, in the same order, sooner
        x, y, bw, bh = box
        vs, us = np.nonzero(mask[y : y + bh, x : x + bw])
        vs, us = vs + y, us + x
    else:
        vs, us = np.nonzero(mask)
    if len(us) < MIN_TOP_PIXELS:
        return None
    pts = deproject(us.astype(np.float64), vs.astype(np.float64), depth[vs, us].astype(np.float64), K, T_world_cam)
    z_top = percentile(pts[:, 2], top_percentile)
    # the band around the top height, bounded above too: a few mask pixels on something higher (the edge of a
    # carried object or an arm passing over) must not widen the top face
    top = pts[np.abs(pts[:, 2] - z_top) <= TOP_BAND_M]
    if len(top) < MIN_TOP_PIXELS:
        return None
    rect = cv2.minAreaRect(top[:, :2].astype(np.float32) * 1000.0)  # mm for numerical comfort
    (cx, cy), (sx, sy), ang = rect
    if min(sx, sy) / 1000.0 < MIN_TOP_EXTENT_M:
        return None  # a side face, not a surface a cup can grip
    n_cells = _occupied_cells(np.floor(top[:, :2] / FILL_CELL_M).astype(np.int64))
    rect_cells = max(1.0, (sx / 1000.0 / FILL_CELL_M + 1) * (sy / 1000.0 / FILL_CELL_M + 1))
    if n_cells / rect_cells < MIN_TOP_FILL:
        return None  # the top edges of two side faces (an object under another, seen round its corner)
    h, w = mask.shape
    partial = bool(us.min() == 0 or vs.min() == 0 or us.max() == w - 1 or vs.max() == h - 1)
    top_z = median(top[:, 2])
    # the 2-px ring round the mask, computed in the mask's bounding box plus the dilation's reach (the same
    # pixels as dilating the whole image, at a fraction of the cost for small masks)
    y0, y1, x0, x1 = max(0, int(vs.min()) - 2), min(h, int(vs.max()) + 3), max(0, int(us.min()) - 2), min(w, int(us.max()) + 3)
    sub = mask[y0:y1, x0:x1]
    ring = cv2.dilate(sub.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool) & ~sub
    if blocked is not None and not partial:
        partial = bool((ring & blocked[y0:y1, x0:x1]).any())
    rv, ru = np.nonzero(ring)
    rv, ru = rv + y0, ru + x0
    rz = deproject(ru.astype(np.float64), rv.astype(np.float64), depth[rv, ru].astype(np.float64), K, T_world_cam)[:, 2]
    occluded = bool((rz > top_z + OCCLUDER_ABOVE_M).any())
    partial = partial or occluded
    yaw = float(np.deg2rad(ang))
    return Detection(
        object_class=object_class,
        score=score,
        camera=camera,
        centroid_uv=(float(us.mean()), float(vs.mean())),
        box_xyxy=(int(us.min()), int(vs.min()), int(us.max()), int(vs.max())),
        grasp_point=np.array([cx / 1000.0, cy / 1000.0, top_z]),
        footprint=(cx / 1000.0, cy / 1000.0, sx / 1000.0, sy / 1000.0, yaw),
        top_z=top_z,
        pixels=int(len(us)),
        partial=partial,
        occluded=occluded,
        instance_hint=instance_hint,
        mask=mask,
        # only a view cut at its border grows a track by its outline (WorldModel.update): no hull for the others
        top_hull_xy=cv2.convexHull(top[:, :2].astype(np.float32)).reshape(-1, 2).astype(np.float64) if partial else None,
    )
