"""Learned perception: the shipped RGB-D U-Net, instance grouping, and the mask -> 3-D detection path.

Why the instance step is classical: the net marks where two objects of one class touch; connected components
of (class mask minus that band) are the objects, and the band goes back to its nearest component. That is
deterministic, costs about a millisecond, and splits rows and stacks of identical leaf cells reliably.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import torch

from bt_disasm.resources import asset_path
from bt_disasm.sim.camera import CameraImage

from ..detection import Detection, detection_from_mask
from .dataset import CLASSES
from .model import SegNet, make_input

DEFAULT_WEIGHTS = "models/segnet_rgbd.pt"
MIN_SEED_PIXELS = 4
GROW_ITERATIONS = 4  # the boundary band is ~2 px either side of a contact


@dataclass
class Instance:
    class_index: int
    mask: np.ndarray  # (H, W) bool
    score: float


def load_record(weights: Path) -> dict:
    rec = weights.with_suffix(".json")
    return json.loads(rec.read_text()) if rec.is_file() else {}


def build_model(weights: str | Path | None = None, state: dict | None = None) -> tuple[SegNet, dict]:
    path = Path(weights) if weights is not None else asset_path(DEFAULT_WEIGHTS)
    record = load_record(path) if state is None else {}
    if state is None:
        if not path.is_file():
            raise FileNotFoundError(f"no model weights at {path}; train them with: bt-disasm perception train")
        state = torch.load(path, map_location="cpu", weights_only=True)
    state = dict(state)
    width = int(state.pop("_width").item()) if "_width" in state else int(record.get("model", {}).get("width", 16))
    net = SegNet(width)
    net.load_state_dict({k: v.float() for k, v in state.items()})
    return net.eval(), record


def instances_from_output(
    cls_map: np.ndarray, boundary: np.ndarray, probs: np.ndarray | None = None, logits: np.ndarray | None = None
) -> list[Instance]:
    """Group a class map (H, W uint8, 0 = background) into instances using the same-class boundary mask.

    ``probs`` (1 + C, H, W) or ``logits`` (same shape; softmax taken over the instance's pixels only) give each
    instance's score: the mean probability of its class over its mask."""
    out: list[Instance] = []
    kernel = np.ones((3, 3), np.uint8)
    for c in np.unique(cls_map):
        if c == 0:
            continue
        mask = (cls_map == c).astype(np.uint8)
        x, y, w, h = cv2.boundingRect(mask)
        x0, y0 = max(0, x - 1), max(0, y - 1)
        x1, y1 = min(mask.shape[1], x + w + 1), min(mask.shape[0], y + h + 1)
        m = mask[y0:y1, x0:x1]
        seeds = m & (~boundary[y0:y1, x0:x1]).astype(np.uint8)
        n, lab, stats, _ = cv2.connectedComponentsWithStats(seeds, connectivity=4)
        keep = np.zeros(n, np.uint16)
        k = 0
        for i in range(1, n):
            if stats[i, cv2.CC_STAT_AREA] >= MIN_SEED_PIXELS:
                k += 1
                keep[i] = k
        if k == 0:
            continue
        lab = keep[lab]
        if k > 1 or (lab == 0).any():
            for _ in range(GROW_ITERATIONS):
                grown = cv2.dilate(lab, kernel)
                lab = np.where((lab == 0) & (m > 0), grown, lab)
        for i in range(1, k + 1):
            sub = lab == i
            full = np.zeros(mask.shape, bool)
            full[y0:y1, x0:x1] = sub
            if probs is not None:
                score = float(probs[c, y0:y1, x0:x1][sub].mean())
            elif logits is not None:
                lg = logits[:, y0:y1, x0:x1][:, sub]
                e = np.exp(lg - lg.max(0, keepdims=True))
                score = float((e[c] / e.sum(0)).mean())
            else:
                score = 1.0
            out.append(Instance(int(c) - 1, full, score))
    return out


class LearnedPerception:
    """Instance segmentation by the shipped model; same interface as OraclePerception.

    ``body_classes`` is accepted for interface parity and ignored (the model never reads simulator ids).
    ``robot_bodies`` only marks the arms' own pixels for the occlusion check (``partial``), as the robots
    know their own geometry; object pixels come from the model alone.
    """

    name = "learned"

    def __init__(
        self,
        body_classes: dict[int, str] | None = None,
        robot_bodies: set[int] | frozenset[int] = frozenset(),
        weights: str | Path | None = None,
        threads: int | None = None,
        score_threshold: float = 0.5,
        image_size: tuple[int, int] = (240, 320),
    ):
        t0 = time.perf_counter()
        if threads is not None:
            torch.set_num_threads(threads)
        self.robot_bodies = set(robot_bodies)
        self.score_threshold = score_threshold
        net, self.record = build_model(weights)
        self.classes = tuple(self.record.get("classes", CLASSES))
        net = net.to(memory_format=torch.channels_last)
        self._eager, self._traced_hw = net, tuple(image_size)
        with torch.inference_mode():
            example = torch.zeros(1, 5, *image_size).contiguous(memory_format=torch.channels_last)
            self.net = torch.jit.freeze(torch.jit.trace(net, example))
            self.net(example)  # first call optimises the graph
        self.load_s = time.perf_counter() - t0

    def segment(self, image: CameraImage) -> list[Instance]:
        x = torch.from_numpy(make_input(image.rgb, image.depth_m, image.K, image.T_world_cam))[None]
        x = x.contiguous(memory_format=torch.channels_last)
        with torch.inference_mode():
            net = self.net if tuple(x.shape[-2:]) == self._traced_hw else self._eager  # traced for one size
            y = net(x)[0].contiguous()
            cls_map = y[:-1].argmax(0).to(torch.uint8).numpy()
            boundary = (y[-1] > 0).numpy()
            logits = y[:-1].numpy()
        return instances_from_output(cls_map, boundary, logits=logits)

    def detect(self, image: CameraImage) -> list[Detection]:
        blocked = np.isin(image.seg_body, list(self.robot_bodies)) if self.robot_bodies else None
        out: list[Detection] = []
        for inst in self.segment(image):
            if inst.score < self.score_threshold:
                continue
            det = detection_from_mask(
                inst.mask, image.depth_m, image.K, image.T_world_cam, self.classes[inst.class_index], inst.score, image.robot, blocked
            )
            if det is not None:
                out.append(det)
        return out
