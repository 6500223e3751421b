"""The network's inputs, in numpy: RGB, metric depth, and every pixel's height above the table.

Why apart from ``model``: the episode runs the exported network in ONNX Runtime and must not import torch just to
build its input; training and inference share this one definition.
"""

from __future__ import annotations

import numpy as np

IN_CHANNELS = 5  # RGB, depth, height
DEPTH_MEAN, DEPTH_STD = 0.8, 0.25
HEIGHT_SCALE = 0.05  # metres per unit of the height channel
PIXEL_OFFSET_V = 1.0  # as detection.PIXEL_OFFSET_UV


def height_map(depth: np.ndarray, K: np.ndarray, T_world_cam: np.ndarray) -> np.ndarray:
    """World z of every pixel (metres)."""
    h, w = depth.shape
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    u = (np.arange(w, dtype=np.float32) - cx) / fx
    v = (np.arange(h, dtype=np.float32) + PIXEL_OFFSET_V - cy) / fy
    R = T_world_cam[:3, :3].astype(np.float32)
    ray_z = R[2, 0] * u[None, :] + R[2, 1] * v[:, None] + R[2, 2]
    return depth * ray_z + np.float32(T_world_cam[2, 3])


def make_input(rgb: np.ndarray, depth: np.ndarray, K: np.ndarray, T_world_cam: np.ndarray, height: np.ndarray | None = None) -> np.ndarray:
    """(5, H, W) float32 network input for one image (``height``: ``height_map`` if already computed)."""
    x = np.empty((IN_CHANNELS, *depth.shape), np.float32)
    x[:3] = rgb.transpose(2, 0, 1).astype(np.float32) * (1 / 255.0) - 0.5
    x[3] = (depth - DEPTH_MEAN) / DEPTH_STD
    x[4] = np.clip((height_map(depth, K, T_world_cam) if height is None else height) / HEIGHT_SCALE, -4.0, 8.0)
    return x
