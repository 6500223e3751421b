"""Evaluation on held-out rendered scenes: per-class precision/recall/mask IoU at IoU >= 0.5, 3-D grasp-point
error, time per frame, load time, and plots (prediction grid, precision-recall curves).

What counts (the robot's view of the task): a ground-truth object is a *target* when the oracle, given its
true mask, yields a detection and no other visible object rests on it (lower cells of a stack show only side
faces; with depth noise their slivers can pass ``detection_from_mask``, so they are excluded by geometry). A prediction counts when it yields a detection too. Predictions are matched greedily by score to
targets of the same class at mask IoU >= 0.5; a prediction that matches only a non-target object (a side
sliver) is ignored, anything else unmatched is a false positive. An object held by the other arm's gripper
(in the generator's scenes, one whose true top lies more than ``CARRIED_OFFSET_M`` from its place in the pack)
is neither a target nor a false positive: a prediction matching it, or lying mostly on it, is ignored, as the
loop ignores every detection at a gripper (``WorldModel.update``: the robots know what they carry). The
grasp-point error is measured on
matched targets whose true mask is not partial (not cut by the image border or an arm), against the true
top-face centre.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from bt_disasm.config import load_pack
from bt_disasm.sim.camera import CameraImage

from ..detection import detection_from_mask
from ..levels import CALIBRATION_TRAY, TrayLevels
from .dataset import CLASSES, ROBOT_ID, Dataset

IOU_THRESHOLD = 0.5
FAKE_ROBOT_BODY = 1_000_000
CARRIED_OFFSET_M = 0.05  # placement jitter is a few mm; a carried object is tens of cm from its place


@dataclass
class _Pred:
    cls: int
    score: float
    mask: np.ndarray
    grasp: np.ndarray


def camera_image(ds: Dataset, i: int) -> CameraImage:
    seg = np.where(ds.inst[i] == ROBOT_ID, FAKE_ROBOT_BODY, -1).astype(np.int32)
    return CameraImage(ds.rgb[i], ds.depth_m[i], seg, seg.copy(), ds.K, ds.T_world_cam[i], str(ds.camera[i]), 0.0)


def _covered(name: str, top: np.ndarray, objs, specs) -> bool:
    """Another visible object at least as large rests on this one (a lower cell of a stack): only side faces can show, so it is
    not a target even when noisy depth lets its sliver pass ``detection_from_mask``."""
    a = specs.get(name)
    if a is None:
        return False
    ax, ay = a.footprint
    for _iid, _ci, btop, bname in objs:
        b = specs.get(bname)
        if b is None or bname == name:
            continue
        bx, by = b.footprint
        if bx < 0.9 * ax or by < 0.9 * ay:
            continue  # a smaller object on top (a screw on a cable) leaves the top face visible
        bottom = btop[2] - 2 * b.half_height
        if abs(bottom - top[2]) < 0.003 and abs(btop[0] - top[0]) < (ax + bx) / 2 and abs(btop[1] - top[1]) < (ay + by) / 2:
            return True
    return False


@dataclass
class GroundTruth:
    targets: list  # (class index, mask, true top centre, oracle Detection)
    ignored: list  # (class index, mask): visible but no target (side slivers, covered cells)
    carried: list  # masks of objects at the other arm's gripper


class TruthBuilder:
    """What counts in image ``i`` of a dataset (see the module docstring)."""

    def __init__(self, ds: Dataset):
        self.ds = ds
        self._packs: dict[str, tuple[dict, dict]] = {}  # pack name -> (specs, home tops): each image's own pack
        self._levels: dict[str, TrayLevels] = {}

    def pack(self, name: str) -> tuple[dict, dict]:
        if name not in self._packs:
            pack = load_pack(name)
            self._packs[name] = (
                {o.name: o for o in pack.objects},
                {o.name: np.array(pack.world_xyz(o)) + [0.0, 0.0, o.half_height] for o in pack.objects},
            )
            self._levels[name] = TrayLevels.of_pack(pack)
        return self._packs[name]

    def tray(self, i: int) -> TrayLevels:
        """The levels of the tray image ``i`` shows."""
        name = str(self.ds.pack[i])
        self.pack(name)
        return self._levels[name]

    def __call__(self, i: int, img: CameraImage) -> GroundTruth:
        ds = self.ds
        specs, home_top = self.pack(str(ds.pack[i]))
        blocked = ds.inst[i] == ROBOT_ID
        gt = GroundTruth([], [], [])
        objs = list(ds.objects(i))
        for iid, ci, top, name in objs:
            m = ds.inst[i] == iid
            if name in home_top and np.linalg.norm(top - home_top[name]) > CARRIED_OFFSET_M:
                gt.carried.append(m)
                continue
            det = detection_from_mask(m, img.depth_m, img.K, img.T_world_cam, CLASSES[ci], 1.0, img.robot, blocked)
            if det is None or _covered(name, top, objs, specs):
                gt.ignored.append((ci, m))
            else:
                gt.targets.append((ci, m, top, det))
        return gt


def size_prior(ds: Dataset, percentile: float = 1.0, factor: float = 0.5) -> dict[str, float]:
    """Per class, the smallest plausible width of a visible top face (metres): ``factor`` times the
    ``percentile`` of the narrower top-face side over the dataset's targets (partial views included).
    Computed on the training set; ``LearnedPerception`` drops detections narrower than this (a strip of the
    tray rim taken for the cover cannot be a cover seen from above)."""
    truth = TruthBuilder(ds)
    widths: dict[str, list[float]] = {c: [] for c in CLASSES}
    for i in range(len(ds)):
        for ci, _m, _top, det in truth(i, camera_image(ds, i)).targets:
            widths[CLASSES[ci]].append(min(det.footprint[2], det.footprint[3]))
    return {c: round(factor * float(np.percentile(v, percentile)), 4) for c, v in widths.items() if v}


def height_prior(ds: Dataset, percentile: float = 1.0, margin_m: float = 0.005) -> dict[str, float]:
    """Per class, the lowest plausible top face (world z, metres): the ``percentile`` of the targets' top
    heights over the dataset, less ``margin_m``. Computed on the training set; ``LearnedPerception`` drops
    detections whose top lies lower (a patch of the bare tray floor taken for a leaf cell once its stack is
    gone: the floor lies a cell's thickness below the lowest cell's top)."""
    return postprocess_priors(ds, percentile, margin_m=margin_m)["min_top_z_m"]


def postprocess_priors(ds: Dataset, percentile: float = 1.0, factor: float = 0.5, margin_m: float = 0.005) -> dict[str, dict[str, float]]:
    """``size_prior`` and ``height_prior`` in one pass over the dataset's targets:
    {"min_top_width_m": {class: m}, "min_top_z_m": {class: m}, "calibration_tray": the levels they are over}. The
    heights are world heights over the first image's tray; a top over another tray keeps its height above its
    floor (its rim, for a cover: ``perception.levels``)."""
    truth = TruthBuilder(ds)
    widths: dict[str, list[float]] = {c: [] for c in CLASSES}
    tops: dict[str, list[float]] = {c: [] for c in CLASSES}
    cal = truth.tray(0) if len(ds) else CALIBRATION_TRAY  # tops over other trays are carried over to the first image's
    for i in range(len(ds)):
        tray = truth.tray(i)
        for ci, _m, _top, det in truth(i, camera_image(ds, i)).targets:
            c = CLASSES[ci]
            widths[c].append(min(det.footprint[2], det.footprint[3]))
            tops[c].append(det.top_z if tray == cal else det.top_z + cal.reference(c) - tray.reference(c))
    return {
        "min_top_width_m": {c: round(factor * float(np.percentile(v, percentile)), 4) for c, v in widths.items() if v},
        "min_top_z_m": {c: round(float(np.percentile(v, percentile)) - margin_m, 4) for c, v in tops.items() if v},
        "calibration_tray": {"floor_z": cal.floor_z, "rim_z": cal.rim_z},
    }


def _iou(a: np.ndarray, b: np.ndarray) -> float:
    inter = np.count_nonzero(a & b)
    return inter / max(1, np.count_nonzero(a | b))


@dataclass
class Tally:
    """What an evaluation counted, image by image: kept raw so that the tallies of several sets (other cells,
    stages, packs) pool into one report by adding counts, not by averaging each set's ratios."""

    per_class: dict[int, dict] = field(default_factory=lambda: {c: {"tp": 0, "fp": 0, "ious": []} for c in range(len(CLASSES))})
    scored: dict[int, list[tuple[float, bool]]] = field(default_factory=lambda: {c: [] for c in range(len(CLASSES))})
    n_targets: np.ndarray = field(default_factory=lambda: np.zeros(len(CLASSES), int))
    grasp_err: list[float] = field(default_factory=list)
    oracle_err: list[float] = field(default_factory=list)
    times: list[float] = field(default_factory=list)  # segmentation + detections, s
    seg_times: list[float] = field(default_factory=list)  # segmentation only, s
    parts: dict[str, list[float]] = field(default_factory=dict)
    shown: list = field(default_factory=list)
    images: int = 0
    n_carried: int = 0
    seeds: list = field(default_factory=list)

    def add(self, other: "Tally") -> None:
        for c, pc in other.per_class.items():
            for k in ("tp", "fp"):
                self.per_class[c][k] += pc[k]
            self.per_class[c]["ious"] += pc["ious"]
            self.scored[c] += other.scored[c]
        self.n_targets += other.n_targets
        for k in ("grasp_err", "oracle_err", "times", "seg_times", "seeds"):
            getattr(self, k).extend(getattr(other, k))
        for k, v in other.parts.items():
            self.parts.setdefault(k, []).extend(v)
        if not self.images:  # the images shown are the first set's (the plots index into one set)
            self.shown = list(other.shown)
        self.images += other.images
        self.n_carried += other.n_carried

    def report(self, perception) -> dict:
        classes = {}
        for c in range(len(CLASSES)):
            pc = self.per_class[c]
            tp, fp = pc["tp"], pc["fp"]
            fn = int(self.n_targets[c]) - tp
            classes[CLASSES[c]] = {
                "precision": round(tp / (tp + fp), 4) if tp + fp else None,
                "recall": round(tp / (tp + fn), 4) if tp + fn else None,
                "mask_iou": round(float(np.mean(pc["ious"])), 4) if pc["ious"] else None,
                "targets": int(self.n_targets[c]),
                "tp": tp,
                "fp": fp,
                "fn": fn,
            }
        ge = np.array(self.grasp_err) * 1000
        oe = np.array(self.oracle_err) * 1000
        ms = np.array(self.times) * 1000
        seg_ms = np.array(self.seg_times) * 1000
        return {
            "images": self.images,
            "dataset_seed": self.seeds[0] if len(self.seeds) == 1 else self.seeds,
            "iou_threshold": IOU_THRESHOLD,
            "score_threshold": perception.score_threshold,
            "carried_ignored": self.n_carried,
            "classes": classes,
            "grasp_error_mm": {
                "median": round(float(np.median(ge)), 3) if len(ge) else None,
                "p95": round(float(np.percentile(ge, 95)), 3) if len(ge) else None,
                "n": int(len(ge)),
                "oracle_median": round(float(np.median(oe)), 3) if len(oe) else None,
                "oracle_p95": round(float(np.percentile(oe, 95)), 3) if len(oe) else None,
            },
            # image -> instance masks (the model's work), median over frames
            "ms_per_frame": round(float(np.median(seg_ms)), 2),
            "ms_per_frame_p95": round(float(np.percentile(seg_ms, 95)), 2),
            # ... plus detection_from_mask on every instance (the path the oracle shares)
            "ms_per_frame_with_detections": round(float(np.median(ms)), 2),
            # the parts of ms_per_frame (medians): inputs (height map, normalisation), network, instance grouping
            "ms_parts": {k: round(float(np.median(v)), 2) for k, v in self.parts.items()},
            "ms_per_frame_with_detections_p95": round(float(np.percentile(ms, 95)), 2),
            "load_s": round(float(getattr(perception, "load_s", float("nan"))), 3),
            "backend": getattr(perception, "backend", None),
            "_plots": {"shown": self.shown, "scored": self.scored, "n_targets": self.n_targets.tolist()},
            "_tally": self,
        }


def evaluate(
    perception,
    ds: Dataset,
    progress: Callable[[int], None] | None = None,
    keep_images: int = 12,
) -> dict:
    """Run ``perception`` (a LearnedPerception) over ``ds``; returns the report dict (plus '_plots' data, and
    '_tally', what ``pooled`` adds up)."""
    tally = Tally(seeds=[ds.meta.get("seed")])
    per_class, scored, n_targets = tally.per_class, tally.scored, tally.n_targets
    perception.robot_bodies = {FAKE_ROBOT_BODY}
    truth = TruthBuilder(ds)
    thr = perception.score_threshold
    for i in range(len(ds)):
        img = camera_image(ds, i)
        blocked = ds.inst[i] == ROBOT_ID
        gt = truth(i, img)
        if hasattr(perception, "set_tray"):
            perception.set_tray(truth.tray(i))  # the height limits over the tray this image shows
        targets, ignored, carried = gt.targets, gt.ignored, gt.carried
        tally.n_carried += len(carried)
        # predictions (timed like the loop: segmentation + detections)
        t = time.perf_counter()
        insts = perception.segment(img)
        tally.seg_times.append(time.perf_counter() - t)
        for k, v in getattr(perception, "last_timing", {}).items():
            tally.parts.setdefault(k, []).append(v)
        preds: list[_Pred] = []
        for inst in insts:
            det = perception.detection(inst, img, blocked)
            if det is not None:
                preds.append(_Pred(inst.class_index, inst.score, inst.mask, det.grasp_point))
        tally.times.append(time.perf_counter() - t)
        preds.sort(key=lambda q: -q.score)
        for ci, *_ in targets:
            n_targets[ci] += 1
        used = set()
        for q in preds:
            best, best_iou = None, IOU_THRESHOLD
            for j, (ci, m, top, det) in enumerate(targets):
                if ci != q.cls or j in used:
                    continue
                v = _iou(q.mask, m)
                if v >= best_iou:
                    best, best_iou = j, v
            if best is None:
                if any(ci == q.cls and _iou(q.mask, m) >= IOU_THRESHOLD for ci, m in ignored):
                    continue
                area = np.count_nonzero(q.mask)
                if any(np.count_nonzero(q.mask & m) >= 0.5 * area for m in carried):
                    continue  # (part of) an object at a gripper
                scored[q.cls].append((q.score, False))
                if q.score >= thr:
                    per_class[q.cls]["fp"] += 1
                continue
            used.add(best)
            scored[q.cls].append((q.score, True))
            if q.score < thr:
                continue
            per_class[q.cls]["tp"] += 1
            per_class[q.cls]["ious"].append(best_iou)
            ci, m, top, det = targets[best]
            if not det.partial:
                tally.grasp_err.append(float(np.linalg.norm(q.grasp - top)))
                tally.oracle_err.append(float(np.linalg.norm(det.grasp_point - top)))
        if len(tally.shown) < keep_images:
            tally.shown.append((i, [(q.cls, q.score, q.mask) for q in preds if q.score >= thr]))
        tally.images += 1
        if progress:
            progress(1)
    return tally.report(perception)


def pooled(perception, reports: list[dict]) -> dict:
    """One report over several sets' images (each an ``evaluate`` report): counts added, medians over every frame.

    Why: a held-out set per cell and stage holds 20-150 objects of a class, where one object more or less moves
    a figure by 1-5 points; the pooled figure is the one over every view the robots have."""
    total = Tally()
    for r in reports:
        total.add(r["_tally"])
    return total.report(perception)


def meets_targets(report: dict) -> list[str]:
    """The issue's thresholds; returns what fails (empty = all met)."""
    bad = []
    for c, v in report["classes"].items():
        if v["targets"] == 0:
            continue
        for k in ("precision", "recall"):
            if v[k] is None or v[k] < 0.95:
                bad.append(f"{c} {k} {v[k]}")
    g = report["grasp_error_mm"]
    if g["median"] is None or g["median"] > 5.0:
        bad.append(f"grasp median {g['median']} mm")
    if g["p95"] is None or g["p95"] > 10.0:
        bad.append(f"grasp p95 {g['p95']} mm")
    if report["ms_per_frame"] > 30.0:
        bad.append(f"{report['ms_per_frame']} ms/frame")
    if report["load_s"] > 2.0:
        bad.append(f"load {report['load_s']} s")
    return bad


# ---------------------------------------------------------------------------------------------- plots

_COLOURS = np.array(
    [(230, 25, 75), (60, 180, 75), (255, 225, 25), (0, 130, 200), (245, 130, 48), (145, 30, 180), (70, 240, 240),
     (240, 50, 230), (210, 245, 60), (250, 190, 190), (0, 128, 128), (170, 110, 40)], np.uint8
)
_SHORT = {"battery_top": "top", "screw": "scr", "cable": "cab", "plate": "pla", "battery_module": "mod", "leaf_cell": "cell"}


def write_plots(report: dict, ds: Dataset, out_dir: Path, stem: str) -> list[Path]:
    import cv2
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir.mkdir(parents=True, exist_ok=True)
    plots = report["_plots"]
    paths = []
    # grid: image | predicted instances with labels
    tiles = []
    for i, preds in plots["shown"]:
        rgb = ds.rgb[i].copy()
        over = rgb.copy()
        for k, (ci, score, m) in enumerate(preds):
            over[m] = (0.45 * over[m] + 0.55 * _COLOURS[k % len(_COLOURS)]).astype(np.uint8)
        over = cv2.resize(over, (640, 480), interpolation=cv2.INTER_NEAREST)
        for k, (ci, score, m) in enumerate(preds):
            mu = m.astype(np.uint8)
            cnts, _ = cv2.findContours(cv2.resize(mu, (640, 480), interpolation=cv2.INTER_NEAREST), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
            cv2.drawContours(over, cnts, -1, (255, 255, 255), 1)
            vs, us = np.nonzero(m)
            cv2.putText(over, f"{_SHORT[CLASSES[ci]]} {score:.2f}", (int(us.mean() * 2) - 20, int(vs.mean() * 2)), cv2.FONT_HERSHEY_SIMPLEX, 0.38, (255, 255, 255), 1, cv2.LINE_AA)
        tiles.append(np.concatenate([cv2.resize(rgb, (640, 480)), over], 1))
    if tiles:
        cols = 2
        while len(tiles) % cols:
            tiles.append(np.zeros_like(tiles[0]))
        grid = np.concatenate([np.concatenate(tiles[r:r + cols], 1) for r in range(0, len(tiles), cols)], 0)
        p = out_dir / f"{stem}_predictions.png"
        cv2.imwrite(str(p), cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))
        paths.append(p)
    # precision-recall curves per class (score threshold swept)
    fig, ax = plt.subplots(figsize=(6, 5))
    for c, name in enumerate(CLASSES):
        sc = sorted(plots["scored"][c], key=lambda t: -t[0])
        n = plots["n_targets"][c]
        if not sc or n == 0:
            continue
        tp = np.cumsum([t for _, t in sc])
        fp = np.cumsum([not t for _, t in sc])
        prec, rec = tp / np.maximum(1, tp + fp), tp / n
        ap = float(np.sum(np.diff(np.concatenate([[0], rec])) * np.maximum.accumulate(prec[::-1])[::-1]))
        ax.plot(rec, prec, label=f"{name} (AP {ap:.3f})")
    ax.set_xlabel("recall")
    ax.set_ylabel("precision")
    ax.set_xlim(0, 1.02)
    ax.set_ylim(0, 1.02)
    ax.set_title(f"precision-recall at mask IoU >= {IOU_THRESHOLD}")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    p = out_dir / f"{stem}_pr_curves.png"
    fig.tight_layout()
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    return paths


def write_report(report: dict, path: Path, ds: Dataset | None = None) -> list[Path]:
    path.parent.mkdir(parents=True, exist_ok=True)
    plots = write_plots(report, ds, path.parent, path.stem) if ds is not None else []
    clean = {k: v for k, v in report.items() if not k.startswith("_")}
    clean["plots"] = [p.name for p in plots]
    path.write_text(json.dumps(clean, indent=2))
    return plots
