"""Load a tree file and everything it includes into one :class:`TreeDocument`.

Format readers (YAML, XML) each read a single file; this module follows includes (relative to the
including file, loading each file once and reporting cycles), merges the trees and settles which
tree is the main one.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

from .content import FileContent, TreeDef
from .diagnostics import Diagnostic, Location, TreeFileError
from .document import BTCPP_FORMAT, MAIN_TREE_ATTR, SourceMap, TreeDocument
from .text import SourceDecodeError, read_text
from .xml_reader import XmlReader
from .yaml_reader import YamlReader

YAML_SUFFIXES = (".yaml", ".yml")
XML_SUFFIXES = (".xml",)


class _DocumentLoader:
    """Accumulates trees and diagnostics over a main file and its includes."""

    def __init__(self, robots: Sequence[str], search_paths: Sequence[str | os.PathLike[str]] = ()) -> None:
        self.robots = list(robots)
        self.search_paths = [os.fspath(p) for p in search_paths]
        self.source = SourceMap()
        self.diagnostics: list[Diagnostic] = []
        self.fatal = False
        self.trees: dict[str, TreeDef] = {}
        self.files: list[str] = []
        self._stack: list[tuple[Path, str]] = []  # (resolved, shown) of files being loaded
        self._done: set[Path] = set()

    def load(self, path: str, via: Location | None) -> FileContent | None:
        """Read *path* (reached through the include at *via*, if any) and, recursively, its includes."""
        resolved = Path(path).resolve()
        if any(resolved == p for p, _ in self._stack):
            chain = [shown for _, shown in self._stack] + [path]
            start = next(i for i, (p, _) in enumerate(self._stack) if p == resolved)
            assert via is not None
            self.diagnostics.append(Diagnostic.at(
                via, f"include cycle: {' -> '.join(chain[start:])}", "a file cannot include itself, even indirectly"
            ))
            return None
        if resolved in self._done:  # diamond includes: each file's trees are added once
            return None
        content = self._read(path, via)
        self.diagnostics.extend(content.diagnostics)
        self.fatal |= content.fatal
        if content.fatal:
            return content
        self.files.append(path)
        for tree in content.trees:
            first = self.trees.get(tree.tree_id)
            if first is not None:
                self.diagnostics.append(Diagnostic.at(
                    tree.location, f"tree '{tree.tree_id}' is defined twice", f"first defined at {first.location}"
                ))
                continue
            self.trees[tree.tree_id] = tree
        self._stack.append((resolved, path))
        base = os.path.dirname(path)
        for target, loc in content.includes:
            self.load(self._resolve_include(target, base), loc)
        self._stack.pop()
        self._done.add(resolved)
        return content

    def _resolve_include(self, target: str, base: str) -> str:
        """An include path: absolute, else relative to the including file, else in a search path.

        When no candidate exists the relative path is returned, so the error names what was written.
        """
        if os.path.isabs(target):
            return target
        relative = os.path.normpath(os.path.join(base, target))
        if os.path.exists(relative):
            return relative
        for directory in self.search_paths:
            candidate = os.path.normpath(os.path.join(directory, target))
            if os.path.exists(candidate):
                return candidate
        return relative

    def _read(self, path: str, via: Location | None) -> FileContent:
        where = via or Location(path, 1, 1)
        content = FileContent(path)
        suffix = Path(path).suffix.lower()
        if suffix not in YAML_SUFFIXES + XML_SUFFIXES:
            return content.fail(where, f"'{path}' is not a tree file", "use a .yaml, .yml or .xml file")
        try:
            text = read_text(path)
        except SourceDecodeError as e:
            return content.fail(e.location, e.reason, "save the file as UTF-8 text")
        except (OSError, UnicodeDecodeError) as e:
            reason = e.strerror if isinstance(e, OSError) and e.strerror else str(e)
            return content.fail(where, f"cannot read '{path}': {reason}")
        if suffix in XML_SUFFIXES:
            return XmlReader(path, text, self.source).read()
        return YamlReader(path, text, self.robots, self.source).read()


def _main_tree(main: FileContent, loader: _DocumentLoader) -> tuple[str, Location] | None:
    """The tree to execute: as named, or the main file's only tree; ambiguity is a diagnostic."""
    if main.main_tree is not None:
        return main.main_tree
    own = [t for t in main.trees if loader.trees.get(t.tree_id) is t]
    if len(own) == 1:
        return own[0].tree_id, own[0].location
    ids = ", ".join(t.tree_id for t in own) or "none"
    loader.diagnostics.append(Diagnostic(
        main.path, 1, 1, f"no main tree: this file defines {len(own)} trees ({ids})",
        "set `main_tree_to_execute:` to one of them",
    ))
    return None


def parse_tree_file(
    path: str | os.PathLike[str], robots: Sequence[str] = (), search_paths: Sequence[str | os.PathLike[str]] = (),
) -> TreeDocument:
    """Read a YAML or BT.CPP v4 XML tree file, with its includes, into a :class:`TreeDocument`.

    Includes are looked up relative to the including file first, then in each of *search_paths*.

    Raises :class:`TreeFileError` when a file cannot be read at all (missing, syntax error); problems
    confined to single nodes are kept in ``doc.diagnostics`` so :func:`validate` can report them with
    everything else.
    """
    shown = os.fspath(path)
    loader = _DocumentLoader(robots, search_paths)
    main = loader.load(shown, None)
    if loader.fatal or main is None:
        raise TreeFileError(loader.diagnostics)
    root = ET.Element("root", {"BTCPP_format": BTCPP_FORMAT})
    loader.source.set_node(root, Location(shown, 1, 1))
    chosen = _main_tree(main, loader)
    if chosen is not None:
        root.set(MAIN_TREE_ATTR, chosen[0])
        loader.source.set_attr(root, MAIN_TREE_ATTR, chosen[1])
    root.extend(tree.element for tree in loader.trees.values())
    return TreeDocument(
        path=shown, root=root, source=loader.source, robots=list(robots), files=loader.files,
        diagnostics=loader.diagnostics,
    )
