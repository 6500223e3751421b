"""Geometry checks of a cell, a pack and the two together, shared by the validator and the pack generator.

Why shared: the generator draws packs until one passes ``packgen.check_pack``; a user's pack file must pass the
same rules (and a few more, :func:`placement_problems`), and a generated pack must pass the validator. Each
:class:`Problem` names the file (cell or pack) and the path of the field it is about, so the validator can
print it at that field's line.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..planning.parking import dist_to_polygon
from ..planning.pick import BIN_MARGIN_M, diagonal_turn

if TYPE_CHECKING:
    from ..config import CellConfig, PackConfig

BASE_RADIUS_M = 0.12  # a UR10 base with its cable outlet, plus a little
BIN_CLEARANCE_M = 0.01  # floor between the tray and a bin's outer walls (1 cm thick)
BIN_WALL_M = 0.01  # a bin's walls stand outside its inner size
BIN_OVERHANG_M = 0.05  # an object may be this much longer than its bin inside (it rests on the walls, centred)
REST_TOLERANCE_M = 0.005  # an object's bottom this far above what is under it still rests on it
TOUCH_M = 2e-4  # sizes and positions are written to 0.1 mm: things that touch may seem to overlap by that much
UR10_REACH_M = 1.3


@dataclass(frozen=True)
class Problem:
    """One geometric problem: ``file`` is "cell" or "pack", ``where`` the path of the field it is about."""

    file: str
    where: tuple
    message: str
    hint: str = ""


# ------------------------------------------------------------------------------------------------ shapes


def rect(cx: float, cy: float, sx: float, sy: float, yaw: float) -> np.ndarray:
    """The corners of an sx x sy rectangle centred at (cx, cy), turned by yaw."""
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy = sx / 2, sy / 2
    return np.array([(x * c - y * s + cx, x * s + y * c + cy) for x, y in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))])


def overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Do two convex polygons overlap (separating axis test)? In plain floats: the pack generator asks it some
    ten thousand times a pack, and numpy's per-call cost on four corners was most of a pack's drawing time."""
    pa, pb = a.tolist(), b.tolist()
    for poly in (pa, pb):
        n = len(poly)
        for i in range(n):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % n]
            ax, ay = y0 - y1, x1 - x0  # the edge's normal
            da = [x * ax + y * ay for x, y in pa]
            db = [x * ax + y * ay for x, y in pb]
            if max(da) <= min(db) or max(db) <= min(da):
                return False
    return True


def inside(poly: np.ndarray, half_x: float, half_y: float) -> bool:
    return all(abs(x) <= half_x and abs(y) <= half_y for x, y in poly.tolist())


def bin_rect(b, margin: float = 0.0) -> np.ndarray:
    """A bin's outer walls (plus ``margin`` all round) in world x, y."""
    return rect(b.center[0], b.center[1], b.size[0] + 2 * BIN_WALL_M + 2 * margin, b.size[1] + 2 * BIN_WALL_M + 2 * margin, 0.0)


def base_rect(rb) -> np.ndarray:
    return rect(rb.base_xyz[0], rb.base_xyz[1], 2 * BASE_RADIUS_M, 2 * BASE_RADIUS_M, 0.0)


def footprints(pack: PackConfig) -> dict[str, np.ndarray]:
    """Each object's footprint in the pack frame."""
    return {o.name: rect(o.xyz[0], o.xyz[1], *o.footprint, o.yaw) for o in pack.objects}


def resting_on(pack: PackConfig, tol_m: float = 0.002) -> dict[str, list[str]]:
    """Object -> the objects it rests on (under its footprint, their top at its bottom): stacks, which the
    pack file does not declare as covers."""
    feet = footprints(pack)
    out: dict[str, list[str]] = {}
    for o in pack.objects:
        bottom = o.xyz[2] - o.half_height
        out[o.name] = [x.name for x in pack.objects if x.name != o.name and abs(x.xyz[2] + x.half_height - bottom) <= tol_m
                       and overlap(feet[o.name], feet[x.name])]
    return out


# ------------------------------------------------------------------------------------------------ cell alone


def cell_problems(cell: CellConfig) -> list[Problem]:
    """Bases apart, bins apart and off the bases, everything on the table."""
    out: list[Problem] = []
    robots, bins = list(cell.robots), list(cell.bins)
    tx, ty = cell.table_size[0] / 2, cell.table_size[1] / 2
    for j, b in enumerate(robots):
        for a in robots[:j]:
            d = math.dist(a.base_xyz[:2], b.base_xyz[:2])
            if d < 2 * BASE_RADIUS_M:
                out.append(Problem("cell", ("robots", j, "base_xyz"),
                                   f"the base of {b.name} is {d:.2f} m from the base of {a.name}: they overlap",
                                   f"UR10 bases need {2 * BASE_RADIUS_M:.2f} m between their centres"))
        if abs(b.base_xyz[0]) > tx or abs(b.base_xyz[1]) > ty:
            out.append(Problem("cell", ("robots", j, "base_xyz"), f"the base of {b.name} is not on the table",
                               f"the table is {cell.table_size[0]} x {cell.table_size[1]} m, centred at 0, 0 (table_size)"))
    for j, b in enumerate(bins):
        for a in bins[:j]:
            # walls may touch or be shared; a wall standing in another bin's inside may not
            inner_a, inner_b = bin_rect(a, -BIN_WALL_M - TOUCH_M), bin_rect(b, -BIN_WALL_M - TOUCH_M)
            if overlap(bin_rect(a), inner_b) or overlap(inner_a, bin_rect(b)):
                out.append(Problem("cell", ("bins", j, "center"), f"bin {b.name} overlaps bin {a.name}",
                                   f"bins have {BIN_WALL_M * 100:.0f} cm walls outside their inner size"))
        for rb in robots:
            if overlap(bin_rect(b), base_rect(rb)):
                out.append(Problem("cell", ("bins", j, "center"), f"bin {b.name} stands on the base of {rb.name}"))
        if abs(b.center[0]) > tx or abs(b.center[1]) > ty:
            out.append(Problem("cell", ("bins", j, "center"), f"bin {b.name} is not on the table",
                               f"the table is {cell.table_size[0]} x {cell.table_size[1]} m, centred at 0, 0 (table_size)"))
    return out


# ------------------------------------------------------------------------------------------------ pack alone


def must_go_before(pack: PackConfig) -> dict[str, list[str]]:
    """Object -> the objects that must go before it (what covers or holds it)."""
    specs = {o.name: o for o in pack.objects}
    before: dict[str, list[str]] = {n: [] for n in specs}
    for o in pack.objects:
        for c in o.covers:
            for n in specs if c == "*" else [c]:
                if n != o.name and n in before:
                    before[n].append(o.name)
        for held in o.holds:
            if held in before:
                before[held].append(o.name)
    return before


def order_cycle(pack: PackConfig) -> list[str] | None:
    """A cycle of "must go before" (covers and holds), as object names, or None."""
    specs = {o.name: o for o in pack.objects}
    before = must_go_before(pack)
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in before[n]:
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        state[n] = 2
        stack.pop()
        return None

    for n in specs:
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def pack_problems(pack: PackConfig) -> list[Problem]:
    """The generator's pack rules: covers/holds acyclic, nothing but the cover outside the inner walls, no two
    objects of one level overlapping."""
    out: list[Problem] = []
    index = {o.name: i for i, o in enumerate(pack.objects)}
    cycle = order_cycle(pack)
    if cycle:
        first = pack.objects[index[cycle[1]]]
        rel = "holds" if cycle[0] in first.holds else "covers"
        out.append(Problem("pack", ("objects", index[cycle[1]], rel),
                           f"covers/holds form a cycle: {' -> '.join(reversed(cycle))} (each must go before the next)",
                           "an object cannot, through what it covers or holds, have to go before itself"))
    hx, hy = pack.tray.outer[0] / 2 - pack.tray.wall, pack.tray.outer[1] / 2 - pack.tray.wall
    polys = footprints(pack)
    for i, o in enumerate(pack.objects):
        if o.object_class != "battery_top" and not inside(polys[o.name], hx, hy):
            out.append(Problem("pack", ("objects", i, "xyz"), f"{o.name} is not inside the tray",
                               f"the tray's inside is {2 * hx:.3f} x {2 * hy:.3f} m about the pack origin"))
    for i, a in enumerate(pack.objects):
        for j in range(i + 1, len(pack.objects)):
            b = pack.objects[j]
            za = (a.xyz[2] - a.half_height, a.xyz[2] + a.half_height)
            zb = (b.xyz[2] - b.half_height, b.xyz[2] + b.half_height)
            if za[0] < zb[1] - TOUCH_M and zb[0] < za[1] - TOUCH_M and overlap(polys[a.name], polys[b.name]):
                out.append(Problem("pack", ("objects", j, "xyz"), f"{a.name} and {b.name} overlap"))
    return out


def placement_problems(pack: PackConfig) -> list[Problem]:
    """What the generator never draws but a file may say: an object below the floor, floating, or (the cover)
    wider than the tray."""
    out: list[Problem] = []
    polys = footprints(pack)
    floor, top = pack.tray.floor, pack.tray.outer[2]
    hx, hy = pack.tray.outer[0] / 2, pack.tray.outer[1] / 2
    ix, iy = hx - pack.tray.wall, hy - pack.tray.wall
    for i, o in enumerate(pack.objects):
        bottom = o.xyz[2] - o.half_height
        where = ("objects", i, "xyz")
        if bottom < floor - TOUCH_M:
            out.append(Problem("pack", where, f"{o.name} reaches below the tray floor: its bottom is at "
                               f"z = {bottom:.4f} m, the floor's top at {floor:.4f} m",
                               "xyz is the object's centre: z = floor + half its height stands it on the floor"))
            continue
        if o.object_class == "battery_top" and not inside(polys[o.name], hx + TOUCH_M, hy + TOUCH_M):  # (the
            # others must be inside the walls: pack_problems)
            out.append(Problem("pack", where, f"{o.name} is not inside the tray's footprint",
                               f"the tray is {2 * hx:.3f} x {2 * hy:.3f} m about the pack origin"))
            continue
        supports = [floor]
        if not inside(polys[o.name], ix, iy):
            supports.append(top)  # it reaches over the walls: it may rest on them
        for other in pack.objects:
            if other is not o and overlap(polys[o.name], polys[other.name]):
                supports.append(other.xyz[2] + other.half_height)
        under = max((s for s in supports if s <= bottom + REST_TOLERANCE_M), default=floor)
        if bottom - under > REST_TOLERANCE_M:
            out.append(Problem("pack", where, f"{o.name} floats: its bottom (z = {bottom:.4f} m) is "
                               f"{(bottom - under) * 1000:.0f} mm above what is under it (z = {under:.4f} m)",
                               "objects fall when the simulation starts; set z to rest it on the floor or an object"))
    return out


# ------------------------------------------------------------------------------------------------ cell and pack


def cell_pack_problems(cell: CellConfig, pack: PackConfig, fraction: float = 0.85) -> list[Problem]:
    """The tray clear of the cell's bins and bases; every object within ``fraction`` of the reach of a robot with
    a bin for its class; every object fits its class's bins; the cup has room to take every object."""
    from ..config import SHOULDER_Z_M, reach_report

    out: list[Problem] = []
    tray = np.array(pack.tray_corners())
    for i, b in enumerate(cell.bins):
        if overlap(tray, bin_rect(b, BIN_CLEARANCE_M)):
            out.append(Problem("cell", ("bins", i, "center"), f"the tray overlaps {cell.name}'s bin {b.name}",
                               f"the tray of pack {pack.name} covers x {_span(tray[:, 0])}, y {_span(tray[:, 1])} m"))
    for i, rb in enumerate(cell.robots):
        if overlap(tray, base_rect(rb)):
            out.append(Problem("cell", ("robots", i, "base_xyz"), f"the tray overlaps {cell.name}'s base of {rb.name}",
                               f"the tray of pack {pack.name} covers x {_span(tray[:, 0])}, y {_span(tray[:, 1])} m"))
    reach = reach_report(cell, pack, fraction)
    limit = fraction * UR10_REACH_M
    bins_of = {c: [r for b in cell.bins if b.object_class == c for r in b.robots] for c in pack.classes}
    no_bin: set[str] = set()
    for i, o in enumerate(pack.objects):
        if any(cell.has_bin(r, o.object_class) for r in reach[o.name]):
            pass
        elif not bins_of.get(o.object_class):
            if o.object_class not in no_bin:
                no_bin.add(o.object_class)
                out.append(Problem("pack", ("objects", i, "class"),
                                   f"in {cell.name} no robot has a bin for class '{o.object_class}' ({_members(pack, o.object_class)})",
                                   f"the cell's bins hold: {', '.join(sorted({b.object_class for b in cell.bins}))}"))
        elif not reach[o.name]:
            x, y, z = pack.world_xyz(o)
            dists = {rb.name: math.dist((x, y, z + o.half_height), (*rb.base_xyz[:2], rb.base_xyz[2] + SHOULDER_Z_M))
                     for rb in cell.robots}
            near = min(dists, key=dists.__getitem__)
            out.append(Problem("pack", ("objects", i, "xyz"),
                               f"in {cell.name} no robot reaches {o.name}: its top is {dists[near]:.2f} m from the "
                               f"nearest shoulder ({near}), over {fraction:.0%} of the UR10's {UR10_REACH_M} m "
                               f"({limit:.3f} m)", "move it (or the pack's origin) towards the robots"))
        else:
            out.append(Problem("pack", ("objects", i, "class"),
                               f"in {cell.name} no robot with a bin for {o.object_class} reaches {o.name}",
                               f"it is reached by {', '.join(reach[o.name])}; the {o.object_class} bins belong to "
                               f"{', '.join(sorted(set(bins_of[o.object_class])))}"))
        fx, fy = sorted(o.footprint, reverse=True)
        for b in cell.bins:
            bx, by = sorted(b.size[:2], reverse=True)
            if (b.object_class == o.object_class and (fx > bx + BIN_OVERHANG_M or fy > by + BIN_OVERHANG_M)
                    and diagonal_turn(fx, fy, bx, by) is None):
                out.append(Problem("pack", ("objects", i, "size"),
                                   f"{o.name} ({fx:.2f} x {fy:.2f} m) does not fit {cell.name}'s bin {b.name}",
                                   f"the bin is {bx:.2f} x {by:.2f} m inside; an object may overhang it by "
                                   f"{BIN_OVERHANG_M * 100:.0f} cm, or lie along its diagonal "
                                   f"({math.hypot(bx, by):.2f} m) with {BIN_MARGIN_M * 100:.0f} cm to the walls"))
    from ..planning.scene import CLEARANCE_M
    from ..sim.urdf import CUP_RADIUS

    return out + cup_room_problems(pack, cell.coordination.hover_m, CUP_RADIUS, CLEARANCE_M)


def cup_room_problems(pack: PackConfig, hover_m: float, cup_radius_m: float, clearance_m: float) -> list[Problem]:
    """Objects the suction cup can never come down on: something that stands higher than the object's top lies
    within the cup's radius (plus the planning clearance) of its grasp point, in every order the covers and
    holds allow. The cup stops ``hover_m`` above the top face and passes over what lies lower (planning.pick).
    Why a search over orders: a taller neighbour that can go first is no problem; removing objects only makes
    room, so taking any object that can be taken, until none can, finds an order if there is one."""
    if order_cycle(pack):
        return []  # reported on its own
    polys = footprints(pack)
    tops = {o.name: o.xyz[2] + o.half_height for o in pack.objects}
    before = must_go_before(pack)
    reach = cup_radius_m + clearance_m
    taller: dict[str, set[str]] = {}
    for o in pack.objects:
        g = np.array(o.xyz[:2], dtype=float)
        taller[o.name] = {q.name for q in pack.objects if q is not o and tops[q.name] > tops[o.name] + hover_m / 2
                          and dist_to_polygon(g, polys[q.name]) < reach}
    left = {o.name for o in pack.objects}
    while True:
        free = [n for n in left if not (set(before[n]) & left) and not (taller[n] & left)]
        if not free:
            break
        left -= set(free)
    index = {o.name: i for i, o in enumerate(pack.objects)}
    out = []
    for n in sorted(left, key=index.__getitem__):
        if taller[n] & left and not (set(before[n]) & left - taller[n]):
            them = sorted(taller[n] & left, key=index.__getitem__)
            out.append(Problem("pack", ("objects", index[n], "xyz"),
                               f"the suction cup has no room to take {n}: {', '.join(them)} "
                               f"stand{'s' if len(them) == 1 else ''} higher within {reach * 1000:.0f} mm of its grasp point "
                               f"(the top face's centre) and cannot go first",
                               f"the cup is {cup_radius_m * 2000:.0f} mm across; move {n} or its neighbours apart"))
    return out


def _span(values: Iterable[float]) -> str:
    v = list(values)
    return f"{min(v):.2f} to {max(v):.2f}"


HOME_CLEARANCE_M = 0.02
# the cell's arms at home -> (client, [(robot, body, camera link)])
_ARM_CLIENTS: dict[tuple, tuple[int, list[tuple[str, int, int]]]] = {}


def _arms_at_home(cell: CellConfig) -> tuple[int, list[tuple[str, int, int]]]:
    """A PyBullet client with the cell's arms at home, kept per arm layout."""
    import pybullet as p

    from ..sim.world import load_arm

    key = tuple((rb.name, rb.base_xyz, rb.base_yaw, rb.home_q) for rb in cell.robots)
    if key not in _ARM_CLIENTS:
        c = p.connect(p.DIRECT)
        bodies = []
        for rb in cell.robots:
            body, links = load_arm(c, rb.base_xyz, rb.base_yaw)
            for j, v in enumerate(rb.home_q):
                p.resetJointState(body, j, float(v), physicsClientId=c)
            bodies.append((rb.name, body, links["camera_link"]))
        _ARM_CLIENTS[key] = (c, bodies)
    return _ARM_CLIENTS[key]


def _members(pack: PackConfig, object_class: str) -> str:
    """``3 objects: Bar_1, Bar_2, Bar_3`` (the first four names, then ``...``): a class's objects in a message."""
    members = [x.name for x in pack.objects if x.object_class == object_class]
    return f"{len(members)} object{'s' if len(members) != 1 else ''}: {', '.join(members[:4])}{', ...' if len(members) > 4 else ''}"


def perception_class_problems(pack: PackConfig, perception: str) -> list[Problem]:
    """Classes of the pack that learned perception has no output for, one problem each at its first object:
    such objects are taken for another class (and put in its bin) or not seen at all. Why: a user's pack with a
    bus bar, a bin for it in the cell, and the cell's learned perception ran to SUCCESS with the bar in a cable
    bin."""
    from ..perception.classes import LEARNED_CLASSES

    if perception != "learned":
        return []
    out, seen = [], set()
    for i, o in enumerate(pack.objects):
        if o.object_class in LEARNED_CLASSES or o.object_class in seen:
            continue
        seen.add(o.object_class)
        out.append(Problem("pack", ("objects", i, "class"),
                           f"learned perception knows no class '{o.object_class}' ({_members(pack, o.object_class)}): "
                           f"it would take such objects for another class or miss them",
                           f"its network was trained on {', '.join(LEARNED_CLASSES)}; run with --perception oracle "
                           f"(or `perception: oracle` in the cell)"))
    return out


def home_clearance_problems(cell: CellConfig, pack: PackConfig) -> list[Problem]:
    """Arms resting at home must clear the tray and the cover (the shoulder's side offset reaches 0.25 m from the
    base, at tray height): checked on the arms' own collision shapes, in a PyBullet client kept per arm layout."""
    import pybullet as p

    from ..sim.world import Box, create_static_boxes, fixture_boxes

    c, bodies = _arms_at_home(cell)
    boxes = [b for b in fixture_boxes(cell, pack) if b.name.startswith("tray")]
    for o in pack.objects:
        if o.object_class == "battery_top" and o.shape == "box":
            boxes.append(Box(o.name, pack.world_xyz(o), tuple(o.size), yaw=pack.world_yaw(o)))
    tray = create_static_boxes(c, boxes)
    out = []
    for i, (name, body, _) in enumerate(bodies):
        if p.getClosestPoints(body, tray, HOME_CLEARANCE_M, physicsClientId=c):
            given = cell.source is None or ("robots", i, "home_q") in cell.source.values
            hint = ("turn its shoulder (home_q[0]) away from the pack, or move the base" if given else
                    "its home is the shipped posture turned towards the cell's origin (no home_q given): move the base "
                    "farther from the pack, or give a home_q")
            out.append(Problem("cell", ("robots", i, "home_q"),
                               f"{cell.name}'s {name} at home comes within {HOME_CLEARANCE_M * 100:.0f} cm of the tray or the cover", hint))
    p.removeBody(tray, physicsClientId=c)
    return out


PAN_STEP_DEG = 1.0  # the shoulder-pan turns tried for a hint, up to PAN_RANGE_DEG each way
PAN_RANGE_DEG = 90.0


def in_view(T_world_cam: np.ndarray, camera, points: np.ndarray) -> np.ndarray:
    """Which points project inside the image of a camera at ``T_world_cam`` (OpenCV axes; occlusion not tested)."""
    R, t = T_world_cam[:3, :3], T_world_cam[:3, 3]
    pc = (points - t) @ R
    z = pc[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = camera.fx * pc[:, 0] / z + camera.width / 2
        v = camera.fy * pc[:, 1] / z + camera.height / 2
    return (z > camera.near) & (z < camera.far) & (u >= 0) & (u < camera.width) & (v >= 0) & (v < camera.height)


def object_tops(pack: PackConfig) -> np.ndarray:
    """The centre of each object's top face, in world coordinates (N x 3), in the pack file's order."""
    return np.array([pack.world_xyz(o) for o in pack.objects]) + np.array([[0.0, 0.0, o.half_height] for o in pack.objects])


def home_views(cell: CellConfig, points: np.ndarray, pan: tuple[str, float] | None = None) -> dict[str, np.ndarray]:
    """Per robot, which of ``points`` its camera sees from home; with ``pan`` (robot, shoulder pan), only that
    robot's, its home_q[0] turned to the pan."""
    import pybullet as p

    from ..sim.kinematics import matrix_from_quat, pose_matrix

    c, bodies = _arms_at_home(cell)
    out = {}
    for rb, (name, body, cam) in zip(cell.robots, bodies):
        if pan is not None and name != pan[0]:
            continue
        if pan is not None:
            p.resetJointState(body, 0, pan[1], physicsClientId=c)
        pos, quat = p.getLinkState(body, cam, computeForwardKinematics=True, physicsClientId=c)[4:6]
        if pan is not None:
            p.resetJointState(body, 0, rb.home_q[0], physicsClientId=c)
        out[name] = in_view(pose_matrix(pos, matrix_from_quat(quat)), cell.camera, points)
    return out


def best_pan(cell: CellConfig, points: np.ndarray, robot: str, seen_now: int) -> tuple[float, int]:
    """The shoulder pan (home_q[0], radians) whose home view takes in most of ``points``, and how many (``seen_now``:
    how many the home posture sees). Why the pan only: turning the whole posture about the base keeps its shape."""
    q_home = cell.robot(robot).home_q[0]
    best = (q_home, seen_now)
    for step in range(1, int(PAN_RANGE_DEG / PAN_STEP_DEG) + 1):
        for sign in (-1, 1):
            q0 = q_home + sign * math.radians(step * PAN_STEP_DEG)
            n = int(home_views(cell, points, (robot, q0))[robot].sum())
            if n > best[1]:
                best = (q0, n)
    return best


def home_view_problems(cell: CellConfig, pack: PackConfig) -> list[Problem]:
    """Objects whose top face no robot's camera sees from home: they are found only if a look from elsewhere
    happens to take them in (two robots side by side off the pack's axis, with the shipped home posture, each saw a
    strip of the cover, and the run stalled with objects never seen). A warning, not an error: a tree may look
    from other poses. The hint names, per robot that misses some of them, the shoulder pan that sees most."""
    points = object_tops(pack)
    views = home_views(cell, points)
    seen = np.any(np.array(list(views.values())), axis=0)
    if seen.all():
        return []
    index = {r.name: i for i, r in enumerate(cell.robots)}
    unseen = [o.name for o, s in zip(pack.objects, seen) if not s]
    worst = min(views, key=lambda r: (views[r].sum(), index[r]))
    hints = []
    for name in sorted(views, key=index.__getitem__):
        if views[name].all():
            continue
        q0, n = best_pan(cell, points, name, int(views[name].sum()))
        hints.append(f"{name} sees {views[name].sum()} of the {len(points)}" + (
            f"; with home_q[0] {q0:.4f} it would see {n}" if n > views[name].sum() else ""))
    lie = "lies" if len(unseen) == 1 else "lie"
    return [Problem("cell", ("robots", index[worst], "home_q"),
                    f"{len(unseen)} of the {len(points)} objects of pack {pack.name} {lie} outside every robot's camera view "
                    f"from home ({', '.join(unseen[:4])}{', ...' if len(unseen) > 4 else ''}): "
                    f"{'it' if len(unseen) == 1 else 'they'} may never be found",
                    "; ".join(hints) + " (or turn the base towards the pack: base_yaw_deg)")]
