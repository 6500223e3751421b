"""Rendered, automatically labelled RGB-D images for the learned perception model.

Why a generator (not hand labels): the paper labelled 93 images by hand; the simulator gives exact instance
labels for free, so we render thousands of scenes that cover what the loop shows the camera: every disassembly
stage (cover on, screws gone, cables gone, stacks of leaf cells partly emptied, module gone), the other arm
anywhere over the pack (sometimes carrying an object), jittered object placement, random colours within
class-plausible ranges, random lighting and shadows, and camera noise.

Determinism: scene ``i`` of a run with seed ``s`` depends only on ``(s, i)`` (``numpy.random.SeedSequence``),
so a shard can be regenerated on its own and train/eval sets are kept apart by seed.

On-disk format (one folder per dataset; see docs/perception.md)::

    meta.json            generator parameters, classes, image size, intrinsics, shard list, counts
    shard_00000.npz      images [start, start + n) of the folder (``np.savez_compressed``):
      rgb      (n, H, W, 3) uint8      camera image after colour/lighting randomisation and noise
      depth    (n, H, W)    uint16     metric z-depth in units of 0.1 mm (noise included)
      inst     (n, H, W)    uint8      0 = no object, 1..254 = object instance id in that image, 255 = robot
      T_world_cam (n, 4, 4) float64    optical-frame pose (OpenCV axes) in the world
      camera   (n,)         <U16       which robot's camera
      obj_image (m,) int32, obj_id (m,) uint8, obj_class (m,) uint8 (index into classes),
      obj_top  (m, 3) float64 (true top-face centre, world), obj_name (m,) <U32
                                        one row per labelled instance (visible in the image)
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Iterator

import numpy as np
from bt_disasm.sim._pybullet import p

from bt_disasm.perception.classes import LEARNED_CLASSES
from bt_disasm.config import CameraConfig, CellConfig, ObjectSpec, PackConfig, load_cell, load_pack
from bt_disasm.sim.kinematics import matrix_from_quat, pose_matrix, quat_from_matrix, rot_z, tool_down_rotation
from bt_disasm.sim.world import World

CLASSES = LEARNED_CLASSES
ROBOT_ID = 255
DEPTH_SCALE = 1e-4  # metres per depth unit on disk
FAR_AWAY = (0.0, 6.0, -3.0)  # removed objects are parked here, out of every view
PACK_COLOUR_SHARE = 0.35  # GeneratorOptions.p_pack_colour of ``--pack`` sets

# class-plausible colours: (base rgb, per-channel jitter), one of which is picked per object
PALETTES: dict[str, list[tuple[tuple[float, float, float], float]]] = {
    "battery_top": [((0.25, 0.55, 0.85), 0.12), ((0.6, 0.62, 0.65), 0.1), ((0.15, 0.2, 0.3), 0.06)],
    "screw": [((0.8, 0.8, 0.2), 0.12), ((0.72, 0.72, 0.75), 0.1), ((0.75, 0.55, 0.25), 0.1)],
    "cable": [((0.85, 0.25, 0.2), 0.12), ((0.9, 0.5, 0.15), 0.1), ((0.15, 0.15, 0.15), 0.05)],
    "plate": [((0.72, 0.45, 0.2), 0.1), ((0.78, 0.78, 0.8), 0.08)],
    "battery_module": [((0.3, 0.3, 0.3), 0.08), ((0.22, 0.25, 0.35), 0.06)],
    "leaf_cell": [((0.55, 0.55, 0.6), 0.1), ((0.7, 0.7, 0.72), 0.08), ((0.5, 0.45, 0.4), 0.06)],
}


@dataclass(frozen=True)
class GeneratorOptions:
    """What varies between scenes, and how much."""

    cell: str = "ur10_x2"
    pack: str = "nissan_env200"
    # several packs (names, files or ``generated:S``): image i of a set shows packs[i % len(packs)]; empty: ``pack``
    packs: tuple[str, ...] = ()
    p_cover_on: float = 0.08
    # a late stage (screws, cables and mostly the module gone, stacks nearly or fully emptied: the tray floor in
    # view, as at the end of an episode); drawn only when > 0, so sets rendered without it stay as they were
    p_late: float = 0.0
    p_home_exact: float = 0.4  # the camera exactly at home (the loop's Perceive pose)
    joint_sigma_rad: float = 0.06  # perturbation of the camera arm's joints otherwise
    p_other_over_pack: float = 0.45  # the other arm somewhere over the pack (else at/near home)
    p_carry: float = 0.35  # ... carrying a removed object under its cup
    max_plates: int = 2  # plates (the pack has none) placed on free supports
    placement_jitter_m: float = 0.004
    yaw_jitter_deg: float = 2.0
    p_default_light: float = 0.25
    p_shadow: float = 0.3
    rgb_noise_max: float = 6.0  # std of Gaussian RGB noise, drawn per image in [0, max]
    depth_noise_max_m: float = 0.001  # std of Gaussian depth noise, drawn per image in [0, max]
    shard_size: int = 200
    # each pack object keeps its own colour from the pack file (slightly jittered) with this probability, else a
    # palette colour; drawn only when > 0 (the shipped pack's sets stay the same). ``--pack`` sets use
    # PACK_COLOUR_SHARE: a generated pack's plates are purple in an episode, a colour no palette has
    p_pack_colour: float = 0.0


@dataclass
class Sample:
    rgb: np.ndarray
    depth_m: np.ndarray
    inst: np.ndarray
    T_world_cam: np.ndarray
    camera: str
    objects: list[dict] = field(default_factory=list)  # {id, class, name, top}
    pack: str = ""  # the pack shown (its name as given to the generator)


def _stack_key(spec: ObjectSpec) -> tuple[float, float] | None:
    return (round(spec.xyz[0], 3), round(spec.xyz[1], 3)) if spec.object_class == "leaf_cell" else None


def pack_names(options: GeneratorOptions) -> tuple[str, ...]:
    """The packs a set of these options shows, in order (image i: ``[i % n]``)."""
    return tuple(options.packs) or (options.pack,)


def pack_of_image(options: GeneratorOptions, index: int) -> str:
    names = pack_names(options)
    return names[index % len(names)]


def pack_options(pack_arg: str | None) -> dict:
    """GeneratorOptions fields for a ``--pack`` argument (a name/file, ``generated:S``, ``generated:A-B`` or a
    comma-separated list; ``bt_disasm.packgen.parse_pack_list``): {} when unset (the shipped pack), ``pack``
    for one pack, ``packs`` for several, and ``p_pack_colour`` (objects in their pack file's colours at times)."""
    if not pack_arg:
        return {}
    from bt_disasm.packgen import parse_pack_list

    names = parse_pack_list(pack_arg)
    return ({"pack": names[0]} if len(names) == 1 else {"packs": tuple(names)}) | {"p_pack_colour": PACK_COLOUR_SHARE}


class SceneGenerator:
    """One PyBullet world reused for every scene; ``render(seed, index)`` sets it up and renders one image."""

    def __init__(self, options: GeneratorOptions = GeneratorOptions(), cell: CellConfig | None = None, pack: PackConfig | None = None,
                 pack_name: str | None = None):
        self.opts = options
        self.cell = cell or load_cell(options.cell)
        self.pack_name = pack_name or (options.pack if pack is None else pack.name)
        self.pack = pack or load_pack(self.pack_name)
        self.world = World(self.cell, self.pack)
        w, c = self.world, self.world.client
        self.client = c
        self.cam_cfg: CameraConfig = self.cell.camera
        cc = self.cam_cfg
        self.K = np.array([[cc.fx, 0.0, cc.width / 2], [0.0, cc.fy, cc.height / 2], [0.0, 0.0, 1.0]])
        self._proj = p.computeProjectionMatrixFOV(cc.fov_v_deg, cc.width / cc.height, cc.near, cc.far)
        self.specs = {n: o.spec for n, o in w.objects.items()}
        self.home_xyz = {n: np.array(self.pack.world_xyz(s)) for n, s in self.specs.items()}
        # stacks of leaf cells, top first
        stacks: dict[tuple[float, float], list[str]] = {}
        for n, s in self.specs.items():
            k = _stack_key(s)
            if k is not None:
                stacks.setdefault(k, []).append(n)
        self.stacks = [sorted(v, key=lambda n: -self.specs[n].xyz[2]) for v in stacks.values()]
        self.stack_of = {n: k for k, st in enumerate(self.stacks) for n in st}
        self.holders: dict[str, list[str]] = {}
        for n, s in self.specs.items():
            for held in s.holds:
                self.holders.setdefault(held, []).append(n)
        self.covered_by: dict[str, list[str]] = {}
        for n, s in self.specs.items():
            for cov in s.covers:
                if cov != "*":
                    self.covered_by.setdefault(cov, []).append(n)
        self.cover = [n for n, s in self.specs.items() if "*" in s.covers]
        # plates that are part of the pack (a generated pack's, lying on a stack's top cell): they come off before
        # the cells below them, and move with their stack. The shipped pack has none (then no draw is made for them)
        self.pack_plates = [n for n, s in self.specs.items() if s.object_class == "plate"]
        self.plate_on: dict[str, str] = {}  # pack plate -> the leaf cell (or other object) it lies on
        for n in self.pack_plates:
            under = [c for c in self.specs[n].covers if c != "*" and c in self.specs]
            if under:
                self.plate_on[n] = under[0]
        # the generator's own plates are named apart from the pack's (the shipped pack's sets keep Plate_1, Plate_2)
        self.extra_plate_prefix = "Extra_Plate_" if self.pack_plates else "Plate_"
        self.robot_bodies = {r.body for r in w.robots.values()}
        # plates: a small pool of bodies parked far away until a scene places them
        self.plates: list[int] = []
        for i in range(options.max_plates):
            half = [0.04, 0.03, 0.002]
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=(0.7, 0.45, 0.2, 1), physicsClientId=c)
            self.plates.append(p.createMultiBody(0, -1, vis, basePosition=FAR_AWAY, physicsClientId=c))
        self.n_fixture_links = p.getNumJoints(w.static_body, physicsClientId=c)
        self.fixture_colors = [b.color for b in w.fixtures]

    def close(self) -> None:
        self.world.close()

    # ------------------------------------------------------------------ scene set-up
    def _stage(self, rng: np.random.Generator) -> set[str]:
        """Names removed at a random disassembly stage that respects the precedence constraints."""
        names = list(self.specs)
        if rng.random() < self.opts.p_cover_on:
            return set()
        if self.opts.p_late > 0 and rng.random() < self.opts.p_late:
            return self._late_stage(rng)
        removed = set(self.cover)
        # the pack's own plates: each one gone or still on its support (no draw for a pack without plates)
        if self.pack_plates:
            p_plate = rng.choice([0.0, 0.5, 1.0])
            removed |= {n for n in self.pack_plates if rng.random() < p_plate}
        kept_on = {self.plate_on[n] for n in self.pack_plates if n not in removed and n in self.plate_on}
        # leaf-cell stacks: remove the top k cells of each stack (none under a plate that is still there)
        for st in self.stacks:
            k = int(rng.choice(len(st) + 1, p=_stack_probs(len(st))))
            removed |= set(st[:k]) if not kept_on & set(st) else set()
        # screws, then cables they hold (all holders gone), then what the cables cover
        frac = rng.choice([0.0, 0.5, 1.0, rng.random()])
        for n in names:
            if self.specs[n].object_class == "screw" and rng.random() < frac:
                removed.add(n)
        p_next = rng.random()
        for n in names:
            hs = self.holders.get(n)
            if hs and all(h in removed for h in hs) and rng.random() < p_next:
                removed.add(n)
        for n in names:
            cs = self.covered_by.get(n)
            free = all(c in removed for c in cs) if cs else self._bare_module(n)  # a module without cables is free at once
            if free and rng.random() < 0.4:
                removed.add(n)
        return removed

    def _bare_module(self, name: str) -> bool:
        """A module nothing covers (a generated pack's module without cables): it may go as soon as the cover is off.
        (The shipped pack's module has cables: no draw is made for it here, so its sets stay the same.)"""
        return self.specs[name].object_class == "battery_module" and not self.covered_by.get(name)

    def _late_stage(self, rng: np.random.Generator) -> set[str]:
        """Cover, screws and cables gone; the module gone with p 0.7 (it is free once the cables are); each stack
        emptied, or down to its last one or two cells."""
        removed = set(self.cover)
        removed |= {n for n, s in self.specs.items() if s.object_class in ("screw", "cable", "plate")}  # plates before cells
        for n, s in self.specs.items():
            cs = self.covered_by.get(n)
            free = all(c in removed for c in cs) if cs else self._bare_module(n)
            if free and s.object_class != "leaf_cell" and rng.random() < 0.7:
                removed.add(n)
        for st in self.stacks:
            left = int(rng.choice(3, p=[0.55, 0.3, 0.15]))  # cells still on the stack
            removed |= set(st[: max(0, len(st) - left)])
        return removed

    def _place(self, rng: np.random.Generator, removed: set[str]) -> None:
        c = self.client
        o = self.opts
        jit: dict[str, np.ndarray] = {}
        groups: dict[object, np.ndarray] = {}
        for n, s in self.specs.items():
            under = self.plate_on.get(n)  # a pack plate moves with the stack it lies on
            key = ("stack", self.stack_of[n]) if n in self.stack_of else ("stack", self.stack_of[under]) if under in self.stack_of else n
            if key not in groups:
                groups[key] = np.array([*rng.normal(0, o.placement_jitter_m, 2), 0.0])
            jit[n] = groups[key] + np.array([*rng.normal(0, 0.0008, 2), 0.0])
        # fastened things move with what they fasten: screws follow their cable
        for n, s in self.specs.items():
            for held in s.holds:
                jit[n] = jit[held] + np.array([*rng.normal(0, 0.0005, 2), 0.0])
        for n, s in self.specs.items():
            body = self.world.objects[n].body
            if n in removed:
                p.resetBasePositionAndOrientation(body, FAR_AWAY, [0, 0, 0, 1], physicsClientId=c)
                continue
            yaw0 = self.pack.world_yaw(s)
            yaw = yaw0 + math.radians(rng.normal(0, o.yaw_jitter_deg)) if s.shape == "box" and not s.covers == ("*",) else yaw0
            q = quat_from_matrix(rot_z(yaw))
            p.resetBasePositionAndOrientation(body, (self.home_xyz[n] + jit[n]).tolist(), q.tolist(), physicsClientId=c)

    def _supports(self, removed: set[str]) -> list[tuple[np.ndarray, tuple[float, float], float, float]]:
        """Free flat surfaces a plate can lie on: (centre xy, half extents, top z, yaw in the world)."""
        out = []
        taken = {self.plate_on[n] for n in self.pack_plates if n not in removed and n in self.plate_on}
        for st in self.stacks:
            left = [n for n in st if n not in removed]
            s = self.specs[st[0]]
            xy = self.home_xyz[st[0]][:2]
            if left and left[0] in taken:
                continue  # a pack plate lies there already
            if left:
                top = self.home_xyz[left[0]][2] + s.half_height
            else:
                top = self.pack.origin[2] + self.pack.tray.floor
            out.append((xy, (s.size[0] / 2, s.size[1] / 2), top, self.pack.world_yaw(s)))
        for n, s in self.specs.items():
            if s.object_class == "battery_module" and n not in removed and all(cv in removed for cv in self.covered_by.get(n, [])):
                if n in taken:
                    continue
                out.append((self.home_xyz[n][:2], (s.size[0] / 2, s.size[1] / 2), self.home_xyz[n][2] + s.half_height, self.pack.world_yaw(s)))
        return out

    def _plates(self, rng: np.random.Generator, removed: set[str]) -> list[tuple[int, np.ndarray, float]]:
        c = self.client
        placed = []
        sup = self._supports(removed) if not (set(self.cover) - removed) else []
        n = int(rng.integers(0, self.opts.max_plates + 1)) if sup else 0
        order = rng.permutation(len(sup))[:n]
        for body, si in zip(self.plates, list(order) + [None] * len(self.plates)):
            if si is None:
                p.resetBasePositionAndOrientation(body, FAR_AWAY, [0, 0, 0, 1], physicsClientId=c)
                continue
            xy, (hx, hy), top, syaw = sup[si]
            sx, sy = rng.uniform(0.05, 0.11), rng.uniform(0.03, 0.07)
            th = rng.uniform(0.003, 0.006)
            yaw = rng.uniform(-0.3, 0.3) + (math.pi / 2 if rng.random() < 0.3 else 0.0)
            mx, my = max(0.0, hx - 0.06), max(0.0, hy - 0.05)
            # the offset and the plate's yaw are in the support's frame (a turned pack or stack turns them)
            cxy = xy + rot_z(syaw)[:2, :2] @ np.array([rng.uniform(-mx, mx), rng.uniform(-my, my)])
            yaw += syaw
            # a plate is a fresh visual each scene (its size varies): recreate it in place of the pooled one
            p.removeBody(body, physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[sx / 2, sy / 2, th / 2], rgbaColor=(0.7, 0.45, 0.2, 1), physicsClientId=c)
            pos = [float(cxy[0]), float(cxy[1]), float(top + th / 2)]
            nb = p.createMultiBody(0, -1, vis, basePosition=pos, baseOrientation=quat_from_matrix(rot_z(yaw)).tolist(), physicsClientId=c)
            self.plates[self.plates.index(body)] = nb
            placed.append((nb, np.array([pos[0], pos[1], top + th]), yaw))
        return placed

    def _colours(self, rng: np.random.Generator, plates: list[int]) -> None:
        c = self.client
        for n, s in self.specs.items():
            if self.opts.p_pack_colour > 0 and rng.random() < self.opts.p_pack_colour:
                col = np.clip(np.array(s.color[:3]) * rng.uniform(0.9, 1.1) + rng.uniform(-0.03, 0.03, 3), 0, 1)
                p.changeVisualShape(self.world.objects[n].body, -1, rgbaColor=[*col, 1.0], physicsClientId=c)
                continue
            self._paint(self.world.objects[n].body, -1, s.object_class, rng)
        for b in plates:
            self._paint(b, -1, "plate", rng)
        # fixtures (table, tray, bins): jitter their colour and brightness
        for li in range(-1, self.n_fixture_links):
            base = np.array(self.fixture_colors[li + 1][:3])
            col = np.clip(base * rng.uniform(0.75, 1.25) + rng.normal(0, 0.05, 3), 0, 1)
            p.changeVisualShape(self.world.static_body, li, rgbaColor=[*col, 1.0], physicsClientId=c)

    def _paint(self, body: int, link: int, cls: str, rng: np.random.Generator) -> None:
        pal = PALETTES[cls]
        base, jit = pal[int(rng.integers(len(pal)))] if rng.random() < 0.5 else pal[0]
        col = np.clip(np.array(base) * rng.uniform(0.85, 1.15) + rng.uniform(-jit, jit, 3), 0, 1)
        p.changeVisualShape(body, link, rgbaColor=[*col, 1.0], physicsClientId=self.client)

    def _arms(self, rng: np.random.Generator, camera_robot: str, removed: set[str]) -> None:
        w = self.world
        o = self.opts
        for name, r in w.robots.items():
            if name == camera_robot:
                q = r.home_q.copy()
                if rng.random() >= o.p_home_exact:
                    q = q + rng.normal(0, o.joint_sigma_rad, 6) * np.array([1.0, 0.8, 0.8, 1.0, 1.0, 1.0])
            else:
                q = r.home_q + rng.normal(0, 0.03, 6)
                if rng.random() < o.p_other_over_pack:
                    q = self._over_pack(rng, r, q)
            w._set_q(r, q)
        # another arm may carry something it took off the pack (with 3+ robots: any of the others; the
        # extra draw is made only then, so two-robot scenes stay what they were for a given seed)
        other = [n for n in w.robots if n != camera_robot]
        if removed and other and rng.random() < o.p_carry:
            obj = sorted(removed)[int(rng.integers(len(removed)))]
            spec = self.specs[obj]
            carrier = other[int(rng.integers(len(other)))] if len(other) > 1 else other[0]
            tp, tq = w.link_pose(carrier, "tool_link")
            R = matrix_from_quat(tq)
            centre = tp + R[:, 2] * (spec.half_height + 0.001)
            p.resetBasePositionAndOrientation(w.objects[obj].body, centre.tolist(), tq.tolist(), physicsClientId=self.client)

    def _over_pack(self, rng: np.random.Generator, robot, q_default: np.ndarray) -> np.ndarray:
        sx, sy, _ = self.pack.tray.outer
        target = np.array(self.pack.to_world(rng.uniform(-sx / 2, sx / 2), rng.uniform(-sy / 2, sy / 2), rng.uniform(0.12, 0.45)))
        T = pose_matrix(target, tool_down_rotation(rng.uniform(-math.pi, math.pi)))
        lim = np.full(6, 2 * math.pi)
        sols = robot.kin.ik_tool_candidates(T, robot.home_q, -lim, lim)
        return sols[0] if sols else q_default

    # ------------------------------------------------------------------ rendering
    def render(self, seed: int, index: int) -> Sample:
        rng = np.random.default_rng(np.random.SeedSequence([seed, index]))
        robots = list(self.world.robots)
        cam_robot = robots[int(rng.integers(len(robots)))]
        removed = self._stage(rng)
        self._place(rng, removed)
        plates = self._plates(rng, removed)
        self._colours(rng, [b for b, _, _ in plates])
        self._arms(rng, cam_robot, removed)
        return self._capture(rng, cam_robot, removed, plates)

    def _capture(self, rng: np.random.Generator, robot: str, removed: set[str], plates) -> Sample:
        w, cc, o = self.world, self.cam_cfg, self.opts
        pos, quat = w.link_pose(robot, "camera_link")
        T = np.eye(4)
        T[:3, :3] = matrix_from_quat(quat)
        T[:3, 3] = pos
        eye, fwd, down = T[:3, 3], T[:3, 2], T[:3, 1]
        view = p.computeViewMatrix(eye.tolist(), (eye + fwd).tolist(), (-down).tolist())
        kw: dict = {}
        if rng.random() >= o.p_default_light:
            d = rng.normal(0, 1, 3)
            d[2] = abs(d[2]) + 0.5
            kw = dict(
                lightDirection=(d / np.linalg.norm(d) * 10).tolist(),
                lightColor=np.clip(1 - rng.uniform(0, 0.2, 3), 0, 1).tolist(),
                lightAmbientCoeff=float(rng.uniform(0.4, 0.8)),
                lightDiffuseCoeff=float(rng.uniform(0.2, 0.6)),
                lightSpecularCoeff=float(rng.uniform(0.0, 0.3)),
                shadow=int(rng.random() < o.p_shadow),
            )
        _, _, rgba, zbuf, seg = p.getCameraImage(
            cc.width, cc.height, view, self._proj, renderer=p.ER_TINY_RENDERER,
            flags=p.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX, physicsClientId=self.client, **kw,
        )
        h, wd = cc.height, cc.width
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(h, wd, 4)[:, :, :3]
        zb = np.asarray(zbuf, dtype=np.float32).reshape(h, wd)
        depth = (cc.far * cc.near / (cc.far - (cc.far - cc.near) * zb)).astype(np.float32)
        seg = np.asarray(seg, dtype=np.int64).reshape(h, wd)
        body = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
        # labels
        inst = np.zeros((h, wd), np.uint8)
        inst[np.isin(body, list(self.robot_bodies))] = ROBOT_ID
        objects = []
        entries = [(n, w.objects[n].body, self.specs[n].object_class) for n in self.specs]
        entries += [(f"{self.extra_plate_prefix}{i + 1}", b, "plate") for i, (b, _, _) in enumerate(plates)]
        plate_top = {b: top for b, top, _ in plates}
        for n, b, cls in entries:
            m = body == b
            if not m.any():
                continue
            iid = len(objects) + 1
            inst[m] = iid
            if b in plate_top:
                top = plate_top[b]
            else:
                ppos, pq = p.getBasePositionAndOrientation(b, physicsClientId=self.client)
                top = np.array(ppos) + matrix_from_quat(pq)[:, 2] * self.specs[n].half_height
            objects.append({"id": iid, "class": cls, "name": n, "top": np.asarray(top, dtype=float)})
        # camera noise
        sig = rng.uniform(0, o.rgb_noise_max)
        if sig > 0:
            rgb = np.clip(rgb.astype(np.float32) + rng.normal(0, sig, rgb.shape), 0, 255).astype(np.uint8)
        dsig = rng.uniform(0, o.depth_noise_max_m)
        depth = (depth + rng.normal(0, dsig, depth.shape) * (depth / 0.8) ** 2).astype(np.float32)
        return Sample(np.ascontiguousarray(rgb), depth, inst, T, robot, objects, self.pack_name)


def _stack_probs(n: int) -> np.ndarray:
    """How many cells to take off a stack: full and partly emptied stacks both well represented."""
    w = np.ones(n + 1)
    w[0] = 2.0
    return w / w.sum()


# ---------------------------------------------------------------------------------------------- shards


_PACKS: dict[str, PackConfig] = {}


def write_dataset(
    out: Path,
    seed: int,
    count: int,
    options: GeneratorOptions = GeneratorOptions(),
    progress: Callable[[int], None] | None = None,
    pack_arg: str | None = None,
) -> Path:
    """Render ``count`` scenes with ``seed`` into ``out`` (npz shards + meta.json). With several packs
    (``options.packs``), image ``i`` shows ``pack_of_image(options, i)``: the same arguments give the same set.
    ``pack_arg``: the ``--pack`` argument that named the packs (kept in meta.json as ``pack_arg``)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    names = pack_names(options)
    cell = load_cell(options.cell)
    packs = _PACKS  # loaded once per process (a generated pack is drawn and checked on loading: about 1 s)
    gen = SceneGenerator(options, cell=cell, pack=None if len(names) == 1 else packs.setdefault(names[0], load_pack(names[0])), pack_name=names[0])
    shards = []
    try:
        for start in range(0, count, options.shard_size):
            n = min(options.shard_size, count - start)
            if len(names) == 1:
                samples = []
                for i in range(start, start + n):
                    samples.append(gen.render(seed, i))
                    if progress:
                        progress(1)
            else:  # one world per pack and shard: render that pack's images of the shard, then put them in order
                by_index: dict[int, Sample] = {}
                for j, pn in enumerate(names):
                    idx = [i for i in range(start, start + n) if i % len(names) == j]
                    if not idx:
                        continue
                    if gen.pack_name != pn:
                        gen.close()
                        gen = SceneGenerator(options, cell=cell, pack=packs.setdefault(pn, load_pack(pn)), pack_name=pn)
                    for i in idx:
                        by_index[i] = gen.render(seed, i)
                        if progress:
                            progress(1)
                samples = [by_index[i] for i in range(start, start + n)]
            name = f"shard_{start // options.shard_size:05d}.npz"
            save_shard(out / name, samples)
            shards.append({"file": name, "start": start, "count": n})
        meta = {
            "format": "bt_disasm.perception.dataset/1",
            "seed": seed,
            "count": count,
            "classes": list(CLASSES),
            "width": gen.cam_cfg.width,
            "height": gen.cam_cfg.height,
            "K": gen.K.tolist(),
            "depth_scale_m": DEPTH_SCALE,
            "robot_id": ROBOT_ID,
            "options": asdict(options),
            **({"pack_arg": pack_arg} if pack_arg else {}),
            "shards": shards,
        }
        (out / "meta.json").write_text(json.dumps(meta, indent=2))
    finally:
        gen.close()
    return out


def save_shard(path: Path, samples: list[Sample]) -> None:
    rows = [(i, o) for i, s in enumerate(samples) for o in s.objects]
    np.savez_compressed(
        path,
        rgb=np.stack([s.rgb for s in samples]),
        depth=np.stack([np.clip(np.round(s.depth_m / DEPTH_SCALE), 0, 65535).astype(np.uint16) for s in samples]),
        inst=np.stack([s.inst for s in samples]),
        T_world_cam=np.stack([s.T_world_cam for s in samples]),
        camera=np.array([s.camera for s in samples], dtype="<U16"),
        obj_image=np.array([i for i, _ in rows], dtype=np.int32),
        obj_id=np.array([o["id"] for _, o in rows], dtype=np.uint8),
        obj_class=np.array([CLASSES.index(o["class"]) for _, o in rows], dtype=np.uint8),
        obj_top=np.array([o["top"] for _, o in rows], dtype=np.float64).reshape(-1, 3),
        obj_name=np.array([o["name"] for _, o in rows], dtype="<U32"),
        pack=np.array([s.pack for s in samples], dtype="<U64"),
    )


@dataclass
class Dataset:
    """A dataset folder loaded into memory."""

    rgb: np.ndarray
    depth_m: np.ndarray  # float32 metres
    inst: np.ndarray
    T_world_cam: np.ndarray
    camera: np.ndarray
    obj_image: np.ndarray
    obj_id: np.ndarray
    obj_class: np.ndarray
    obj_top: np.ndarray
    obj_name: np.ndarray
    K: np.ndarray
    meta: dict
    pack: np.ndarray | None = None  # (n,) the pack each image shows (None: every image the meta's pack)

    def __post_init__(self) -> None:
        if self.pack is None:
            opts = self.meta.get("options", {})
            self.pack = np.array([opts.get("pack", GeneratorOptions.pack)] * len(self.rgb), dtype="<U64")

    def __len__(self) -> int:
        return len(self.rgb)

    def objects(self, i: int) -> Iterator[tuple[int, int, np.ndarray, str]]:
        """(instance id, class index, true top centre, name) of image ``i``."""
        for r in np.nonzero(self.obj_image == i)[0]:
            yield int(self.obj_id[r]), int(self.obj_class[r]), self.obj_top[r], str(self.obj_name[r])

    def class_map(self, i: int) -> np.ndarray:
        """(H, W) uint8: 0 background/robot, 1 + class index elsewhere."""
        lut = np.zeros(256, np.uint8)
        for iid, ci, _, _ in self.objects(i):
            lut[iid] = ci + 1
        return lut[self.inst[i]]


def concat_datasets(parts: list[Dataset]) -> Dataset:
    """Several loaded datasets as one (images in order; object rows re-indexed). All must share the camera
    intrinsics. ``meta`` keeps the first part's keys (format, classes, image size, pack options) with
    ``count`` the total, ``seed`` None when the parts differ, and ``parts`` each part's seed, count and cell."""
    if not parts:
        raise ValueError("no datasets to concatenate")
    if len(parts) == 1:
        return parts[0]
    K = parts[0].K
    for d in parts[1:]:
        if not np.allclose(d.K, K):
            raise ValueError("datasets with different camera intrinsics cannot be mixed")
    offsets = np.cumsum([0] + [len(d) for d in parts[:-1]])
    cat = lambda k: np.concatenate([getattr(d, k) for d in parts])  # noqa: E731
    seeds = {d.meta.get("seed") for d in parts}
    meta = dict(parts[0].meta)
    meta.update(
        count=int(sum(len(d) for d in parts)),
        seed=seeds.pop() if len(seeds) == 1 else None,
        parts=[dataset_summary(d) for d in parts],
    )
    meta.pop("shards", None)
    return Dataset(
        rgb=cat("rgb"),
        depth_m=cat("depth_m"),
        inst=cat("inst"),
        T_world_cam=cat("T_world_cam"),
        camera=cat("camera"),
        obj_image=np.concatenate([d.obj_image + off for d, off in zip(parts, offsets)]),
        obj_id=cat("obj_id"),
        obj_class=cat("obj_class"),
        obj_top=cat("obj_top"),
        obj_name=cat("obj_name"),
        K=K,
        meta=meta,
        pack=cat("pack"),
    )


def dataset_summary(ds: Dataset) -> dict:
    """Seed, count, cell and folder of a loaded dataset (what a weights record names its data by)."""
    m = ds.meta
    opts = m.get("options", {})
    out = {"seed": m.get("seed"), "count": len(ds), "cell": opts.get("cell", GeneratorOptions.cell)}
    if opts.get("p_late", 0.0):
        out["p_late"] = opts["p_late"]
    if m.get("pack_arg"):  # rendered with --pack (as given on the command line)
        out["pack"] = m["pack_arg"]
    if m.get("folder"):
        out["folder"] = m["folder"]
    return out


def load_datasets(folders: list[Path], limit: int | None = None) -> Dataset:
    """Several dataset folders, concatenated in memory (``limit``: at most this many images from each)."""
    return concat_datasets([load_dataset(f, limit) for f in folders])


def load_dataset(folder: Path, limit: int | None = None) -> Dataset:
    folder = Path(folder)
    meta = json.loads((folder / "meta.json").read_text())
    parts: dict[str, list] = {k: [] for k in ("rgb", "depth", "inst", "T_world_cam", "camera", "obj_image", "obj_id", "obj_class", "obj_top", "obj_name", "pack")}
    default_pack = meta.get("options", {}).get("pack", GeneratorOptions.pack)
    n = 0
    for sh in meta["shards"]:
        if limit is not None and n >= limit:
            break
        z = np.load(folder / sh["file"])
        take = sh["count"] if limit is None else min(sh["count"], limit - n)
        for k in ("rgb", "depth", "inst", "T_world_cam", "camera"):
            parts[k].append(z[k][:take])
        parts["pack"].append(z["pack"][:take].astype("<U64") if "pack" in z.files else np.array([default_pack] * take, dtype="<U64"))
        keep = z["obj_image"] < take
        parts["obj_image"].append(z["obj_image"][keep] + n)
        for k in ("obj_id", "obj_class", "obj_top", "obj_name"):
            parts[k].append(z[k][keep])
        n += take
    cat = {k: np.concatenate(v) for k, v in parts.items()}
    meta = dict(meta, folder=str(folder))
    return Dataset(
        rgb=cat["rgb"],
        depth_m=cat["depth"].astype(np.float32) * float(meta["depth_scale_m"]),
        inst=cat["inst"],
        T_world_cam=cat["T_world_cam"],
        camera=cat["camera"],
        obj_image=cat["obj_image"],
        obj_id=cat["obj_id"],
        obj_class=cat["obj_class"],
        obj_top=cat["obj_top"],
        obj_name=cat["obj_name"],
        K=np.array(meta["K"]),
        meta=meta,
        pack=cat["pack"],
    )
