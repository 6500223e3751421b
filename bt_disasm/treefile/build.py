"""Build py_trees trees from a :class:`TreeDocument` with py_trees' own XML builder, and export XML.

Building goes through exactly the calls ``parse_behaviour_tree_xml`` makes (index, top-level
remapping, recursive build, duplicate-name check), so a YAML tree behaves precisely like the XML that
:func:`to_xml` writes for it.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from typing import Any

import py_trees
from py_trees.parsers.behaviour_tree_xml import build_bt_index, build_subtree_remapping, build_tree_from_xml
from py_trees.ports_utils import NOOP_LOGGER, PortsLogger

from .btcpp import ExportError, export_root, lower_for_build
from .diagnostics import Diagnostic, TreeFileError
from .document import TreeDocument
from .parameters import apply_overrides
from .reader import parse_tree_file
from .validate import tree_keys, validate, with_builtins
from .yieldguard import add_yield_guards


def build_tree(
    doc: TreeDocument, registry: Mapping[str, Any], logger: PortsLogger | None = None,
    overrides: Mapping[str, str] | None = None,
) -> py_trees.behaviour.Behaviour:
    """Validate *doc*, then build its main tree; raises :class:`TreeFileError` listing every problem.

    ``registry`` maps tags to PortsMixin classes (or ``functools.partial`` of them), as for py_trees'
    ``parse_behaviour_tree_xml``. ``overrides`` sets tree parameters first (``{"name": "value"}`` for
    the main tree's ``_ports``, ``{"Tree.name": ...}`` for another tree's; see :mod:`.parameters`). A tree
    for several robots with no ``YieldRequested`` first gets the default yield guard round each robot's
    subtree (:mod:`.yieldguard`; ``doc.yield_guarded`` names the robots).
    """
    add_yield_guards(doc, registry)
    errors = apply_overrides(doc, overrides) if overrides else []
    errors += validate(doc, registry)
    if errors:
        raise TreeFileError(errors)
    logger = logger or NOOP_LOGGER
    main_id = doc.main_tree_id
    assert main_id is not None  # validate() reports a missing main tree
    where = doc.location(doc.trees[main_id])
    trees = doc.trees
    bt_index = build_bt_index(lower_for_build(doc.root, lambda tree_id: tree_keys(trees[tree_id])))
    bt_elem = bt_index[main_id]
    try:
        remapping_table = build_subtree_remapping(bt_elem, bt_index, {}, "/", logger)
        tree = build_tree_from_xml(
            bt_elem,
            remapping_table=remapping_table,
            node_registry=with_builtins(registry),
            bt_index=bt_index,
            logger=logger,
            subtree_namespace="/",
            parent_names_str="",
        )
    except Exception as e:  # a problem validation did not foresee: still report it as a tree-file error
        raise TreeFileError([Diagnostic.at(where, f"py_trees could not build tree '{main_id}': {e}")]) from e
    # The same consistency check parse_behaviour_tree_xml runs (validation predicts it with line numbers).
    seen: set[str] = set()
    for node in tree.iterate():
        if node.name in seen:
            raise TreeFileError([Diagnostic.at(
                where, f"duplicate node name '{node.name}'", "assign explicit names to parent nodes"
            )])
        seen.add(node.name)
    return tree


def load_tree(
    path: str | os.PathLike[str], robots: Sequence[str], registry: Mapping[str, Any],
    logger: PortsLogger | None = None, overrides: Mapping[str, str] | None = None,
    search_paths: Sequence[str | os.PathLike[str]] = (),
) -> py_trees.behaviour.Behaviour:
    """Parse a tree file (YAML or XML) and build its main tree, with parameter ``overrides`` applied."""
    return build_tree(parse_tree_file(path, robots, search_paths), registry, logger, overrides)


def btcpp_root(doc: TreeDocument) -> ET.Element:
    """The document's ``<root>`` in BehaviorTree.CPP v4's own vocabulary (py_trees' names rewritten).

    Raises :class:`TreeFileError` if the file had nodes that could not be read, or a node has no faithful
    BT.CPP spelling.
    """
    if doc.diagnostics:
        raise TreeFileError(doc.diagnostics)
    try:
        return export_root(doc.root)
    except ExportError as e:
        raise TreeFileError([Diagnostic.at(doc.location(e.elem), str(e))]) from None


def to_xml(doc: TreeDocument) -> str:
    """The document as pretty BehaviorTree.CPP v4 XML (includes inlined, PerRobot expanded, BT.CPP's names).

    Raises :class:`TreeFileError` as :func:`btcpp_root` does.
    """
    root = btcpp_root(doc)
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
