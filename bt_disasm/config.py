"""Cell and pack descriptions (YAML) as plain dataclasses, with errors that name the file and the field.

Why separate from the simulator: the planner, the perception code and the report all read the same figures
(robot bases, bins, camera intrinsics, object classes); none of them needs PyBullet to know them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .coordination.params import CoordinationParams
from .faults.spec import FaultSpec
from .resources import resolve_named

# The paper's class priority (section 3.2.2): cover, screws, cables, plates, modules, leaf cells.
DEFAULT_CLASSES = ("battery_top", "screw", "cable", "plate", "battery_module", "leaf_cell")
UR10_REACH_M = 1.3
SHOULDER_Z_M = 0.1273  # the shoulder joint above the base: reach is measured from there
# an object's colour when its pack gives none: the colours the shipped pack, the generator and so the learned
# perception's training images use (an object of another colour is a scene that perception has not seen)
CLASS_COLORS = {
    "battery_top": (0.25, 0.55, 0.85, 1),
    "screw": (0.8, 0.8, 0.2, 1),
    "cable": (0.85, 0.25, 0.2, 1),
    "plate": (0.5, 0.35, 0.65, 1),
    "battery_module": (0.3, 0.3, 0.3, 1),
    "leaf_cell": (0.55, 0.55, 0.6, 1),
}
OTHER_COLOR = (0.6, 0.6, 0.6, 1.0)


class ConfigError(ValueError):
    """A cell or pack file is wrong; the message names the file and the field."""


@dataclass(frozen=True)
class CameraConfig:
    width: int = 320
    height: int = 240
    fov_v_deg: float = 43.0  # Kinect v1: 57 x 43 deg; square pixels give 55 deg horizontally at 4:3
    near: float = 0.05
    far: float = 4.0

    @property
    def fy(self) -> float:
        return self.height / 2 / math.tan(math.radians(self.fov_v_deg) / 2)

    @property
    def fx(self) -> float:
        return self.fy  # square pixels, as PyBullet's projection renders them


@dataclass(frozen=True)
class BinConfig:
    """A bin for one class. ``robot``: the robot that puts objects in it, or several robots (a bin between two
    arms that both use it); written as a name or a list of names, and omitted, every robot's."""

    name: str
    object_class: str
    center: tuple[float, float]
    size: tuple[float, float, float]  # inner x, y and wall height
    robot: str | tuple[str, ...]

    @property
    def robots(self) -> tuple[str, ...]:
        return (self.robot,) if isinstance(self.robot, str) else tuple(self.robot)

    def serves(self, robot: str) -> bool:
        return robot in self.robots


# The shipped cells' home posture for a base turned towards the cell's origin (the pack's place): camera over the
# tray, the arm clear of it. Every shipped cell uses it as it is.
HOME_POSTURE = (2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253)


def default_home_q(base_xyz, base_yaw: float) -> tuple[float, ...]:
    """A robot's home when its cell file gives no ``home_q``: :data:`HOME_POSTURE` with the shoulder pan turned
    by how far the base's heading is from the cell's origin. Why: a user placing robots should not have to work
    out joint angles; the shipped and the users' cells so far all point this posture at the origin."""
    x, y = float(base_xyz[0]), float(base_xyz[1])
    off = 0.0 if math.hypot(x, y) < 1e-9 else math.atan2(-y, -x) - base_yaw
    off = (off + math.pi) % (2 * math.pi) - math.pi
    return (HOME_POSTURE[0] + off, *HOME_POSTURE[1:])


@dataclass(frozen=True)
class RobotConfig:
    name: str
    base_xyz: tuple[float, float, float]
    base_yaw: float  # radians
    home_q: tuple[float, ...]
    color: tuple[int, int, int] = (50, 110, 200)
    park_q: tuple[float, ...] | None = None  # where it goes to get out of the others' way (None: computed)


@dataclass(frozen=True)
class CellConfig:
    name: str
    path: Path
    robots: tuple[RobotConfig, ...]
    bins: tuple[BinConfig, ...]
    camera: CameraConfig
    table_size: tuple[float, float, float] = (2.8, 2.4, 0.05)
    physics_hz: float = 60.0
    tick_hz: float = 30.0
    velocity_scaling: float = 1.0
    acceleration_scaling: float = 1.0
    acceleration_rad_s2: float = 2.5  # per joint, before scaling (URScript movej default is 1.4)
    safety_distance_m: float = 0.03
    perception: str = "learned"
    # learned perception's weights (None: the shipped ones); a path in the cell file is relative to the file. Why:
    # a pack unlike the training packs wants weights fine-tuned on it (docs/perception.md), and a run must be able
    # to use them without overwriting the shipped ones
    perception_weights: Path | None = None
    planner: str = "RRTConnect"
    approach_height_m: float = 0.10
    lift_height_m: float = 0.12
    drop_clearance_m: float = 0.10  # tool height above the bin walls at release
    coordination: CoordinationParams = field(default_factory=CoordinationParams)  # the cell's `coordination:` block
    source: Any = field(default=None, compare=False, repr=False)  # validation.Source: where each field was written
    faults: FaultSpec = field(default_factory=FaultSpec)  # the cell's `faults:` block (none by default)

    def robot(self, name: str) -> RobotConfig:
        for r in self.robots:
            if r.name == name:
                return r
        raise KeyError(f"no robot '{name}' in cell {self.name} (robots: {', '.join(x.name for x in self.robots)})")

    def bin_for(self, robot: str, object_class: str) -> BinConfig:
        """The robot's bin for the class (a robot never carries into another robot's bin: that is where the
        other works): of several, one it alone uses before one it shares, then the nearest its base."""
        mine = [b for b in self.bins if b.object_class == object_class and b.serves(robot)]
        if not mine:
            raise KeyError(f"cell {self.name} has no bin for class '{object_class}' for robot {robot}")
        base = self.robot(robot).base_xyz
        return min(mine, key=lambda b: (len(b.robots) > 1, math.dist(b.center, base[:2])))

    def has_bin(self, robot: str, object_class: str) -> bool:
        return any(b.object_class == object_class and b.serves(robot) for b in self.bins)

    def bin_at(self, x: float, y: float) -> BinConfig | None:
        """The bin whose inside is under the point (x, y) in the world frame, or None."""
        for b in self.bins:
            if abs(x - b.center[0]) <= b.size[0] / 2 and abs(y - b.center[1]) <= b.size[1] / 2:
                return b
        return None


@dataclass(frozen=True)
class ObjectSpec:
    name: str
    object_class: str
    shape: str  # box | cylinder
    size: tuple[float, ...]  # box: full extents; cylinder: (radius, height)
    xyz: tuple[float, float, float]  # centre, pack frame
    yaw: float = 0.0
    mass: float = 0.2
    color: tuple[float, float, float, float] = OTHER_COLOR
    holds: tuple[str, ...] = ()  # objects this one fastens (screws hold cables)
    covers: tuple[str, ...] = ()  # objects hidden below this one ("*" = all others)

    @property
    def half_height(self) -> float:
        return (self.size[2] if self.shape == "box" else self.size[1]) / 2

    @property
    def footprint(self) -> tuple[float, float]:
        return (self.size[0], self.size[1]) if self.shape == "box" else (2 * self.size[0], 2 * self.size[0])


@dataclass(frozen=True)
class TrayConfig:
    outer: tuple[float, float, float]
    wall: float = 0.01
    floor: float = 0.01


@dataclass(frozen=True)
class ZoneConfig:
    name: str
    center: tuple[float, float, float]
    size: tuple[float, float, float]

    def contains(self, p) -> bool:
        return all(abs(p[i] - self.center[i]) <= self.size[i] / 2 for i in range(3))


@dataclass(frozen=True)
class PackConfig:
    name: str
    path: Path
    origin: tuple[float, float, float]
    classes: tuple[str, ...]
    tray: TrayConfig
    objects: tuple[ObjectSpec, ...]
    zones: tuple[ZoneConfig, ...] = field(default_factory=tuple)
    yaw: float = 0.0  # radians: the whole pack (tray and objects) turned about the origin's vertical
    source: Any = field(default=None, compare=False, repr=False)  # validation.Source: where each field was written

    @property
    def tray_top_z(self) -> float:
        return self.origin[2] + self.tray.outer[2]

    def to_world(self, x: float, y: float, z: float = 0.0) -> tuple[float, float, float]:
        """A point of the pack frame in the world."""
        return _pack_to_world(self.origin, self.yaw, x, y, z)

    def to_pack(self, x: float, y: float) -> tuple[float, float]:
        """A world point's x, y in the pack frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = x - self.origin[0], y - self.origin[1]
        return (c * dx + s * dy, -s * dx + c * dy)

    def world_xyz(self, obj: ObjectSpec) -> tuple[float, float, float]:
        return self.to_world(*obj.xyz)

    def world_yaw(self, obj: ObjectSpec) -> float:
        return self.yaw + obj.yaw

    def over_tray(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Is the world point (x, y) over the tray's footprint grown by ``margin``?"""
        px, py = self.to_pack(x, y)
        return abs(px) <= self.tray.outer[0] / 2 + margin and abs(py) <= self.tray.outer[1] / 2 + margin

    def tray_corners(self) -> list[tuple[float, float]]:
        """The tray's four outer corners in world x, y."""
        hx, hy = self.tray.outer[0] / 2, self.tray.outer[1] / 2
        return [self.to_world(sx * hx, sy * hy)[:2] for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]

    def tray_bounds(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """Axis-aligned world bounds (x, y) of the (possibly turned) tray."""
        cs = self.tray_corners()
        return (min(c[0] for c in cs), min(c[1] for c in cs)), (max(c[0] for c in cs), max(c[1] for c in cs))

    def zone(self, name: str) -> ZoneConfig:
        for z in self.zones:
            if z.name == name:
                return z
        raise KeyError(f"pack {self.name} has no zone '{name}' (zones: {', '.join(z.name for z in self.zones)})")


# ---------------------------------------------------------------------------------------------- loading


class _Reader:
    """Typed access to one YAML mapping with errors that say file, line and field."""

    def __init__(self, path: Path, data: Any, where: str = ""):
        self.path, self.data, self.where = path, data, where
        if not isinstance(data, dict):
            self.fail(f"expected a mapping, got {type(data).__name__}")

    def fail(self, msg: str) -> None:
        raise ConfigError(f"{self.path}: {self.where + ': ' if self.where else ''}{msg}")

    def get(self, key: str, default: Any = ..., kind: type | tuple | None = None) -> Any:
        if key not in self.data:
            if default is ...:
                self.fail(f"missing required field '{key}'")
            return default
        v = self.data[key]
        if kind is not None and not isinstance(v, kind):
            self.fail(f"field '{key}' should be {getattr(kind, '__name__', kind)}, got {v!r}")
        return v

    def vec(self, key: str, n: int, default: Any = ...) -> tuple[float, ...]:
        v = self.get(key, default)
        if v is default and default is not ...:
            return tuple(default)
        if not isinstance(v, (list, tuple)) or len(v) != n or not all(isinstance(x, (int, float)) for x in v):
            self.fail(f"field '{key}' should be a list of {n} numbers, got {v!r}")
        return tuple(float(x) for x in v)

    def sub(self, key: str, data: Any) -> _Reader:
        return _Reader(self.path, data, f"{self.where}.{key}" if self.where else key)


def load_cell(value: str | Path) -> CellConfig:
    """Load a cell by path or shipped name (``ur10_x2``), checked by :mod:`bt_disasm.validation` first (every
    key, type, range and the cell's geometry; all problems at once, raised as ``InputError``, a ConfigError)."""
    from .validation import load_cell_checked

    return load_cell_checked(value)


def _beside(path: Path, value: str | None) -> Path | None:
    """``value`` (a path written in the file at ``path``) relative to that file's folder; None stays None."""
    if value is None:
        return None
    p = Path(value).expanduser()
    return p if p.is_absolute() else path.parent / p


def cell_from_data(data: Any, path: Path) -> CellConfig:
    """A cell from its YAML mapping (already validated, or the type errors are raised one at a time)."""
    r = _Reader(path, data)
    robots = []
    for i, rd in enumerate(r.get("robots", kind=list)):
        rr = r.sub(f"robots[{i}]", rd)
        park = rr.vec("park_q", 6) if "park_q" in rd else None
        base_xyz = rr.vec("base_xyz", 3)
        base_yaw = math.radians(float(rr.get("base_yaw_deg", 0.0, (int, float))))
        home = rr.vec("home_q", 6) if "home_q" in rd else default_home_q(base_xyz, base_yaw)
        robots.append(
            RobotConfig(
                name=rr.get("name", kind=str),
                base_xyz=base_xyz,
                base_yaw=base_yaw,
                home_q=home,
                color=tuple(rr.get("color", [50, 110, 200], list)),  # type: ignore[arg-type]
                park_q=park,
            )
        )
    if not robots:
        r.fail("a cell needs at least one robot")
    names = [x.name for x in robots]
    bins = []
    for i, bd in enumerate(r.get("bins", kind=list)):
        br = r.sub(f"bins[{i}]", bd)
        # a bin between arms may be theirs together (a list of names); one written without a robot is every robot's
        robot = br.get("robot", list(names), (str, list))
        for who in [robot] if isinstance(robot, str) else robot:
            if who not in names:
                br.fail(f"robot '{who}' is not in the cell (robots: {', '.join(names)})")
        if isinstance(robot, list):
            if not robot:
                br.fail("robot: an empty list (name the robots that use this bin, or leave robot out: every robot's)")
            robot = robot[0] if len(robot) == 1 else tuple(robot)
        bins.append(
            BinConfig(
                name=br.get("name", kind=str),
                object_class=br.get("class", kind=str),
                center=br.vec("center", 2),  # type: ignore[arg-type]
                size=br.vec("size", 3),  # type: ignore[arg-type]
                robot=robot,
            )
        )
    cam = r.sub("camera", r.get("camera", {}, dict))
    camera = CameraConfig(
        width=int(cam.get("width", 320, int)),
        height=int(cam.get("height", 240, int)),
        fov_v_deg=float(cam.get("fov_v_deg", 43.0, (int, float))),
        near=float(cam.get("near", 0.05, (int, float))),
        far=float(cam.get("far", 4.0, (int, float))),
    )
    num = (int, float)
    try:
        coordination = CoordinationParams.from_mapping(r.get("coordination", {}, dict))
    except (TypeError, ValueError) as e:
        r.fail(str(e))
    try:
        faults = FaultSpec.from_mapping(r.get("faults", {}, dict))
    except ValueError as e:
        r.fail(str(e))
    return CellConfig(
        name=r.get("name", path.stem, str),
        path=path,
        robots=tuple(robots),
        bins=tuple(bins),
        camera=camera,
        table_size=r.vec("table_size", 3, (2.8, 2.4, 0.05)),  # type: ignore[arg-type]
        physics_hz=float(r.get("physics_hz", 60.0, num)),
        tick_hz=float(r.get("tick_hz", 30.0, num)),
        velocity_scaling=float(r.get("velocity_scaling", 1.0, num)),
        acceleration_scaling=float(r.get("acceleration_scaling", 1.0, num)),
        acceleration_rad_s2=float(r.get("acceleration_rad_s2", 2.5, num)),
        safety_distance_m=float(r.get("safety_distance_m", 0.03, num)),
        perception=r.get("perception", "learned", str),
        perception_weights=_beside(path, r.get("perception_weights", None, str)),
        planner=r.get("planner", "RRTConnect", str),
        approach_height_m=float(r.get("approach_height_m", 0.10, num)),
        lift_height_m=float(r.get("lift_height_m", 0.12, num)),
        drop_clearance_m=float(r.get("drop_clearance_m", 0.10, num)),
        coordination=coordination,
        faults=faults,
    )


GENERATED_PREFIX = "generated:"


def _pack_to_world(origin, yaw: float, x: float, y: float, z: float) -> tuple[float, float, float]:
    """A point of a pack frame (at ``origin``, turned by ``yaw``) in the world."""
    c, s = math.cos(yaw), math.sin(yaw)
    ox, oy, oz = origin
    return (ox + c * x - s * y, oy + s * x + c * y, oz + z)


def load_pack(value: str | Path) -> PackConfig:
    """Load a pack by path, shipped name (``nissan_env200``) or ``generated:SEED`` (made by the pack generator,
    the same pack for the same seed), checked by :mod:`bt_disasm.validation` first (as :func:`load_cell`)."""
    from .validation import load_pack_checked

    return load_pack_checked(value)


def pack_from_data(data: Any, path: Path) -> PackConfig:
    """A pack from its YAML mapping; ``path`` names it in errors."""
    r = _Reader(path, data)
    classes = tuple(r.get("classes", list(DEFAULT_CLASSES), list))
    objects: list[ObjectSpec] = []
    seen: set[str] = set()
    for i, od in enumerate(r.get("objects", kind=list)):
        orr = r.sub(f"objects[{i}]", od)
        name = orr.get("name", kind=str)
        if name in seen:
            orr.fail(f"duplicate object name '{name}'")
        seen.add(name)
        cls = orr.get("class", kind=str)
        if cls not in classes:
            orr.fail(f"class '{cls}' is not one of the pack's classes {list(classes)}")
        shape = orr.get("shape", "box", str)
        if shape not in ("box", "cylinder"):
            orr.fail(f"shape '{shape}' should be box or cylinder")
        size = orr.vec("size", 3 if shape == "box" else 2)
        color = orr.get("color", list(CLASS_COLORS.get(cls, OTHER_COLOR)), list)
        objects.append(
            ObjectSpec(
                name=name,
                object_class=cls,
                shape=shape,
                size=size,
                xyz=orr.vec("xyz", 3),  # type: ignore[arg-type]
                yaw=math.radians(float(orr.get("yaw_deg", 0.0, (int, float)))),
                mass=float(orr.get("mass", 0.2, (int, float))),
                color=tuple(float(c) for c in color),  # type: ignore[arg-type]
                holds=tuple(orr.get("holds", [], list)),
                covers=tuple(orr.get("covers", [], list)),
            )
        )
    for o in objects:
        for ref in (*o.holds, *(c for c in o.covers if c != "*")):
            if ref not in seen:
                r.fail(f"object '{o.name}' refers to unknown object '{ref}'")
    tr = r.sub("tray", r.get("tray", kind=dict))
    origin = r.vec("origin", 3, (0.0, 0.0, 0.0))
    yaw = math.radians(float(r.get("yaw_deg", 0.0, (int, float))))
    # zones are written in the pack frame; a turned pack gets the world-axis box around its turned zone
    zones = []
    for zname, zd in (r.get("zones", {}, dict) or {}).items():
        zr = r.sub(f"zones.{zname}", zd)
        (cx, cy, cz), (sx, sy, sz) = zr.vec("center", 3), zr.vec("size", 3)
        c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
        zones.append(ZoneConfig(str(zname), _pack_to_world(origin, yaw, cx, cy, cz), (c * sx + s * sy, s * sx + c * sy, sz)))
    return PackConfig(
        name=r.get("name", path.stem, str),
        path=path,
        origin=origin,  # type: ignore[arg-type]
        classes=classes,
        tray=TrayConfig(outer=tr.vec("outer", 3), wall=float(tr.get("wall", 0.01)), floor=float(tr.get("floor", 0.01))),  # type: ignore[arg-type]
        objects=tuple(objects),
        zones=tuple(zones),
        yaw=yaw,
    )


def reach_report(cell: CellConfig, pack: PackConfig, fraction: float = 0.85) -> dict[str, list[str]]:
    """Which robots can reach each object (top centre within ``fraction`` of the UR10 reach of the shoulder)."""
    out: dict[str, list[str]] = {}
    for o in pack.objects:
        x, y, z = pack.world_xyz(o)
        top = z + o.half_height
        out[o.name] = [
            rb.name
            for rb in cell.robots
            if math.dist((x, y, top), (rb.base_xyz[0], rb.base_xyz[1], rb.base_xyz[2] + SHOULDER_Z_M)) <= fraction * UR10_REACH_M
        ]
    return out
