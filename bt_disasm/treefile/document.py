"""The in-memory form of a tree file: a BehaviorTree.CPP v4 XML element tree plus a source map.

Whatever the input format (YAML or XML), a loaded file becomes the XML document BT.CPP would read, so
that building, validating and exporting all work on one representation, and py_trees' own XML builder
can consume it unchanged. The source map remembers where each element and attribute came from.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Any

from .diagnostics import Diagnostic, Location

BTCPP_FORMAT = "4"
MAIN_TREE_ATTR = "main_tree_to_execute"


class SourceMap:
    """Maps XML elements (and their attributes) back to the file position they were read from."""

    def __init__(self) -> None:
        self._nodes: dict[ET.Element, Location] = {}
        self._attrs: dict[tuple[ET.Element, str], Location] = {}
        self._generated: set[tuple[ET.Element, str]] = set()
        self._invalid: set[tuple[ET.Element, str]] = set()

    def set_node(self, elem: ET.Element, loc: Location) -> None:
        """Record where *elem* was written."""
        self._nodes[elem] = loc

    def set_attr(self, elem: ET.Element, attr: str, loc: Location, generated: bool = False) -> None:
        """Record where attribute *attr* of *elem* was written; *generated* marks loader-made ones."""
        self._attrs[(elem, attr)] = loc
        if generated:
            self._generated.add((elem, attr))

    def node(self, elem: ET.Element) -> Location:
        """Position of *elem* (``?:0:0`` for elements the loader made up without a source)."""
        return self._nodes.get(elem, Location("?", 0, 0))

    def attr(self, elem: ET.Element, attr: str) -> Location:
        """Position of attribute *attr*, falling back to its element (XML input has no attribute positions)."""
        return self._attrs.get((elem, attr)) or self.node(elem)

    def mark_invalid(self, elem: ET.Element, attr: str) -> None:
        """Remember that *attr* was written but could not be read (already reported): it counts as set."""
        self._invalid.add((elem, attr))

    def is_written(self, elem: ET.Element, attr: str) -> bool:
        """Whether the file sets *attr* on *elem*, validly or not (so "missing" would be a knock-on error)."""
        return attr in elem.attrib or (elem, attr) in self._invalid

    def is_generated(self, elem: ET.Element, attr: str) -> bool:
        """Whether the loader added *attr* itself (e.g. ``robot`` on a ``PerRobot`` expansion)."""
        return (elem, attr) in self._generated


@dataclass
class TreeDocument:
    """A parsed tree file with everything it includes merged in, ready to validate, build or export.

    ``root`` is ``<root BTCPP_format="4" main_tree_to_execute="...">`` holding one ``<BehaviorTree>``
    per tree (included files inlined, ``PerRobot`` expanded). ``diagnostics`` holds the problems found
    while reading (malformed nodes and the like); :func:`validate` reports them together with its own.
    """

    path: str
    root: ET.Element
    source: SourceMap
    robots: list[str]
    files: list[str] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    # (tree ID, port) -> the parameters.Override that set it from the command line
    overrides: dict[tuple[str, str], Any] = field(default_factory=dict)
    # robots whose subtree the loader wrapped in the default yield guard (.yieldguard)
    yield_guarded: list[str] = field(default_factory=list)

    @property
    def main_tree_id(self) -> str | None:
        """ID of the tree to execute, if the file names one (or has only one tree)."""
        return self.root.attrib.get(MAIN_TREE_ATTR)

    @property
    def trees(self) -> dict[str, ET.Element]:
        """``{ID: <BehaviorTree>}`` for every tree in the document (same as py_trees' ``build_bt_index``)."""
        return {bt.attrib["ID"]: bt for bt in self.root.findall("BehaviorTree") if "ID" in bt.attrib}

    def location(self, elem: ET.Element, attr: str | None = None) -> Location:
        """Source position of *elem* or of one of its attributes."""
        return self.source.node(elem) if attr is None else self.source.attr(elem, attr)
