"""Cell and pack files checked like tree files, before any world is built.

Every problem is a :class:`~bt_disasm.treefile.diagnostics.Diagnostic` printed as
``FILE:LINE:COL: error: message (hint: ...)``, and all of a file's problems come at once. The checks, in order:

1. the file reads as UTF-8 (an invalid byte is reported at its line and column) and parses as YAML, with no
   key given twice (:mod:`.source`);
2. every key is known (a near miss gets a did-you-mean), every value has its type (a bool is not a number)
   and its range (sizes and distances finite and > 0, rates > 0, camera size > 0, scalings in (0, 1]),
   covers/holds name objects of the pack (:mod:`.schema`);
3. the geometry of each file alone: bases apart and on the table, bins apart; covers/holds acyclic, objects
   inside the tray, resting on the floor or on another object, not overlapping (:mod:`.geometry`);
4. the cell and the pack together (:func:`check_together`): the tray clear of the bins and bases, every object
   within reach (the cell's ``coordination.reach_fraction``, 85 %) of a robot with a bin for its class, and it
   fits that bin.
5. warnings, printed and never refused (:func:`cell_pack_warnings`): objects no robot's camera sees from home.

The tree file is checked by :mod:`bt_disasm.treefile` against the cell's robots. ``bt-disasm validate --cell C
--pack P [TREE]`` runs all of it and nothing else; ``bt-disasm run`` runs it before building the world.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from ..config import GENERATED_PREFIX, ConfigError, cell_from_data, pack_from_data
from ..resources import resolve_named
from ..treefile.diagnostics import Diagnostic, Location, sorted_diagnostics
from . import geometry, schema
from .source import Source, load_source, parse_yaml

if TYPE_CHECKING:
    from ..config import CellConfig, PackConfig


class InputError(ConfigError):
    """One or more problems in the cell, the pack or how they fit; ``errors`` holds all of them."""

    def __init__(self, errors: Iterable[Diagnostic]) -> None:
        self.errors: list[Diagnostic] = sorted_diagnostics(errors)
        super().__init__("\n".join(str(e) for e in self.errors))

    def __reduce__(self):  # rebuilt from the diagnostics: an episode that fails in a worker process reaches the parent whole
        return type(self), (self.errors,)


def _diagnostics(problems: Iterable[geometry.Problem], sources: dict[str, Source | None], names: dict[str, str],
                 severity: str = "error") -> list[Diagnostic]:
    out = []
    for p in problems:
        src = sources.get(p.file)
        loc = src.at(p.where) if src is not None else Location(names[p.file], 1, 1)
        out.append(Diagnostic.at(loc, p.message, p.hint, severity))
    return out


def _resolve(value: str | Path, kind: str) -> Path:
    try:
        return resolve_named(value, kind)
    except FileNotFoundError as e:
        raise InputError([Diagnostic(str(value), 1, 1, str(e), "give a file path or a shipped name")]) from None


def load_cell_checked(value: str | Path) -> CellConfig:
    """The cell named by ``value`` (a path or a shipped name), or :class:`InputError` with every problem."""
    path = _resolve(value, "cells")
    src = load_source(path)
    if not src.fatal:
        schema.check_cell(src)
    if src.errors:
        raise InputError(src.errors)
    cell = cell_from_data(src.data, path)
    cell = _with_source(cell, src)
    problems = geometry.cell_problems(cell)
    if cell.perception_weights is not None:
        from .options import weights_problem

        why = weights_problem(cell.perception_weights)
        if why:
            problems.append(geometry.Problem("cell", ("perception_weights",), why, "a path relative to the cell file, written by bt-disasm perception train --out"))
    errors = _diagnostics(problems, {"cell": src}, {"cell": str(path)})
    if errors:
        raise InputError(errors)
    return cell


def pack_source(value: str | Path) -> tuple[Source, Path]:
    """The pack file's data with positions; a generated pack is read from the text ``pack generate`` writes."""
    if isinstance(value, str) and value.startswith(GENERATED_PREFIX):
        from ..packgen import PackGenerationError, generate_pack_data, pack_yaml, parse_generated

        try:
            data = generate_pack_data(parse_generated(value))
        except (ValueError, PackGenerationError) as e:
            raise InputError([Diagnostic(value, 1, 1, str(e))]) from None
        return parse_yaml(pack_yaml(data), value), Path(value)
    path = _resolve(value, "packs")
    return load_source(path), path


def load_pack_checked(value: str | Path) -> PackConfig:
    """The pack named by ``value`` (a path, a shipped name or ``generated:SEED``), or :class:`InputError`."""
    src, path = pack_source(value)
    if not src.fatal:
        schema.check_pack(src)
    if src.errors:
        raise InputError(src.errors)
    pack = _with_source(pack_from_data(src.data, path), src)
    problems = geometry.pack_problems(pack) + geometry.placement_problems(pack)
    errors = _diagnostics(problems, {"pack": src}, {"pack": str(path)})
    if errors:
        raise InputError(errors)
    return pack


def check_together(cell: CellConfig, pack: PackConfig, perception: str | None = None) -> list[Diagnostic]:
    """Problems of this pack in this cell (tray clear of bins and bases, reach, a bin for every class, a class
    for every object that the run's perception, ``perception`` or else the cell's, can tell)."""
    problems = geometry.cell_pack_problems(cell, pack, cell.coordination.reach_fraction)
    problems += geometry.perception_class_problems(pack, perception or cell.perception)
    if not problems:  # the costlier check last (PyBullet, about 0.1 s the first time)
        problems = geometry.home_clearance_problems(cell, pack)
    return _together(problems, cell, pack)


def cell_pack_warnings(cell: CellConfig, pack: PackConfig) -> list[Diagnostic]:
    """What may go wrong with this pack in this cell, though both are valid: objects no robot's camera sees from
    home. ``validate`` and ``run`` print these; nothing is refused."""
    return _together(geometry.home_view_problems(cell, pack), cell, pack, severity="warning")


def _together(problems: Iterable[geometry.Problem], cell: CellConfig, pack: PackConfig, severity: str = "error") -> list[Diagnostic]:
    return _diagnostics(problems, {"cell": cell.source, "pack": pack.source}, {"cell": str(cell.path), "pack": str(pack.path)}, severity)


def load_inputs(cell: str | Path, pack: str | Path, perception: str | None = None) -> tuple[CellConfig | None, PackConfig | None, list[Diagnostic]]:
    """Both files, each checked alone and, when both are good, together (``perception``: the run's, if it
    overrides the cell's); every problem of both in one list."""
    errors: list[Diagnostic] = []
    c = p = None
    try:
        c = load_cell_checked(cell)
    except InputError as e:
        errors += e.errors
    try:
        p = load_pack_checked(pack)
    except InputError as e:
        errors += e.errors
    if c is not None and p is not None:
        errors += check_together(c, p, perception)
    return c, p, errors


def _with_source(config, src: Source):
    import dataclasses

    return dataclasses.replace(config, source=src)


def cell_robot_names(value: str | Path) -> list[str]:
    """The robot names a cell file gives, read leniently (for checking trees against a cell that has errors)."""
    try:
        src = load_source(resolve_named(value, "cells"))
    except FileNotFoundError:
        return []
    robots = src.data.get("robots") if isinstance(src.data, dict) else None
    if not isinstance(robots, list):
        return []
    from ..treefile.yaml_reader import check_robot_names

    names = [r["name"] for r in robots if isinstance(r, dict) and isinstance(r.get("name"), str)]
    # only usable, distinct names: the cell's own errors say what is wrong with the others
    return [n for n in dict.fromkeys(names) if not check_robot_names([n])]


def tree_errors(opts, cell: CellConfig | None) -> list[Diagnostic]:
    """The tree file's problems for a run (``RunOptions``) whose cell or pack has errors, so that one run
    reports every file's at once; the robots are the cell's, read leniently if the cell itself is wrong."""
    from ..treefile import TreeFileError, load_tree
    from ..treefile.plugins import PluginError, extended_registry

    robots = [r.name for r in cell.robots] if cell is not None else cell_robot_names(opts.cell)
    if not robots:
        return []  # no cell to check it against: its errors would all be knock-on ones
    try:
        path = resolve_named(opts.tree, "trees")
        load_tree(path, robots, extended_registry(plugins=opts.plugins), overrides=opts.overrides,
                  search_paths=opts.include_paths)
    except TreeFileError as e:
        return list(e.errors)
    except (FileNotFoundError, PluginError):
        return []  # reported on their own once the files are right
    return []


ZONE_ATTRIBUTE = "zones"  # ReserveZone's port (comma-separated zone names), and the tree parameter passing it down


def tree_pack_errors(tree: str | Path, robots: list[str], pack: PackConfig, search_paths: Iterable[str] = ()) -> list[Diagnostic]:
    """Zones a tree file names literally (``zones: pack``) that the pack does not define: ReserveZone would fail
    on every tick and the run idle to its time limit."""
    from ..treefile import TreeFileError, parse_tree_file

    try:
        doc = parse_tree_file(str(resolve_named(tree, "trees")), robots, tuple(search_paths))
    except (TreeFileError, FileNotFoundError):
        return []  # reported by the tree's own checks
    known = [z.name for z in pack.zones]
    out = []
    for elem in doc.root.iter():
        value = elem.get(ZONE_ATTRIBUTE)
        if not value or "{" in value:
            continue
        for name in (z.strip() for z in value.split(",")):
            if name and name not in known:
                from ..treefile.diagnostics import did_you_mean

                out.append(Diagnostic.at(doc.location(elem, ZONE_ATTRIBUTE),
                                         f"zone '{name}' is not in pack {pack.name}",
                                         did_you_mean(name, known) or (f"its zones: {', '.join(known)}" if known else
                                         "the pack defines no zones (a `zones:` mapping in the pack file)")))
    return sorted_diagnostics(out)  # PerRobot writes one SubTree per robot at the same place


def load_run_inputs(opts) -> tuple[CellConfig, PackConfig]:
    """The cell and the pack of a run (``RunOptions``), after its options, its files and how they fit (the tree's
    zones included) were checked; ConfigError (an InputError for the files) with every problem otherwise."""
    from .options import option_problems

    problems = option_problems(opts)
    if problems:
        raise ConfigError("\n".join(f"error: {m}" for m in problems))
    cell, pack, errors = load_inputs(opts.cell, opts.pack, opts.perception)
    if errors:
        raise InputError(errors + tree_errors(opts, cell))
    assert cell is not None and pack is not None
    errors = tree_pack_errors(opts.tree, [r.name for r in cell.robots], pack, opts.include_paths)
    if errors:
        raise InputError(errors)
    return cell, pack
