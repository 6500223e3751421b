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

from bt_disasm.resources import asset_path
from bt_disasm.sim.camera import CameraImage

from ..detection import Detection, detection_from_mask
from ..levels import CALIBRATION_TRAY, TrayLevels, height_limits
from .dataset import CLASSES
from .inputs import height_map, make_input
from .runtime import open_runner

DEFAULT_WEIGHTS = "models/segnet_rgbd.pt"
MIN_SEED_PIXELS = 4
GROW_ITERATIONS = 4  # the boundary band is ~2 px either side of a contact
SPILL_TOP_PERCENTILE = 80.0  # second try at a top face when the 98th percentile lies on something the mask took in
# occlusion-aware merging of same-class fragments (see merge_occluded)
MERGE_HEIGHT_TOL_M = 0.006  # two fragments of one top surface: their top heights agree within this
OCCLUDER_ABOVE_M = 0.004  # a pixel this far above a surface lies in front of it (nearer the camera)
MERGE_MAX_UNEXPLAINED = 0.03  # share of the fragments' joint hull that may be neither fragment nor occluder
# one face, one object (see absorb_continuations)
SAME_FACE_M = 0.002  # two regions' top heights within this and touching: one continuous face
CONTINUATION_SHARE = 0.3  # of a region's outline that runs on into the larger face
# ... or, whatever the larger region's own median height, a face that encloses it: this share of a ring this wide
# at its height. A mask spills 2-3 px onto the edges of what lies on it, under half of a 6 px ring's pixels
ENCLOSED_RING_PX = 6
ENCLOSED_SHARE = 0.5
# round heads that may lie a pixel or two apart (three screws on a short cable): a thin neck does not join them
NECK_SPLIT_CLASSES = frozenset({CLASSES.index("screw")})
# two objects of one class whose side faces meet in the image: split at the valley between their tops (see
# split_at_valleys)
STEEP_STEP_M = 0.003  # height change over 2 px that makes a side face, not a top face (depth noise: up to ~1 mm)
STEEP_NEAR_OTHER_PX = 2  # never steep this close to another class (a mask's spill onto what lies on the object)
TOP_FACE_SHARE = 0.05  # a flat part of a region is a top face from this share of the region
VALLEY_DEPTH_M = 0.008  # two faces are two objects when every path between them dips this far below the lower:
# deeper than a plate is thick (3-6 mm) with depth noise; a 15 mm gap between modules seen at 50-60 degrees
# dips about 2 cm


@dataclass
class Instance:
    class_index: int
    mask: np.ndarray  # (H, W) bool
    score: float
    box: tuple[int, int, int, int] | None = None  # x, y, w, h containing the mask (None: the whole image)
    ambiguous: bool = False  # joined from two classes' regions of like size (absorb_continuations): seen in part

    def bounds(self) -> tuple[int, int, int, int]:
        if self.box is None:
            self.box = cv2.boundingRect(self.mask.astype(np.uint8))
        return self.box


def load_record(weights: Path) -> dict:
    rec = weights.with_suffix(".json")
    return json.loads(rec.read_text()) if rec.is_file() else {}


def postprocess_path(weights: Path) -> Path:
    """Where the post-processing constants measured for these weights live (``bt-disasm perception calibrate``)."""
    return weights.with_name(weights.stem + "_postprocess.json")


def load_postprocess(weights: Path) -> dict:
    p = postprocess_path(weights)
    return json.loads(p.read_text()) if p.is_file() else {}


def instances_from_output(
    cls_map: np.ndarray,
    boundary: np.ndarray,
    prob: np.ndarray | None = None,
    height: np.ndarray | None = None,
    occluder: np.ndarray | None = None,
) -> list[Instance]:
    """Group a class map (H, W uint8, 0 = background) into instances using the same-class boundary mask.

    ``prob`` (H, W): the softmax probability of each pixel's class; an instance's score is its mean (1.0 if
    not given). With ``height`` (world z of every pixel) fragments of one object cut apart by something in
    front of it are joined again (``merge_occluded``); ``occluder`` marks pixels known to be in front (the
    robots' own pixels)."""
    out: list[Instance] = []
    kernel = np.ones((3, 3), np.uint8)
    H, W = cls_map.shape
    steep = steep_pixels(height, cls_map) if height is not None else None
    for c in np.nonzero(np.bincount(cls_map.ravel(), minlength=2)[1:])[0] + 1:
        mask = (cls_map == c).astype(np.uint8)
        x, y, w, h = cv2.boundingRect(mask)
        x0, y0 = max(0, x - 1), max(0, y - 1)
        x1, y1 = min(W, x + w + 1), min(H, y + h + 1)
        sl = (slice(y0, y1), slice(x0, x1))
        m = mask[sl]
        seeds = m & (~boundary[sl]).astype(np.uint8)
        if steep is not None:
            seeds = split_at_valleys(seeds, steep[sl], height[sl])
        if int(c) - 1 in NECK_SPLIT_CLASSES:
            seeds = split_necks(seeds)
        n, lab, stats, _ = cv2.connectedComponentsWithStats(seeds, connectivity=4)
        keep = np.zeros(n, np.int32)
        k = 0
        boxes = [None]  # per kept label: the seed's box grown by what the band can add, in image coordinates
        g = GROW_ITERATIONS
        for i in range(1, n):
            if stats[i, cv2.CC_STAT_AREA] >= MIN_SEED_PIXELS:
                k += 1
                keep[i] = k
                bx, by = x0 + stats[i, cv2.CC_STAT_LEFT] - g, y0 + stats[i, cv2.CC_STAT_TOP] - g
                bx1, by1 = bx + stats[i, cv2.CC_STAT_WIDTH] + 2 * g, by + stats[i, cv2.CC_STAT_HEIGHT] + 2 * g
                boxes.append((max(bx, x0), max(by, y0), min(bx1, x1), min(by1, y1)))
        if k == 0:
            continue
        lab = keep[lab].astype(np.uint16)
        if k > 1 or (lab == 0).any():
            for _ in range(GROW_ITERATIONS):
                grown = cv2.dilate(lab, kernel)
                lab = np.where((lab == 0) & (m > 0), grown, lab)
        labels = [[i] for i in range(1, k + 1)]  # each instance: the seed labels it is made of
        if height is not None and k > 1:
            labels = merge_occluded(lab, k, m, height[sl], None if occluder is None else occluder[sl])
        lab_prob = None
        if prob is not None:
            lab_i = lab.astype(np.intp).ravel()
            lab_prob = np.bincount(lab_i, weights=prob[sl].ravel(), minlength=k + 1)
            lab_area = np.bincount(lab_i, minlength=k + 1)
        for parts in labels:
            sub = lab == parts[0] if len(parts) == 1 else np.isin(lab, parts)
            full = np.zeros(mask.shape, bool)
            full[sl] = sub
            score = float(lab_prob[parts].sum() / max(1, lab_area[parts].sum())) if lab_prob is not None else 1.0
            bx0, by0 = min(boxes[i][0] for i in parts), min(boxes[i][1] for i in parts)
            bx1, by1 = max(boxes[i][2] for i in parts), max(boxes[i][3] for i in parts)
            out.append(Instance(int(c) - 1, full, score, (bx0, by0, bx1 - bx0, by1 - by0)))
    if height is not None and len(out) > 1:
        out = absorb_continuations(out, height, occluder)
    return out


def steep_pixels(height: np.ndarray, cls_map: np.ndarray) -> np.ndarray:
    """Pixels on a side face seen at an angle: over 2 px, between two pixels of one class, the height changes by
    more than ``STEEP_STEP_M`` (a top face changes by depth noise only).

    A step between two classes (a cable on a module) is no slope of either, and a pixel within
    ``STEEP_NEAR_OTHER_PX`` of another class is never steep: where a mask spills onto what lies on it (the rim of
    a screw head labelled "cable") its heights are that object's, and cables would fall apart at their screws."""
    h = height.astype(np.float32)
    k = np.ones((2 * STEEP_NEAR_OTHER_PX + 1,) * 2, np.uint8)
    # another object class in the window: a larger index (max filter) or a smaller non-zero one (min filter, background 255)
    hi = cv2.dilate(cls_map, k)
    lo = cv2.erode(np.where(cls_map == 0, np.uint8(255), cls_map), k)
    near_other = (hi > cls_map) | (lo < cls_map)
    steep = np.zeros(h.shape, bool)
    H, W = h.shape
    for dy, dx in ((0, 2), (2, 0)):
        a, b = (slice(0, H - dy), slice(0, W - dx)), (slice(dy, H), slice(dx, W))
        st = (np.abs(h[a] - h[b]) > STEEP_STEP_M) & (cls_map[a] == cls_map[b]) & (cls_map[a] > 0) & ~near_other[a] & ~near_other[b]
        steep[dy // 2 : H - dy + dy // 2, dx // 2 : W - dx + dx // 2] |= st  # the pixel between the two
    return steep


def split_at_valleys(seeds: np.ndarray, steep: np.ndarray, height: np.ndarray) -> np.ndarray:
    """``seeds`` (uint8 0/1, one class's crop) with each connected part that holds two or more top faces with a
    valley between them replaced by those top faces (the growing step gives the rest back).

    Why: two modules with a floor gap between them show top faces that do not touch in the image, but the net
    labels their side faces "module" too, and a corner of one's side face meets the other's: one region, no
    same-class boundary marked, one instance for both. A *top face* is a flat part of the region (no
    ``steep_pixels``) of at least ``TOP_FACE_SHARE`` of it with a 3 x 3 core (a strip of floor the mask spilled
    onto beyond an object's edge is no face). Two top faces are two objects only when every path between them
    within the region dips more than ``VALLEY_DEPTH_M`` below the lower one (down a side face, over a gap): one
    object's faces, a plate on a cell taken for cell, or a plate's edge and the floor round it, join by a step
    up or down, never by a valley. A part with fewer than two top faces, or none apart, stays as it was."""
    n, lab, stats, _ = cv2.connectedComponentsWithStats(seeds, connectivity=4)
    flat = seeds & (~steep).astype(np.uint8)
    nf, flab, fstats, _ = cv2.connectedComponentsWithStats(flat, connectivity=4)
    parent = np.zeros(nf, np.int64)  # the part of ``seeds`` each flat part lies in
    ys, xs = np.nonzero(flab)
    parent[flab[ys, xs]] = lab[ys, xs]
    cored = np.zeros(nf, bool)
    cored[flab[cv2.erode(flat, np.ones((3, 3), np.uint8)) > 0]] = True
    face = cored & (fstats[:, cv2.CC_STAT_AREA] >= np.maximum(MIN_SEED_PIXELS, TOP_FACE_SHARE * stats[parent, cv2.CC_STAT_AREA]))
    face[0] = False
    out = seeds
    for j in np.nonzero(np.bincount(parent[face], minlength=n) >= 2)[0]:
        faces = np.nonzero(face & (parent == j))[0]
        part = lab == j
        level = min(float(np.median(height[flab == f])) for f in faces) - VALLEY_DEPTH_M
        _, ulab = cv2.connectedComponents((part & (height >= level)).astype(np.uint8), connectivity=4)
        ids = set(np.unique(ulab[np.isin(flab, faces)]).tolist()) - {0}
        if len(ids) < 2:
            continue  # the faces join above the level: one object (or none told apart)
        if out is seeds:
            out = seeds.copy()
        out[part] = 0
        out[np.isin(ulab, list(ids))] = 1  # each face with what lies above the level around it
    return out


def split_necks(seeds: np.ndarray) -> np.ndarray:
    """``seeds`` (uint8 0/1) with each connected part that an erosion by one pixel (failing that, by two) splits
    into two or more parts of ``MIN_SEED_PIXELS`` or more replaced by those parts (the eroded pixels come back in
    the growing step).

    Why: three screws on a short cable lie a pixel or two apart in the image; the net marks the same-class
    boundary at half resolution and can miss so narrow a gap, leaving round heads joined by a neck a few pixels
    wide, which the erosion cuts. A part that erosion leaves whole, or shrinks to one part or none, stays as it was."""
    n, lab = cv2.connectedComponents(seeds, connectivity=4)
    out = seeds.copy()
    done = np.zeros(n, bool)
    done[0] = True
    for r in (1, 2):
        eroded = cv2.erode(seeds, np.ones((2 * r + 1, 2 * r + 1), np.uint8))
        ne, elab, estats, _ = cv2.connectedComponentsWithStats(eroded, connectivity=4)
        big = np.nonzero(estats[1:, cv2.CC_STAT_AREA] >= MIN_SEED_PIXELS)[0] + 1
        if len(big) < 2:
            continue
        parent = np.zeros(ne, np.int64)  # the part each eroded piece lies in (an eroded pixel lies inside it)
        ys, xs = np.nonzero(eroded)
        parent[elab[ys, xs]] = lab[ys, xs]
        pieces = np.bincount(parent[big], minlength=n)
        split = np.nonzero((pieces >= 2) & ~done)[0]
        if len(split) == 0:
            continue
        out[np.isin(lab, split)] = 0
        out[np.isin(elab, big[np.isin(parent[big], split)])] = 1
        done[split] = True
    return out


def absorb_continuations(insts: list[Instance], height: np.ndarray, occluder: np.ndarray | None) -> list[Instance]:
    """Give a region whose face runs on, at the same height and with no step, into a larger instance of
    another class to that instance.

    Why: an object's top face ends at a height step (a screw on a cable, a cable on the module, a plate on a
    cell, a cell on the one below) or at a gap (the floor between stacks). A patch of the module face the net
    labels "cable" (beside an arm, where context is cut off) or a corner of a leaf cell labelled "module"
    has neither: it is part of the larger face around it, not an object of its own.

    The larger region's median height must match too, unless its face encloses the region (``ENCLOSED_SHARE``
    of a ring ``ENCLOSED_RING_PX`` wide lies on it at the region's height): a cell being lifted off the one below
    was taken in with the visible part of that one, so the region's median was the lifted cell's, and a corner
    of the lower cell inside it, labelled "plate", was picked as one (generated:134, three robots). The wide
    ring tells that face from a spill: a cell's mask that took in the edges of a plate on it is at the plate's
    height only in the ring's first pixels.

    Two such regions of like size (the larger under twice the smaller) are one face too, but which object it is
    the image does not say: it takes the larger's class and is ``ambiguous``, a detection seen only in part (a
    strip of a leaf cell at the image's border, more of it labelled "plate" than "leaf cell", generated:214)."""
    H, W = height.shape
    info = []
    owner = np.full((H, W), -1, np.int32)
    for i, inst in enumerate(insts):
        x, y, w, h = inst.bounds()
        crop = inst.mask[y : y + h, x : x + w]
        zs = height[y : y + h, x : x + w][crop]
        info.append({"box": (x, y, w, h), "area": len(zs), "h": float(np.median(zs)) if len(zs) else 0.0})
        owner[y : y + h, x : x + w][crop] = i
    order = sorted(range(len(insts)), key=lambda i: info[i]["area"])
    absorbed: dict[int, int] = {}

    def ring(i: int, px: int) -> tuple[int, np.ndarray, np.ndarray]:
        """The pixels ``px`` wide round region ``i`` (less the occluder's): how many, their owners, at its height."""
        x, y, w, h = info[i]["box"]
        ys, xs = slice(max(0, y - px), min(H, y + h + px)), slice(max(0, x - px), min(W, x + w + px))
        mi = insts[i].mask[ys, xs]
        r = cv2.dilate(mi.astype(np.uint8), np.ones((2 * px + 1,) * 2, np.uint8)).astype(bool) & ~mi
        if occluder is not None:
            r &= ~occluder[ys, xs]
        return int(np.count_nonzero(r)), owner[ys, xs][r], np.abs(height[ys, xs][r] - info[i]["h"]) <= SAME_FACE_M

    def best_of(i: int, near: np.ndarray, level: np.ndarray, need: float, same_median: bool) -> int | None:
        best, best_n = None, 0
        for j in np.unique(near[near >= 0]):
            j = int(j)
            while j in absorbed:
                j = absorbed[j]
            if j == i or insts[j].class_index == insts[i].class_index or info[j]["area"] < info[i]["area"]:
                continue
            if same_median and abs(info[j]["h"] - info[i]["h"]) > SAME_FACE_M:
                continue
            if info[j]["area"] < 2 * info[i]["area"] and not same_median:
                continue  # like sizes: only a face that runs on level (the enclosure rule is for a patch in a face)
            n = int(np.count_nonzero((near == j) & level))
            if n >= need and n > best_n:
                best, best_n = j, n
        return best

    for i in order:
        n_ring, near, level = ring(i, 2)
        if n_ring == 0:
            continue
        best = best_of(i, near, level, CONTINUATION_SHARE * n_ring, same_median=True)
        if best is None and np.count_nonzero((near >= 0) & level) >= ENCLOSED_SHARE * n_ring:
            n_wide, near_w, level_w = ring(i, ENCLOSED_RING_PX)
            best = best_of(i, near_w, level_w, ENCLOSED_SHARE * n_wide, same_median=False)
        if best is not None:
            x, y, w, h = info[i]["box"]
            J = insts[best]
            area = info[best]["area"] + info[i]["area"]
            bx, by, bw, bh = info[best]["box"]
            box = (min(x, bx), min(y, by), max(x + w, bx + bw) - min(x, bx), max(y + h, by + bh) - min(y, by))
            ambiguous = J.ambiguous or insts[i].ambiguous or info[best]["area"] < 2 * info[i]["area"]
            insts[best] = Instance(J.class_index, J.mask | insts[i].mask, (J.score * info[best]["area"] + insts[i].score * info[i]["area"]) / area, box,
                                   ambiguous)
            info[best]["area"] = area
            info[best]["box"] = box
            owner[insts[i].mask] = best
            absorbed[i] = best
    return [inst for i, inst in enumerate(insts) if i not in absorbed]


def merge_occluded(lab: np.ndarray, k: int, m: np.ndarray, height: np.ndarray, occluder: np.ndarray | None) -> list[list[int]]:
    """Join instances of one class that are one object cut apart by something nearer the camera; returns the
    groups of instance labels (1..k in ``lab``, one class's crop; ``m`` its class mask).

    Why: an arm over the module, or a carried object, splits one top face into several fragments, and each
    would become a track. Two fragments are one object when (1) they lie in different connected regions of
    the class mask (fragments the learned boundary split, such as neighbouring leaf cells, stay apart),
    (2) their top surfaces are at one height, (3) both touch something in front of them, and (4) what lies
    between them (the rest of their joint convex hull) is in front: a robot pixel or a surface above theirs.
    A gap that shows something lower (the tray floor between two stacks, the cells below a top cell) or
    another instance of the class keeps them apart."""
    _, raw = cv2.connectedComponents(m, connectivity=8)
    region = np.zeros(k + 1, np.int32)
    fg = lab > 0
    region[lab[fg]] = raw[fg]  # an instance lies in one region of the class mask
    if len(set(region[1:].tolist())) < 2:
        return [[i] for i in range(1, k + 1)]
    ring_kernel = np.ones((5, 5), np.uint8)
    items = []
    for i in range(1, k + 1):
        mi = (lab == i).astype(np.uint8)
        x, y, w, h = cv2.boundingRect(mi)
        ys, xs = slice(max(0, y - 2), y + h + 2), slice(max(0, x - 2), x + w + 2)
        zi = height[y : y + h, x : x + w][mi[y : y + h, x : x + w] > 0]
        top = float(np.percentile(zi[:: max(1, len(zi) // 400)], 90))
        ring = cv2.dilate(mi[ys, xs], ring_kernel).astype(bool) & (mi[ys, xs] == 0)
        front = height[ys, xs] > top + OCCLUDER_ABOVE_M
        if occluder is not None:
            front |= occluder[ys, xs]
        if not (ring & front).any():
            continue  # nothing in front of it: not a fragment of an occluded object
        cnts, _ = cv2.findContours(mi[y : y + h, x : x + w], cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        hull = cv2.convexHull(np.concatenate(cnts) + np.array([x, y], np.int32))
        items.append({"labels": [i], "regions": {int(region[i])}, "h": top, "box": (x, y, x + w, y + h), "hull": hull})
    merged = True
    while merged and len(items) > 1:
        merged = False
        for a in range(len(items)):
            for b in range(a + 1, len(items)):
                A, B = items[a], items[b]
                if A["regions"] & B["regions"] or abs(A["h"] - B["h"]) > MERGE_HEIGHT_TOL_M:
                    continue
                hull = cv2.convexHull(np.concatenate([A["hull"], B["hull"]]))
                if _joined_by_occluder(A, B, hull, lab, height, occluder):
                    box = (min(A["box"][0], B["box"][0]), min(A["box"][1], B["box"][1]), max(A["box"][2], B["box"][2]), max(A["box"][3], B["box"][3]))
                    items[a] = {"labels": A["labels"] + B["labels"], "regions": A["regions"] | B["regions"], "h": max(A["h"], B["h"]), "box": box, "hull": hull}
                    del items[b]
                    merged = True
                    break
            if merged:
                break
    grouped = {i for it in items for i in it["labels"]}
    return [it["labels"] for it in items] + [[i] for i in range(1, k + 1) if i not in grouped]


def _joined_by_occluder(A: dict, B: dict, hull: np.ndarray, lab: np.ndarray, height: np.ndarray, occluder: np.ndarray | None) -> bool:
    x0, y0 = min(A["box"][0], B["box"][0]), min(A["box"][1], B["box"][1])
    x1, y1 = max(A["box"][2], B["box"][2]), max(A["box"][3], B["box"][3])
    sl = (slice(y0, y1), slice(x0, x1))
    inside = np.zeros((y1 - y0, x1 - x0), np.uint8)
    cv2.fillConvexPoly(inside, hull - np.array([x0, y0], np.int32), 1)
    labs = lab[sl]
    both = np.isin(labs, A["labels"] + B["labels"])
    between = inside.astype(bool) & ~both
    n_between = int(np.count_nonzero(between))
    if n_between == 0:
        return False
    front = height[sl] > max(A["h"], B["h"]) + OCCLUDER_ABOVE_M
    if occluder is not None:
        front |= occluder[sl]
    front &= labs == 0  # another instance of this class in the gap: a different object lies between them
    explained = int(np.count_nonzero(between & front))
    return explained > 0 and n_between - explained <= MERGE_MAX_UNEXPLAINED * int(np.count_nonzero(inside))


class LearnedPerception:
    """Instance segmentation by the shipped model; same interface as OraclePerception.

    ``body_classes`` is accepted for interface parity and ignored (the model never reads simulator ids).
    ``robot_bodies`` only marks the arms' own pixels for the occlusion check (``partial``), as the robots
    know their own geometry; object pixels come from the model alone. ``tray``: the levels of the tray in view
    (``TrayLevels.of_pack``), as the world model's tray gate knows them; the height limits follow it.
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
        min_top_width: dict[str, float] | None = None,
        min_top_z: dict[str, float] | None = None,
        backend: str = "auto",
        tray: TrayLevels | None = None,
    ):
        t0 = time.perf_counter()
        wpath = Path(weights) if weights is not None else asset_path(DEFAULT_WEIGHTS)
        if not wpath.is_file():
            raise FileNotFoundError(f"no model weights at {wpath}; train them with: bt-disasm perception train")
        self.weights_path = wpath
        self.robot_bodies = set(robot_bodies)
        self.score_threshold = score_threshold
        self.record = load_record(wpath)
        self.classes = tuple(self.record.get("classes", CLASSES))
        # narrowest plausible top face per class, measured on the training set (evaluate.size_prior)
        self.postprocess = load_postprocess(wpath)
        self.min_top_width = dict(self.postprocess.get("min_top_width_m", {}) if min_top_width is None else min_top_width)
        # lowest plausible top face per class (evaluate.height_prior); absent in older constants: no limit. Measured
        # over the calibration images' tray, carried over to the tray in front of the camera (``tray``)
        cal = self.postprocess.get("calibration_tray")
        self.calibration_tray = TrayLevels(**cal) if cal else CALIBRATION_TRAY
        self._calibrated_min_top_z = dict(self.postprocess.get("min_top_z_m", {}) if min_top_z is None else min_top_z)
        self.set_tray(tray)
        # the forward pass: ONNX Runtime where the graph beside the weights matches them, else torch (runtime)
        self.runner, self.backend_note = open_runner(wpath, backend, threads, tuple(image_size))
        self.backend = self.runner.name
        self.load_s = time.perf_counter() - t0

    def set_tray(self, tray: TrayLevels | None) -> None:
        """Look at ``tray`` from now on (None: the limits as measured, world heights)."""
        self.tray = tray
        self.min_top_z = height_limits(self._calibrated_min_top_z, self.calibration_tray, tray)
        # the network saw heights over trays on the table: over a raised tray, heights above its floor as they were
        self._lift = 0.0 if tray is None else tray.floor_z - self.calibration_tray.floor_z

    def robot_mask(self, image: CameraImage) -> np.ndarray | None:
        """The robots' own pixels (a robot knows its geometry; the segmentation buffer stands in for that)."""
        if not self.robot_bodies:
            return None
        seg = image.seg_body
        out = np.zeros(seg.shape, bool)
        for b in self.robot_bodies:
            out |= seg == b
        return out

    def segment(self, image: CameraImage, robot: np.ndarray | None = None) -> list[Instance]:
        """Instance masks for one image. Pixels of the robots themselves (``robot``, or from
        ``robot_bodies``) are never objects, and mark what may cut an object into fragments."""
        t0 = time.perf_counter()
        if robot is None:
            robot = self.robot_mask(image)
        height = height_map(image.depth_m, image.K, image.T_world_cam)
        lift = self._lift
        x = make_input(image.rgb, image.depth_m, image.K, image.T_world_cam, height if lift == 0.0 else height - np.float32(lift))[None]
        t1 = time.perf_counter()
        cls_map, prob, boundary = self.runner(x)
        t2 = time.perf_counter()
        if prob.shape != cls_map.shape:
            prob = cv2.resize(prob, cls_map.shape[::-1], interpolation=cv2.INTER_NEAREST)
        if robot is not None:
            cls_map = np.where(robot, np.uint8(0), cls_map)
        out = instances_from_output(cls_map, boundary, prob, height, robot)
        t3 = time.perf_counter()
        # where the time of the last call went (ms): inputs, network (with per-pixel decoding), instances
        self.last_timing = {"input_ms": (t1 - t0) * 1e3, "net_ms": (t2 - t1) * 1e3, "instances_ms": (t3 - t2) * 1e3}
        return out

    def detection(self, inst: Instance, image: CameraImage, blocked: np.ndarray | None) -> Detection | None:
        """The 3-D detection of one instance, or None when it has no grippable top face or one narrower than
        any object of its class shows (``min_top_width``), or whose top lies below the lowest any object of its
        class has (``min_top_z``: the bare tray floor is no leaf cell)."""
        cls = self.classes[inst.class_index]
        det = detection_from_mask(inst.mask, image.depth_m, image.K, image.T_world_cam, cls, inst.score, image.robot, blocked, box=inst.bounds())
        if det is None:  # the mask may have taken in the edge of what lies on the object (a screw on a cable, a
            # cable on a module): its top is then that object's, a strip too thin to pass; try the object's own top
            det = detection_from_mask(inst.mask, image.depth_m, image.K, image.T_world_cam, cls, inst.score, image.robot, blocked,
                                      box=inst.bounds(), top_percentile=SPILL_TOP_PERCENTILE)
        if det is not None and min(det.footprint[2], det.footprint[3]) < self.min_top_width.get(cls, 0.0):
            return None
        if det is not None and det.top_z < self.min_top_z.get(cls, -np.inf):
            return None
        if det is not None and inst.ambiguous:
            det.partial = True  # two classes' regions of like size on one face: the object is not seen whole
        return det

    def detect(self, image: CameraImage) -> list[Detection]:
        blocked = self.robot_mask(image)
        out: list[Detection] = []
        for inst in self.segment(image, blocked):
            if inst.score < self.score_threshold:
                continue
            det = self.detection(inst, image, blocked)
            if det is not None:
                out.append(det)
        return out
