"""Pack generator: a seed gives a battery pack of the shipped pack's kind, different in every way that matters to
the robots (tray size, where and how turned it stands, how many stacks, modules, cables, screws and plates).

Why: every figure measured on one pack is a figure about that pack. A rule that holds over many generated
packs is a rule; one that holds on the shipped pack is a tuning. The generator checks what a pack file must
satisfy (nothing overlaps, covers and holds are acyclic, the tray clears every shipped cell's bins and bases,
every object lies within 85 % of the reach of a robot that has a bin for its class, in every shipped cell)
and draws again until a draw passes: ``generated:S`` is the same pack for the same S on any machine.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from .config import CLASS_COLORS
from .validation.geometry import inside as _inside  # the shapes are shared with the validator
from .validation.geometry import overlap as _overlap
from .validation.geometry import rect as _rect

GENERATOR_VERSION = 2  # 2: the counts are drawn first and kept while the geometry is redrawn (see Structure)
REACH_FRACTION = 0.85
WALL_MARGIN_M = 0.02  # free floor between a wall and what stands near it (the cup and tool come down there)
GAP_M = 0.015  # free floor between two things standing on the tray floor
CELL_PITCH_M = 0.010  # leaf cells of a stack: 9.5 mm thick, 0.5 mm apart
MAX_DRAWS = 2000
GEOMETRY_TRIES = 200  # geometry draws for one structure before a new structure is drawn
CABLE_MAX_M = 0.24  # the shipped cells' cable bins are 0.26 m inside: a longer cable lies across their walls



@dataclass(frozen=True)
class Ranges:
    """What a seed may vary (the issue's ranges; distances in metres, angles in degrees)."""

    tray_x: tuple[float, float] = (0.50, 0.75)
    tray_y: tuple[float, float] = (0.36, 0.52)
    tray_height: float = 0.12
    offset_max_m: float = 0.06
    yaw_max_deg: float = 15.0
    stacks: tuple[int, int] = (2, 8)
    cells_per_stack: tuple[int, int] = (1, 5)
    cell_x: tuple[float, float] = (0.12, 0.18)
    cell_y: tuple[float, float] = (0.12, 0.20)
    modules: tuple[int, int] = (0, 2)
    cables_per_module: tuple[int, int] = (0, 4)
    screws_per_cable: tuple[int, int] = (1, 3)
    plates: tuple[int, int] = (0, 3)
    object_yaw_jitter_deg: float = 3.0


@dataclass(frozen=True)
class Structure:
    """What a pack is made of, drawn before where things lie. Why apart: drawing counts and geometry together
    and discarding what fails biased the packs towards what fits easily (version 1 made modules in a quarter of
    the packs and never two); keeping the counts while the geometry is redrawn gives the drawn mix."""

    modules: tuple[tuple[int, ...], ...]  # per module, per cable: how many screws hold it
    stacks: tuple[int, ...]  # per stack: how many leaf cells
    plates: int

    @staticmethod
    def draw(rng: np.random.Generator, r: "Ranges") -> "Structure":
        n = lambda lo_hi: int(rng.integers(lo_hi[0], lo_hi[1] + 1))  # noqa: E731
        modules = tuple(tuple(n(r.screws_per_cable) for _ in range(n(r.cables_per_module))) for _ in range(n(r.modules)))
        stacks = tuple(n(r.cells_per_stack) for _ in range(n(r.stacks)))
        return Structure(modules, stacks, n(r.plates))


class PackGenerationError(RuntimeError):
    """No draw passed the checks (the ranges cannot fit the cells)."""


def parse_generated(value: str) -> int:
    """``generated:S`` -> S."""
    tail = value.split(":", 1)[1]
    try:
        seed = int(tail)
    except ValueError:
        raise ValueError(f"'{value}': a generated pack is named generated:SEED with an integer SEED") from None
    if seed < 0:
        raise ValueError(f"'{value}': the SEED of generated:SEED is a whole number >= 0")
    return seed


def parse_pack_list(value: str) -> list[str]:
    """``generated:100-149`` (a range), ``generated:3`` or a comma-separated list of pack names/paths."""
    out: list[str] = []
    for part in (p.strip() for p in value.split(",") if p.strip()):
        if part.startswith("generated:") and "-" in part.split(":", 1)[1]:
            a, b = part.split(":", 1)[1].split("-", 1)
            try:
                lo, hi = int(a), int(b)
            except ValueError:
                raise ValueError(f"'{part}': a range of generated packs is generated:A-B with integers A <= B") from None
            if hi < lo:
                raise ValueError(f"'{part}': the range is empty (A > B)")
            out += [f"generated:{s}" for s in range(lo, hi + 1)]
        else:
            if part.startswith("generated:"):
                parse_generated(part)
            out.append(part)
    if not out:
        raise ValueError("no pack named")
    return out


# ------------------------------------------------------------------------------------------------ geometry


# ------------------------------------------------------------------------------------------------ drawing


def _draw(rng: np.random.Generator, seed: int, r: Ranges, st: Structure) -> dict[str, Any] | None:
    """One candidate pack of structure ``st`` (pack frame), or None when its parts do not fit the tray."""
    sx, sy = rng.uniform(*r.tray_x), rng.uniform(*r.tray_y)
    h = r.tray_height
    wall, floor = 0.01, 0.01
    ix, iy = sx / 2 - wall - WALL_MARGIN_M, sy / 2 - wall - WALL_MARGIN_M  # usable half extents
    jitter = lambda: math.radians(rng.uniform(-r.object_yaw_jitter_deg, r.object_yaw_jitter_deg))  # noqa: E731
    placed: list[np.ndarray] = []  # floor footprints, grown by half the gap

    def place(fx: float, fy: float, tries: int = 200) -> tuple[float, float, float] | None:
        for _ in range(tries):
            yaw = jitter()
            cx, cy = rng.uniform(-ix, ix), rng.uniform(-iy, iy)
            poly = _rect(cx, cy, fx + GAP_M, fy + GAP_M, yaw)
            if _inside(_rect(cx, cy, fx, fy, yaw), ix, iy) and not any(_overlap(poly, q) for q in placed):
                placed.append(poly)
                return cx, cy, yaw
        return None

    objects: list[dict[str, Any]] = []

    def obj(name, cls, size, xyz, yaw=0.0, shape="box", mass=0.2, **extra) -> dict[str, Any]:
        d = {"name": name, "class": cls}
        if shape != "box":
            d["shape"] = shape
        d.update(size=[round(float(v), 4) for v in size], xyz=[round(float(v), 4) for v in xyz])
        if abs(yaw) > 1e-9:
            d["yaw_deg"] = round(math.degrees(yaw), 2)
        d.update(mass=mass, color=list(CLASS_COLORS[cls]), **extra)
        objects.append(d)
        return d

    obj("Battery_Top", "battery_top", [sx, sy, 0.01], [0.0, 0.0, h + 0.005], mass=1.5, covers=["*"])
    # modules first (the biggest), then the leaf-cell stacks around them
    n_mod = len(st.modules)
    screw_n = cable_n = 0
    for m in range(n_mod):
        # a module lies with its long side across the tray's long side (as in the shipped pack), leaving
        # room for leaf-cell stacks beside it; sized to the tray so that room remains
        lx, ly = (0.14, max(0.15, min(0.24, 0.32 * sx))), (0.18, min(0.40, 0.80 * sy))
        mx, my, mh = rng.uniform(*lx), rng.uniform(*ly), rng.uniform(0.03, 0.05)
        at = place(mx, my)
        if at is None:
            return None  # no room for the module: another geometry
        cx, cy, yaw = at
        name = f"Battery_Module_{m + 1}" if n_mod > 1 else "Battery_Module"
        obj(name, "battery_module", [mx, my, mh], [cx, cy, floor + mh / 2], yaw, mass=1.0)
        top = floor + mh
        n_cab = len(st.modules[m])
        # cables lie across the module's long side, side by side along it
        long_x = mx >= my
        length_max, across = (my if long_x else mx), (mx if long_x else my)
        slots = np.linspace(-across / 2, across / 2, n_cab + 2)[1:-1] if n_cab else []
        pitch = across / (n_cab + 1) if n_cab else 0.0
        for k, off in enumerate(slots):
            width = min(rng.uniform(0.025, 0.035), 0.8 * pitch)
            length = min(rng.uniform(0.6, 0.95) * length_max, CABLE_MAX_M)
            if width < 0.02:
                return None
            cable_n += 1
            cname = f"Cable_{cable_n}"
            local = (off, 0.0) if long_x else (0.0, off)
            c, s = math.cos(yaw), math.sin(yaw)
            px, py = cx + c * local[0] - s * local[1], cy + s * local[0] + c * local[1]
            cyaw = yaw + (math.pi / 2 if long_x else 0.0)  # the cable's x runs along its length
            obj(cname, "cable", [length, width, 0.008], [px, py, top + 0.004], cyaw, mass=0.05, covers=[name])
            n_scr = st.modules[m][k]
            along = np.linspace(-length / 2, length / 2, n_scr + 2)[1:-1] if n_scr > 1 else [rng.uniform(-0.3, 0.3) * length / 2]
            for a in along:
                screw_n += 1
                ax, ay = px + math.cos(cyaw) * a, py + math.sin(cyaw) * a
                obj(f"Screw_{screw_n}", "screw", [0.009, 0.012], [ax, ay, top + 0.008 + 0.006], shape="cylinder", mass=0.02, holds=[cname])
    n_st = len(st.stacks)
    cx_, cy_ = rng.uniform(*r.cell_x), rng.uniform(*r.cell_y)
    stack_tops: list[tuple[str, float, float, float, float]] = []  # top cell name, x, y, yaw, top z
    for k in range(n_st):
        at = place(cx_, cy_)
        if at is None:
            if k < r.stacks[0]:
                return None
            break  # the tray is full: fewer stacks than drawn
        x, y, yaw = at
        n = st.stacks[k]
        for level in range(1, n + 1):  # level 1 is the top one, as in the shipped pack
            z = floor + 0.005 + CELL_PITCH_M * (n - level)
            obj(f"Leaf_Cell_{k + 1}_{level}", "leaf_cell", [cx_, cy_, 0.0095], [x, y, z], yaw, mass=0.3)
        stack_tops.append((f"Leaf_Cell_{k + 1}_1", x, y, yaw, floor + 0.005 + CELL_PITCH_M * (n - 1) + 0.00475))
    n_pl = min(st.plates, len(stack_tops))
    for k, si in enumerate(rng.permutation(len(stack_tops))[:n_pl]):
        top_name, x, y, yaw, top = stack_tops[int(si)]
        px, py = rng.uniform(0.05, min(0.11, cx_ - 0.03)), rng.uniform(0.03, min(0.07, cy_ - 0.03))
        obj(f"Plate_{k + 1}", "plate", [px, py, 0.005], [x, y, top + 0.0025 + 0.0005], yaw + jitter(), mass=0.05, covers=[top_name])
    offset_r, offset_a = r.offset_max_m * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)
    return {
        "name": f"generated_{seed}",
        "generator": {"seed": seed, "version": GENERATOR_VERSION},
        "origin": [round(offset_r * math.cos(offset_a), 4), round(offset_r * math.sin(offset_a), 4), 0.0],
        "yaw_deg": round(rng.uniform(-r.yaw_max_deg, r.yaw_max_deg), 2),
        "classes": ["battery_top", "screw", "cable", "plate", "battery_module", "leaf_cell"],
        "tray": {"outer": [round(sx, 4), round(sy, 4), h], "wall": wall, "floor": floor},
        "zones": {"pack": {"center": [0.0, 0.0, 0.35], "size": [round(sx + 0.14, 3), round(sy + 0.16, 3), 0.70]}},
        "objects": objects,
    }


# ------------------------------------------------------------------------------------------------ checks


def check_pack(pack, cells) -> list[str]:
    """Why ``pack`` (a PackConfig) is no good for ``cells`` (CellConfigs); empty when it is. The rules are the
    validator's (:mod:`bt_disasm.validation.geometry`), in every cell at the generator's reach fraction."""
    from .validation import geometry

    problems = [p.message for p in geometry.pack_problems(pack)]
    for cell in cells:
        problems += [p.message for p in geometry.cell_pack_problems(cell, pack, REACH_FRACTION)]
    if not problems:  # the costlier check last: the arms at home clear of the tray and the cover
        problems += _home_clearance(pack, cells)
    return problems


def _home_clearance(pack, cells) -> list[str]:
    """The arms resting at home clear of the tray and the cover, in every cell (the validator's check)."""
    from .validation.geometry import home_clearance_problems

    return [p.message for cell in cells for p in home_clearance_problems(cell, pack)]


def shipped_cells():
    from .config import load_cell
    from .resources import asset_path

    return [load_cell(p) for p in sorted(asset_path("cells").glob("*.yaml"))]


def generate_pack_data(seed: int, ranges: Ranges = Ranges(), cells=None) -> dict[str, Any]:
    """The pack file's mapping for ``seed``: the first draw of the seed's stream that passes ``check_pack``."""
    from .config import pack_from_data

    cells = shipped_cells() if cells is None else cells
    rng = np.random.default_rng(np.random.SeedSequence([GENERATOR_VERSION, seed]))
    last: list[str] = []
    for i in range(MAX_DRAWS):
        if i % GEOMETRY_TRIES == 0:
            st = Structure.draw(rng, ranges)
        data = _draw(rng, seed, ranges, st)
        if data is None:
            continue
        last = check_pack(pack_from_data(data, Path(f"generated:{seed}")), cells)
        if not last:
            return data
    raise PackGenerationError(f"generated:{seed}: no draw in {MAX_DRAWS} passed the checks (last: {'; '.join(last[:3])})")


def pack_yaml(data: dict[str, Any]) -> str:
    """The pack file text: a comment that says where it came from, then one object a line."""
    seed = data["generator"]["seed"]
    head = {k: v for k, v in data.items() if k != "objects"}
    lines = [
        f"# Generated by `bt-disasm pack generate --seed {seed}` (generator version {data['generator']['version']}).",
        "# Pack frame: origin at the centre of the tray bottom, turned by yaw_deg about the vertical; xyz is each",
        "# object's centre in the pack frame; sizes are full extents (box) or [radius, height] (cylinder).",
        yaml.safe_dump(head, sort_keys=False, default_flow_style=None, width=200).rstrip(),
        "objects:",
    ]
    for o in data["objects"]:
        lines.append("  - " + yaml.safe_dump(o, sort_keys=False, default_flow_style=True, width=1000).strip())
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------------------------ CLI


def _generate(args: argparse.Namespace) -> int:
    from rich.console import Console

    err = Console(stderr=True, emoji=False)
    if args.seed < 0:  # numpy's seeding raised a ValueError traceback
        err.print(f"error: --seed {args.seed}: a pack's seed is a whole number >= 0", style="red", markup=False)
        return 2
    try:
        data = generate_pack_data(args.seed)
    except PackGenerationError as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 1
    text = pack_yaml(data)
    if args.out in (None, "-"):
        print(text, end="")
        return 0
    out = Path(args.out)
    if out.is_dir():
        err.print(f"error: --out {out} is a folder; name the pack file (e.g. {out / f'generated_{args.seed}.yaml'})", style="red", markup=False)
        return 2
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    n = len(data["objects"])
    tray = data["tray"]["outer"]
    err.print(f"wrote {out}: {n} objects, tray {tray[0]:.2f} x {tray[1]:.2f} m, yaw {data['yaw_deg']:+.1f} deg", markup=False)
    return 0


def _check(args: argparse.Namespace) -> int:
    """The validator's checks (:mod:`bt_disasm.validation`, the arms' home clearance included) in every shipped cell."""
    from rich.console import Console

    from .validation import InputError, check_together, load_pack_checked

    err = Console(stderr=True, emoji=False)
    try:
        pack = load_pack_checked(args.pack)
    except InputError as e:
        for d in e.errors:
            err.print(str(d), markup=False, highlight=False, soft_wrap=True)
        return 2
    cells = shipped_cells()
    # a problem of the pack alone (a class learned perception cannot tell) comes once, not once per cell
    errors = list({str(d): d for cell in cells for d in check_together(cell, pack)}.values())
    for d in errors:
        err.print(str(d), markup=False, highlight=False, soft_wrap=True)
    if not errors:
        print(f"{pack.path}: fits every shipped cell ({len(pack.objects)} objects)")
    return 1 if errors else 0


def register(sub) -> None:
    pk = sub.add_parser("pack", help="generate and check pack files")
    psub = pk.add_subparsers(dest="pack_command", required=True)
    g = psub.add_parser("generate", help="write a generated pack file (the same pack for the same seed)")
    g.add_argument("--seed", type=int, required=True)
    g.add_argument("--out", default=None, help="pack file to write (default: standard output)")
    g.set_defaults(func=_generate)
    c = psub.add_parser("check", help="check a pack against every shipped cell (overlaps, reach, bins, covers/holds)",
                        description="The validator's checks (docs/validation.md) in every shipped cell, and the arms "
                                    "at home clear of the tray. Exit 2: the pack file has errors; 1: it does not fit "
                                    "a shipped cell; 0: it fits them all.")
    c.add_argument("pack", help="pack file, shipped name or generated:SEED")
    c.set_defaults(func=_check)
