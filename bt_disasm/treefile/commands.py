"""``bt-disasm validate | show | nodes``: the tree-file commands (``register`` is called by bt_disasm.cli).

Why a separate command for validation: BehaviorTree.CPP users rely on the factory rejecting a file
before anything runs; ``validate`` is that step alone (parse, check, build the py_trees tree, no
simulation), so it fits editors, pre-commit hooks and CI. Every problem is printed as
``FILE:LINE:COL: error: message (hint: ...)`` and the exit status is 2; no command here prints a
Python traceback for a user mistake.

Exit status: 0 all good, 2 errors in a tree file, a plugin, the cell, the options or the environment
(graphviz missing).
"""

from __future__ import annotations

import argparse
import os
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

EXIT_OK = 0
EXIT_ERROR = 2
FORMATS = ("text", "xml", "dot", "svg", "png")


class CommandError(Exception):
    """A problem outside the tree file itself (bad option, plugin, cell); printed as ``error: ...``."""


# -- shared options ------------------------------------------------------------------------------------
def _add_tree_options(p: argparse.ArgumentParser, cell: bool = True) -> None:
    if cell:
        p.add_argument("--cell", default="ur10_x2", help="cell whose robots PerRobot expands to (default: ur10_x2)")
        p.add_argument("--set", dest="overrides", action="append", default=[], metavar="NAME=VALUE",
                       help="override a tree parameter (a `_ports` entry of the main tree; Tree.NAME for another "
                            "tree); repeatable")
        p.add_argument("-I", "--include-path", dest="include_paths", action="append", default=[], metavar="DIR",
                       help="also look for included files in DIR (after the including file's folder); repeatable")
    p.add_argument("--plugin", dest="plugins", action="append", default=[], metavar="MODULE",
                   help="import node types from MODULE (or MODULE:OBJECT); repeatable. Entry points in the group "
                        "`bt_disasm.behaviours` are always loaded")


def _registry(args: argparse.Namespace) -> dict[str, Any]:
    from .plugins import PluginError, extended_registry

    try:
        return extended_registry(plugins=args.plugins)
    except PluginError as e:
        raise CommandError(str(e)) from e


def _robots(args: argparse.Namespace) -> list[str]:
    from bt_disasm.config import ConfigError, load_cell
    from bt_disasm.validation import InputError

    try:
        return [r.name for r in load_cell(args.cell).robots]
    except InputError:
        raise  # printed as FILE:LINE:COL diagnostics by _guarded
    except (ConfigError, FileNotFoundError, OSError) as e:
        raise CommandError(f"--cell {args.cell}: {e}") from e


def _overrides(args: argparse.Namespace) -> dict[str, str]:
    from .parameters import parse_assignments

    try:
        return parse_assignments(args.overrides)
    except ValueError as e:
        raise CommandError(str(e)) from e


def _tree_path(value: str) -> str:
    """A path as given, or a shipped tree's name (``disassembly``) as ``bt-disasm run`` accepts it."""
    if os.path.exists(value):
        return value
    from bt_disasm.resources import resolve_named

    try:
        return str(resolve_named(value, "trees"))
    except FileNotFoundError:
        return value  # the loader reports it as FILE:1:1: cannot read


def _load(path: str, args: argparse.Namespace, registry: dict[str, Any], robots: list[str],
          overrides: dict[str, str]) -> tuple[Any, Any]:
    """Parse and build one file; raises TreeFileError with every problem."""
    from .build import build_tree
    from .reader import parse_tree_file

    doc = parse_tree_file(path, robots, args.include_paths)
    root = build_tree(doc, registry, overrides=overrides)
    return doc, root


def _print_errors(errors: Sequence[Any]) -> None:
    for d in errors:
        print(d, file=sys.stderr)


def _guarded(func: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    """Turn every failure into a message and exit status 2: users of these commands never see tracebacks."""

    def run(args: argparse.Namespace) -> int:
        from bt_disasm.validation import InputError

        from .diagnostics import TreeFileError

        try:
            return func(args)
        except (TreeFileError, InputError) as e:
            _print_errors(e.errors)
        except CommandError as e:
            print(f"error: {e}", file=sys.stderr)
        except BrokenPipeError:  # `bt-disasm nodes | head`
            return EXIT_OK
        except Exception as e:  # a bug of ours: still one line, and say so
            print(f"error: internal error: {type(e).__name__}: {e} (please report this, with the file)",
                  file=sys.stderr)
        return EXIT_ERROR

    return run


def _emit(data: str | bytes, output: str | None) -> None:
    if output:
        out = Path(output)
        out.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(data, bytes):
            out.write_bytes(data)
        else:
            out.write_text(data, encoding="utf-8")
        print(f"wrote {out}", file=sys.stderr)
        return
    if isinstance(data, bytes):
        if sys.stdout.isatty():
            raise CommandError("refusing to write an image to the terminal; use --output FILE")
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
    else:
        sys.stdout.write(data)


# -- validate ------------------------------------------------------------------------------------------
def _validate(args: argparse.Namespace) -> int:
    from bt_disasm.validation import InputError, cell_robot_names, load_cell_checked, load_inputs

    from .diagnostics import TreeFileError

    registry, overrides = _registry(args), _overrides(args)
    from bt_disasm.resources import resolve_named

    for option, value, kind in (("--cell", args.cell, "cells"), ("--pack", args.pack, "packs")):
        if value is not None and not value.startswith("generated:"):
            try:
                resolve_named(value, kind)
            except FileNotFoundError as e:
                raise CommandError(f"{option} {value}: {e}") from e
    # the cell (and the pack, and the two together): every problem, before the trees
    if args.pack is not None:
        cell, pack, errors = load_inputs(args.cell, args.pack)
    else:
        pack, errors = None, []
        try:
            cell = load_cell_checked(args.cell)
        except InputError as e:
            cell, errors = None, e.errors
    _print_errors(errors)
    if cell is not None and pack is not None and not errors:
        from bt_disasm.validation import cell_pack_warnings

        _print_errors(cell_pack_warnings(cell, pack))
    if cell is not None and not errors and not args.quiet and (pack is not None or not args.files):
        fits = f", fits pack {pack.name} ({len(pack.objects)} objects)" if pack is not None else ""
        print(f"{cell.path}: ok ({len(cell.robots)} robots, {len(cell.bins)} bins{fits})")
    if pack is not None and not errors and not args.quiet:
        print(f"{pack.path}: ok ({len(pack.objects)} objects)")
    # a cell with errors still names its robots, so that the trees are checked too
    robots = [r.name for r in cell.robots] if cell is not None else cell_robot_names(args.cell)
    failed = 0
    for given in args.files:
        path = _tree_path(given)
        if pack is not None and cell is not None:
            from bt_disasm.validation import tree_pack_errors

            zone_errors = tree_pack_errors(path, robots, pack, args.include_paths)
            if zone_errors:
                _print_errors(zone_errors)
                failed += 1
                continue
        try:
            doc, root = _load(path, args, registry, robots, overrides)
        except TreeFileError as e:
            _print_errors(e.errors)
            failed += 1
            continue
        from .validate import tree_warnings

        _print_errors(tree_warnings(doc))
        if not args.quiet:
            count = sum(1 for _ in root.iterate())
            print(f"{path}: ok (tree '{doc.main_tree_id}', {count} nodes, robots: {', '.join(robots)})")
    if failed and len(args.files) > 1:
        print(f"{failed} of {len(args.files)} files have errors", file=sys.stderr)
    return EXIT_ERROR if failed or errors else EXIT_OK


# -- show ----------------------------------------------------------------------------------------------
def export_xml(doc: Any, registry: dict[str, Any], with_model: bool = True) -> str:
    """The document as BT.CPP v4 XML, with a ``<TreeNodesModel>`` of the custom node types it uses (Groot2 and
    BT.CPP need it for nodes they do not know) and of its trees' port defaults. A document that was built
    (``bt-disasm show``) has the default yield guard where it got one (:mod:`.yieldguard`); one only parsed is
    the file as written."""
    from .build import btcpp_root
    from .catalogue import catalogue, model_element, subtree_models

    root = btcpp_root(doc)
    if with_model:
        used = {e.tag for e in root.iter()}
        model = model_element([n for n in catalogue(registry) if n.tag in used])
        model.extend(subtree_models(root))
        root.append(model)
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _show(args: argparse.Namespace) -> int:
    from . import render

    registry, robots, overrides = _registry(args), _robots(args), _overrides(args)
    path = _tree_path(args.file)
    doc, root = _load(path, args, registry, robots, overrides)
    fmt = args.format
    if fmt == "text":
        data: str | bytes = render.text_tree(root, full_names=args.full_names, ports=not args.no_ports)
    elif fmt == "xml":
        data = export_xml(doc, registry, with_model=not args.no_model)
    else:
        graph = render.dot_graph(root, full_names=args.full_names)
        if fmt == "dot":
            data = graph.to_string()
        else:
            try:
                data = render.render_image(graph, fmt)
            except render.GraphvizMissing as e:
                raise CommandError(str(e)) from e
    _emit(data, args.output)
    return EXIT_OK


# -- nodes ---------------------------------------------------------------------------------------------
def _nodes(args: argparse.Namespace) -> int:
    from .catalogue import catalogue, format_text, format_xml

    nodes = catalogue(_registry(args))
    _emit(format_xml(nodes) if args.format == "xml" else format_text(nodes), args.output)
    return EXIT_OK


def register(sub: Any) -> None:
    """Add ``validate``, ``show`` and ``nodes`` to the ``bt-disasm`` sub-command parser."""
    p = sub.add_parser("validate", help="check a cell, a pack and tree files without running them (exit 2 on errors)",
                       description="Check the cell (--cell), the pack (--pack) and how they fit together, then parse, "
                                   "check and build each tree file against the cell's robots (no simulation). Errors "
                                   "are printed as FILE:LINE:COL: error: message (hint: ...); exit status 2 if any "
                                   "file has one. docs/validation.md lists the checks.")
    p.add_argument("files", nargs="*", metavar="TREE", help="tree files (.yaml, .yml, .xml) or shipped tree names")
    _add_tree_options(p)
    p.add_argument("--pack", default=None, help="pack file, shipped name or generated:SEED to check with the cell")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing for valid files")
    p.set_defaults(func=_guarded(_validate))

    p = sub.add_parser("show", help="print a tree (unicode, BT.CPP XML, graphviz)",
                       description="Build a tree file and print it: text (unicode outline), xml (BehaviorTree.CPP "
                                   "v4, for Groot2 and py_trees' XML parser), dot, svg or png (svg/png need graphviz).")
    p.add_argument("file", metavar="FILE", help="tree file or shipped tree name")
    p.add_argument("--format", choices=FORMATS, default="text")
    p.add_argument("-o", "--output", metavar="PATH", help="write here instead of stdout")
    p.add_argument("--full-names", action="store_true", help="py_trees' full node names, no types or ports")
    p.add_argument("--no-ports", action="store_true", help="text: leave out the port bindings")
    p.add_argument("--no-model", action="store_true", help="xml: leave out the <TreeNodesModel>")
    _add_tree_options(p)
    p.set_defaults(func=_guarded(_show))

    p = sub.add_parser("nodes", help="list every node type with its ports",
                       description="The node catalogue: every node type a tree file may use, with its ports "
                                   "(name, direction, type, default, doc). --format xml writes BehaviorTree.CPP's "
                                   "TreeNodesModel, which Groot2 imports as a node palette.")
    p.add_argument("--format", choices=("text", "xml"), default="text")
    p.add_argument("-o", "--output", metavar="PATH", help="write here instead of stdout")
    _add_tree_options(p, cell=False)
    p.set_defaults(func=_guarded(_nodes))
