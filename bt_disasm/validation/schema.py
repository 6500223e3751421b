"""What a cell file and a pack file may say: every key, its type and its range, checked on the positioned data.

Why a schema of its own instead of the loaders' checks: the loaders (:mod:`bt_disasm.config`) check types as
they build, one error at a time, and ignore keys they do not know, so a misspelt ``safety_distance`` silently
became the default. Here every key is known (a near miss gets a did-you-mean), a bool is not a number, sizes and
distances are finite and positive, and all problems of a file are reported at once, each at its line.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

from ..treefile.diagnostics import did_you_mean
from .source import Path_, Source

CELL_KEYS = ("name", "robots", "bins", "camera", "table_size", "physics_hz", "tick_hz", "velocity_scaling",
             "acceleration_scaling", "acceleration_rad_s2", "safety_distance_m", "perception", "perception_weights", "planner",
             "approach_height_m", "lift_height_m", "drop_clearance_m", "coordination", "faults")
ROBOT_KEYS = ("name", "base_xyz", "base_yaw_deg", "home_q", "color", "park_q")
BIN_KEYS = ("name", "class", "robot", "center", "size")
CAMERA_KEYS = ("width", "height", "fov_v_deg", "near", "far")
PACK_KEYS = ("name", "generator", "origin", "yaw_deg", "classes", "tray", "zones", "objects")
TRAY_KEYS = ("outer", "wall", "floor")
ZONE_KEYS = ("center", "size")
OBJECT_KEYS = ("name", "class", "shape", "size", "xyz", "yaw_deg", "mass", "color", "holds", "covers")
PERCEPTIONS = ("oracle", "learned")
MAX_CAMERA_PX = 4096  # a camera image is width x height x 4 floats per pixel and robot: more is a typo
JOINT_LIMIT_RAD = 2 * math.pi  # the UR10's joints turn +-360 degrees


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _kind(v: Any) -> str:
    if isinstance(v, bool):
        return f"a boolean ({str(v).lower()})"
    if v is None:
        return "nothing (null)"
    if isinstance(v, str):
        return f"the text {v!r}"
    if isinstance(v, dict):
        return "a mapping"
    if isinstance(v, list):
        return f"a list of {len(v)}"
    return repr(v)


class Checker:
    """Typed checks on one :class:`Source`; each failed check adds an error at the value's position."""

    def __init__(self, src: Source) -> None:
        self.src = src

    def error(self, path: Path_, message: str, hint: str = "", key: bool = False) -> None:
        self.src.error(path, message, hint, key)

    @staticmethod
    def field(path: Path_) -> str:
        out = ""
        for p in path:
            out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
        return out or "the file"

    def mapping(self, path: Path_, value: Any, known: Iterable[str], required: Iterable[str] = (),
                what: str = "") -> dict | None:
        """``value`` as a mapping with only ``known`` keys and every ``required`` one."""
        known = tuple(known)
        if not isinstance(value, dict):
            self.error(path, f"{what or self.field(path)} should be a mapping, got {_kind(value)}",
                       f"keys: {', '.join(known)}")
            return None
        for k in value:
            if k not in known:
                hint = did_you_mean(str(k), known) or f"known keys: {', '.join(known)}"
                self.error((*path, k), f"unknown key '{k}' in {what or self.field(path)}", hint, key=True)
        for k in required:
            if k not in value:
                self.error(path, f"{what or self.field(path)} is missing the required key '{k}'")
        return value

    def number(self, path: Path_, value: Any, *, gt: float | None = None, ge: float | None = None,
               le: float | None = None, lt: float | None = None, unit: str = "", integer: bool = False,
               hint: str = "") -> float | None:
        """A finite number (an int where ``integer``) within the bounds; None (and an error) otherwise."""
        name = self.field(path)
        if integer and not (isinstance(value, int) and not isinstance(value, bool)):
            self.error(path, f"{name} should be a whole number, got {_kind(value)}", hint)
            return None
        if not _is_number(value):
            self.error(path, f"{name} should be a number, got {_kind(value)}",
                       hint or ("write a number, e.g. 1.0" if isinstance(value, bool) else ""))
            return None
        if not math.isfinite(value):
            self.error(path, f"{name} should be a finite number, got {value}", hint)
            return None
        u = f" {unit}" if unit else ""
        bounds = [(gt, lambda x, b: x > b, "> {}"), (ge, lambda x, b: x >= b, ">= {}"),
                  (lt, lambda x, b: x < b, "< {}"), (le, lambda x, b: x <= b, "<= {}")]
        want = [text.format(b) + u for b, _, text in bounds if b is not None]
        for b, ok, _ in bounds:
            if b is not None and not ok(value, b):
                self.error(path, f"{name} should be {' and '.join(want)}, got {value}{u}", hint)
                return None
        return float(value)

    def string(self, path: Path_, value: Any, choices: Iterable[str] | None = None, hint: str = "") -> str | None:
        name = self.field(path)
        if not isinstance(value, str) or not value:
            self.error(path, f"{name} should be a non-empty text, got {_kind(value)}", hint)
            return None
        if choices is not None:
            choices = tuple(choices)
            if value not in choices:
                self.error(path, f"{name} '{value}' is not one of: {', '.join(choices)}",
                           did_you_mean(value, choices) or hint)
                return None
        return value

    def vector(self, path: Path_, value: Any, n: int, what: str = "numbers", **bounds: Any) -> tuple[float, ...] | None:
        name = self.field(path)
        if not isinstance(value, list) or len(value) != n:
            self.error(path, f"{name} should be a list of {n} {what}, got {_kind(value)}")
            return None
        out = [self.number((*path, i), x, **bounds) for i, x in enumerate(value)]
        return None if any(x is None for x in out) else tuple(out)  # type: ignore[arg-type]

    def names(self, path: Path_, value: Any, allow_star: bool = False) -> list[str]:
        if not isinstance(value, list):
            self.error(path, f"{self.field(path)} should be a list of object names, got {_kind(value)}")
            return []
        out = []
        for i, x in enumerate(value):
            if isinstance(x, str) and x:
                out.append(x)
            else:
                self.error((*path, i), f"{self.field((*path, i))} should be an object name"
                           + (" or '*'" if allow_star else "") + f", got {_kind(x)}")
        return out


# ---------------------------------------------------------------------------------------------- cell


def check_cell(src: Source) -> None:
    """Every key, type and range of a cell file (its geometry is :mod:`.geometry`'s)."""
    c = Checker(src)
    top = c.mapping((), src.data, CELL_KEYS, ("robots", "bins"), what="a cell file")
    if top is None:
        return
    if "name" in top:
        c.string(("name",), top["name"])
    robot_names: list[str] = []
    robots = top.get("robots")
    if "robots" in top and (not isinstance(robots, list) or not robots):
        c.error(("robots",), f"robots should be a list of at least one robot, got {_kind(robots)}")
        robots = []
    from ..treefile.yaml_reader import check_robot_names

    for i, rd in enumerate(robots or []):
        p = ("robots", i)
        r = c.mapping(p, rd, ROBOT_KEYS, ("name", "base_xyz"))
        if r is None:
            continue
        if "name" in r and c.string((*p, "name"), r["name"]):
            for problem in check_robot_names([r["name"]]):
                c.error((*p, "name"), problem)
            if r["name"] in robot_names:
                c.error((*p, "name"), f"robot name '{r['name']}' is given twice", "robot names must be unique")
            robot_names.append(r["name"])
        if "base_xyz" in r:
            c.vector((*p, "base_xyz"), r["base_xyz"], 3)
        if "base_yaw_deg" in r:
            c.number((*p, "base_yaw_deg"), r["base_yaw_deg"], ge=-360, le=360, unit="deg")
        for q in ("home_q", "park_q"):
            if q in r:
                c.vector((*p, q), r[q], 6, "joint angles (rad)", ge=-JOINT_LIMIT_RAD, le=JOINT_LIMIT_RAD)
        if "color" in r:
            c.vector((*p, "color"), r["color"], 3, "whole numbers 0-255", integer=True, ge=0, le=255)
    bins = top.get("bins")
    if "bins" in top and not isinstance(bins, list):
        c.error(("bins",), f"bins should be a list, got {_kind(bins)}")
        bins = []
    bin_names: set[str] = set()
    for i, bd in enumerate(bins or []):
        p = ("bins", i)
        b = c.mapping(p, bd, BIN_KEYS, ("name", "class", "center", "size"))
        if b is None:
            continue
        if "name" in b and c.string((*p, "name"), b["name"]):
            if b["name"] in bin_names:
                c.error((*p, "name"), f"bin name '{b['name']}' is given twice", "bin names must be unique")
            bin_names.add(b["name"])
        if "class" in b:
            c.string((*p, "class"), b["class"])
        if "robot" in b and robot_names:
            # one robot's, or several robots' (a list): a bin between two arms that both use it
            who = b["robot"]
            if isinstance(who, list):
                if not who:
                    c.error((*p, "robot"), f"{c.field((*p, 'robot'))} is an empty list",
                            "name the robots that use this bin, or leave robot out: every robot's")
                for k, name in enumerate(who):
                    c.string((*p, "robot", k), name, robot_names, hint=f"robots: {', '.join(robot_names)}")
            else:
                c.string((*p, "robot"), who, robot_names, hint=f"robots: {', '.join(robot_names)}")
        if "center" in b:
            c.vector((*p, "center"), b["center"], 2)
        if "size" in b:
            c.vector((*p, "size"), b["size"], 3, "sizes (inner x, y and wall height, m)", gt=0, unit="m")
    if "camera" in top:
        cam = c.mapping(("camera",), top["camera"], CAMERA_KEYS)
        if cam is not None:
            for k in ("width", "height"):
                if k in cam:
                    c.number(("camera", k), cam[k], integer=True, gt=0, le=MAX_CAMERA_PX, unit="px")
            if "fov_v_deg" in cam:
                c.number(("camera", "fov_v_deg"), cam["fov_v_deg"], gt=0, lt=180, unit="deg")
            near = c.number(("camera", "near"), cam["near"], gt=0, unit="m") if "near" in cam else 0.05
            far = c.number(("camera", "far"), cam["far"], gt=0, unit="m") if "far" in cam else 4.0
            if near is not None and far is not None and near >= far:
                c.error(("camera", "far" if "far" in cam else "near"), f"camera.near ({near} m) should be less than camera.far ({far} m)")
    if "table_size" in top:
        c.vector(("table_size",), top["table_size"], 3, "sizes (m)", gt=0, unit="m")
    for k in ("physics_hz", "tick_hz"):
        if k in top:
            c.number((k,), top[k], gt=0, le=10000, unit="Hz")
    if "physics_hz" in top and "tick_hz" in top and _is_number(top["physics_hz"]) and _is_number(top["tick_hz"]):
        if top["tick_hz"] > top["physics_hz"]:
            c.error(("tick_hz",), f"tick_hz ({top['tick_hz']}) should not exceed physics_hz ({top['physics_hz']})",
                    "the tree ticks between physics steps")
    for k in ("velocity_scaling", "acceleration_scaling"):
        if k in top:
            c.number((k,), top[k], gt=0, le=1, hint="a fraction of the UR10's limits, in (0, 1]")
    for k in ("acceleration_rad_s2",):
        if k in top:
            c.number((k,), top[k], gt=0, unit="rad/s^2")
    for k in ("safety_distance_m", "approach_height_m", "lift_height_m", "drop_clearance_m"):
        if k in top:
            c.number((k,), top[k], gt=0, le=2, unit="m")
    if "perception" in top:
        c.string(("perception",), top["perception"], PERCEPTIONS)
    if "perception_weights" in top:
        c.string(("perception_weights",), top["perception_weights"], hint="a weights file written by bt-disasm perception train")
    if "planner" in top:
        from ..planning.ompl_planner import available_planners

        c.string(("planner",), top["planner"], available_planners())
    if "coordination" in top:
        _check_coordination(c, top["coordination"])
    if "faults" in top:
        _check_faults(c, top["faults"], robot_names)


def _check_faults(c: Checker, block: Any, robot_names: list[str]) -> None:
    """A cell's ``faults:`` block: known fault names, probabilities in [0, 1], robots the cell has."""
    from ..faults.spec import FaultSpec, FaultSpecError

    fa = c.mapping(("faults",), block, FaultSpec.KEYS)
    if fa is None:
        return
    for k, v in fa.items():
        if k not in FaultSpec.KEYS:
            continue
        try:
            spec = FaultSpec.from_mapping({k: v})
        except FaultSpecError as e:
            c.error(("faults", k), str(e))
            continue
        for d in spec.robot_down:
            if robot_names and d.robot not in robot_names:
                c.error(("faults", k), f"robot_down names '{d.robot}', which is not a robot of this cell",
                        did_you_mean(d.robot, robot_names) or f"robots: {', '.join(robot_names)}")


def _check_coordination(c: Checker, block: Any) -> None:
    from ..coordination.params import CoordinationParams

    co = c.mapping(("coordination",), block, CoordinationParams.names())
    if co is None:
        return
    ok = True
    for k, v in co.items():
        if k in CoordinationParams.names():
            ok &= c.number(("coordination", k), v, ge=0) is not None
    known = {k: v for k, v in co.items() if k in CoordinationParams.names()}
    if ok:
        try:
            CoordinationParams.from_mapping(known)
        except (TypeError, ValueError) as e:
            name = str(e).split(" ", 1)[0].removeprefix("coordination.")
            c.error(("coordination", name) if name in co else ("coordination",), str(e))


# ---------------------------------------------------------------------------------------------- pack


def check_pack(src: Source) -> None:
    """Every key, type and range of a pack file, and that covers/holds name objects of the pack."""
    c = Checker(src)
    top = c.mapping((), src.data, PACK_KEYS, ("tray", "objects"), what="a pack file")
    if top is None:
        return
    if "name" in top:
        c.string(("name",), top["name"])
    if "generator" in top:
        c.mapping(("generator",), top["generator"], ("seed", "version"))
    if "origin" in top:
        c.vector(("origin",), top["origin"], 3)
    if "yaw_deg" in top:
        c.number(("yaw_deg",), top["yaw_deg"], ge=-360, le=360, unit="deg")
    classes: list[str] | None = None
    if "classes" in top:
        cl = top["classes"]
        if not isinstance(cl, list) or not cl or not all(isinstance(x, str) and x for x in cl):
            c.error(("classes",), f"classes should be a list of class names, got {_kind(cl)}")
        else:
            classes = cl
            for i, x in enumerate(cl):
                if cl.index(x) != i:
                    c.error(("classes", i), f"class '{x}' is listed twice")
    else:
        from ..config import DEFAULT_CLASSES

        classes = list(DEFAULT_CLASSES)
    if "tray" in top:
        tr = c.mapping(("tray",), top["tray"], TRAY_KEYS, ("outer",))
        if tr is not None:
            outer = c.vector(("tray", "outer"), tr["outer"], 3, "sizes (m)", gt=0, unit="m") if "outer" in tr else None
            wall = c.number(("tray", "wall"), tr["wall"], gt=0, unit="m") if "wall" in tr else 0.01
            floor = c.number(("tray", "floor"), tr["floor"], gt=0, unit="m") if "floor" in tr else 0.01
            if outer and wall is not None and 2 * wall >= min(outer[:2]):
                c.error(("tray", "wall"), f"tray.wall ({wall} m) leaves no inside in a {outer[0]} x {outer[1]} m tray")
            if outer and floor is not None and floor >= outer[2]:
                c.error(("tray", "floor"), f"tray.floor ({floor} m) is not below the tray's top ({outer[2]} m)")
    if "zones" in top:
        zs = top["zones"]
        if zs is not None and not isinstance(zs, dict):
            c.error(("zones",), f"zones should be a mapping of zone name -> {{center, size}}, got {_kind(zs)}")
        for zname, zd in (zs or {}).items() if isinstance(zs, dict) else ():
            p = ("zones", zname)
            z = c.mapping(p, zd, ZONE_KEYS, ZONE_KEYS, what=f"zone '{zname}'")
            if z is None:
                continue
            if "center" in z:
                c.vector((*p, "center"), z["center"], 3)
            if "size" in z:
                c.vector((*p, "size"), z["size"], 3, "sizes (m)", gt=0, unit="m")
    objs = top.get("objects")
    if "objects" in top and (not isinstance(objs, list) or not objs):
        c.error(("objects",), f"objects should be a list of at least one object, got {_kind(objs)}")
        objs = []
    names: dict[str, int] = {}
    refs: list[tuple[Path_, str, str]] = []
    for i, od in enumerate(objs or []):
        p = ("objects", i)
        o = c.mapping(p, od, OBJECT_KEYS, ("name", "class", "size", "xyz"), what=f"objects[{i}]")
        if o is None:
            continue
        if "name" in o and c.string((*p, "name"), o["name"]):
            if o["name"] in names:
                c.error((*p, "name"), f"object name '{o['name']}' is given twice",
                        f"first at objects[{names[o['name']]}]")
            else:
                names[o["name"]] = i
        if "class" in o and classes is not None:
            c.string((*p, "class"), o["class"], classes, hint=f"the pack's classes: {', '.join(classes)}")
        shape = o.get("shape", "box")
        if "shape" in o:
            shape = c.string((*p, "shape"), o["shape"], ("box", "cylinder"))
        if "size" in o and shape is not None:
            if shape == "box":
                c.vector((*p, "size"), o["size"], 3, "sizes (full extents x, y, z, m)", gt=0, le=5, unit="m")
            else:
                c.vector((*p, "size"), o["size"], 2, "sizes (radius, height, m)", gt=0, le=5, unit="m")
        if "xyz" in o:
            c.vector((*p, "xyz"), o["xyz"], 3)
        if "yaw_deg" in o:
            c.number((*p, "yaw_deg"), o["yaw_deg"], ge=-360, le=360, unit="deg")
        if "mass" in o:
            c.number((*p, "mass"), o["mass"], gt=0, le=100, unit="kg")
        if "color" in o:
            c.vector((*p, "color"), o["color"], 4, "numbers 0-1 (RGBA)", ge=0, le=1)
        for rel in ("holds", "covers"):
            if rel in o:
                for j, ref in enumerate(c.names((*p, rel), o[rel], allow_star=rel == "covers")):
                    refs.append(((*p, rel, j), rel, ref))
    for path, rel, ref in refs:
        if rel == "covers" and ref == "*":
            continue
        owner = objs[path[1]].get("name")
        if ref == owner:
            c.error(path, f"object '{owner}' {rel} itself")
        elif ref not in names:
            c.error(path, f"object '{owner}' {rel} '{ref}', which is not an object of the pack",
                    did_you_mean(ref, names) or "")
