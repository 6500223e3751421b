"""What a format reader hands back for one file, before includes are merged (format independent)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

from .diagnostics import Diagnostic, Location

# Tag given to a node that could not be read at all. It stands in for the node so that its parent
# still counts a child (no knock-on "composite has no children" errors); validation skips it.
INVALID_TAG = "_InvalidNode"

# XML names we accept for node types and attributes (a safe subset of the XML Name production).
NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")


@dataclass
class TreeDef:
    """One ``<BehaviorTree>`` read from a file, with where its ID was written."""

    tree_id: str
    element: ET.Element
    location: Location


@dataclass
class FileContent:
    """The trees, includes and main-tree choice of one file.

    ``fatal`` means the file could not be read as a whole (syntax error, unreadable), so nothing in it
    can be trusted; other diagnostics are local to one node and the rest of the file is still usable.
    """

    path: str
    trees: list[TreeDef] = field(default_factory=list)
    includes: list[tuple[str, Location]] = field(default_factory=list)
    main_tree: tuple[str, Location] | None = None
    diagnostics: list[Diagnostic] = field(default_factory=list)
    fatal: bool = False

    def error(self, loc: Location, message: str, hint: str = "") -> None:
        """Record a problem that affects one node only."""
        self.diagnostics.append(Diagnostic.at(loc, message, hint))

    def fail(self, loc: Location, message: str, hint: str = "") -> FileContent:
        """Record a problem that makes the whole file unusable, and return self for ``return`` chaining."""
        self.error(loc, message, hint)
        self.fatal = True
        return self
