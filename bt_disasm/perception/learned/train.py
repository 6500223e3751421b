"""Training the RGB-D U-Net on a rendered dataset: seeded, time-bounded, logged.

Why random crops: the net is fully convolutional, so crops train it as well as whole frames at a fraction of
the cost per step (the 2-core CPU budget is ~20 minutes); inference runs on whole 320x240 frames.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from .dataset import CLASSES, ROBOT_ID, Dataset
from .model import N_CLASSES, SegNet, make_input

BOUNDARY_RADIUS = 2  # px: the band either side of a same-class contact the net learns to mark


@dataclass(frozen=True)
class TrainOptions:
    seed: int = 0
    width: int = 16
    steps: int = 1800
    batch: int = 8
    crop_hw: tuple[int, int] = (160, 224)
    lr: float = 3e-3
    weight_decay: float = 1e-4
    boundary_weight: float = 1.0
    threads: int = 1
    log_every: int = 25
    init: str | None = None  # weights to start from (fine-tuning); None = fresh


def boundary_target(inst: np.ndarray, cls_map: np.ndarray, radius: int = BOUNDARY_RADIUS) -> np.ndarray:
    """Pixels of class c within ``radius`` of another instance of class c (uint8 0/1)."""
    k = np.ones((2 * radius + 1, 2 * radius + 1), np.uint8)
    out = np.zeros(inst.shape, np.uint8)
    for c in np.unique(cls_map):
        if c == 0:
            continue
        m = cls_map == c
        ids = np.where(m, inst, 0).astype(np.uint8)
        hi = cv2.dilate(ids, k)
        lo = cv2.erode(np.where(m, inst, 255).astype(np.uint8), k)
        out |= (m & (hi != lo)).astype(np.uint8)
    return out


def prepare_targets(ds: Dataset) -> tuple[np.ndarray, np.ndarray]:
    cls = np.stack([ds.class_map(i) for i in range(len(ds))])
    bnd = np.stack([boundary_target(ds.inst[i], cls[i]) for i in range(len(ds))])
    return cls, bnd


def class_weights(cls: np.ndarray) -> torch.Tensor:
    """Inverse square-root pixel frequency, normalised (keeps 60-pixel screws from being ignored)."""
    counts = np.bincount(cls.reshape(-1), minlength=N_CLASSES + 1).astype(np.float64) + 1.0
    w = 1.0 / np.sqrt(counts / counts.sum())
    w = np.minimum(w / w[0], 20.0)
    return torch.tensor(w, dtype=torch.float32)


class Batches:
    """Seeded random crops with flips and photometric jitter."""

    def __init__(self, ds: Dataset, cls: np.ndarray, bnd: np.ndarray, opts: TrainOptions):
        self.ds, self.cls, self.bnd, self.o = ds, cls, bnd, opts
        self.rng = np.random.default_rng(np.random.SeedSequence([opts.seed, 7]))

    def next(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        ds, o, rng = self.ds, self.o, self.rng
        ch, cw = o.crop_hw
        H, W = ds.rgb.shape[1:3]
        xs, ys, bs = [], [], []
        for i in rng.integers(0, len(ds), o.batch):
            y0, x0 = int(rng.integers(0, H - ch + 1)), int(rng.integers(0, W - cw + 1))
            sl = (slice(y0, y0 + ch), slice(x0, x0 + cw))
            rgb = ds.rgb[i][sl].astype(np.float32)
            rgb = rgb * rng.uniform(0.8, 1.2) + rng.uniform(-20, 20) + rng.normal(0, rng.uniform(0, 4), rgb.shape)
            rgb = np.clip(rgb, 0, 255)
            K = ds.K.copy()  # the crop's intrinsics: principal point shifted
            K[0, 2] -= x0
            K[1, 2] -= y0
            x = make_input(rgb, ds.depth_m[i][sl], K, ds.T_world_cam[i])
            c, b = self.cls[i][sl], self.bnd[i][sl]
            if rng.random() < 0.5:
                x, c, b = x[:, :, ::-1], c[:, ::-1], b[:, ::-1]
            xs.append(np.ascontiguousarray(x))
            ys.append(np.ascontiguousarray(c))
            bs.append(np.ascontiguousarray(b))
        return torch.from_numpy(np.stack(xs)), torch.from_numpy(np.stack(ys)).long(), torch.from_numpy(np.stack(bs)).float()


def loss_fn(out: torch.Tensor, cls: torch.Tensor, bnd: torch.Tensor, weights: torch.Tensor, bw: float) -> tuple[torch.Tensor, dict]:
    ce = F.cross_entropy(out[:, :-1], cls, weight=weights)
    fg = (cls > 0).float()
    bl = F.binary_cross_entropy_with_logits(out[:, -1], bnd, pos_weight=torch.tensor(4.0), reduction="none")
    bl = (bl * (0.1 + fg)).sum() / (0.1 + fg).sum().clamp(min=1.0)
    return ce + bw * bl, {"ce": float(ce.detach()), "boundary": float(bl.detach())}


def train(
    ds: Dataset,
    opts: TrainOptions,
    progress: Callable[[int, dict], None] | None = None,
    log_path: Path | None = None,
) -> tuple[SegNet, dict]:
    """Train a fresh model; returns it and a summary (losses, time)."""
    torch.manual_seed(opts.seed)
    torch.set_num_threads(opts.threads)
    cls, bnd = prepare_targets(ds)
    weights = class_weights(cls)
    if opts.init:
        from .network import build_model

        net, _ = build_model(opts.init)
    else:
        net = SegNet(opts.width)
    opt = torch.optim.AdamW(net.parameters(), lr=opts.lr, weight_decay=opts.weight_decay)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=opts.lr, total_steps=opts.steps, pct_start=0.1)
    batches = Batches(ds, cls, bnd, opts)
    log = open(log_path, "w") if log_path else None
    t0 = time.perf_counter()
    history: list[dict] = []
    run = {"loss": 0.0, "ce": 0.0, "boundary": 0.0, "n": 0}
    net.train()
    try:
        for step in range(1, opts.steps + 1):
            x, y, b = batches.next()
            out = net(x)
            loss, parts = loss_fn(out, y, b, weights, opts.boundary_weight)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sched.step()
            run["loss"] += float(loss.detach())
            run["ce"] += parts["ce"]
            run["boundary"] += parts["boundary"]
            run["n"] += 1
            if step % opts.log_every == 0 or step == opts.steps:
                rec = {k: run[k] / run["n"] for k in ("loss", "ce", "boundary")}
                rec.update(step=step, lr=sched.get_last_lr()[0], elapsed_s=round(time.perf_counter() - t0, 1))
                history.append(rec)
                if log:
                    log.write(json.dumps(rec) + "\n")
                    log.flush()
                run = {"loss": 0.0, "ce": 0.0, "boundary": 0.0, "n": 0}
                if progress:
                    progress(step, rec)
            elif progress:
                progress(step, {})
    finally:
        if log:
            log.close()
    net.eval()
    summary = {
        "options": asdict(opts),
        "classes": list(CLASSES),
        "train_images": len(ds),
        "class_weights": [round(float(v), 4) for v in weights],
        "first_loss": history[0]["loss"] if history else None,
        "final_loss": history[-1]["loss"] if history else None,
        "history": history,
        "train_s": round(time.perf_counter() - t0, 1),
    }
    return net, summary


def save_weights(net: SegNet, path: Path, record: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().clone() for k, v in net.state_dict().items()}
    state["_width"] = torch.tensor(net.width)
    torch.save(state, path)
    path.with_suffix(".json").write_text(json.dumps(record, indent=2))
    from .network import export_onnx

    export_onnx(path)  # the graph episodes run (runtime.py), tied to these weights by their sha256


