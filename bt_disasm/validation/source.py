"""Input files as plain data with the position of every key and value, for errors at FILE:LINE:COL.

Why not ``yaml.safe_load``: it keeps no positions and silently merges a key given twice. This composes PyYAML's
node graph (with the tree reader's loader, :mod:`bt_disasm.treefile.yaml_reader`) and builds the plain data from
it, recording where each value and each key was written, so that a schema or geometry check can point at the
line of the field it rejects. The same UTF-8 check serves every input file (tree files too): an invalid byte is
reported at its own line and column.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from ..treefile.diagnostics import Diagnostic, Location
from ..treefile.text import SourceDecodeError, read_text
from ..treefile.yaml_reader import _MarkedLoader

Path_ = tuple  # a path into the data: ("robots", 0, "base_xyz")


@dataclass
class Source:
    """One file's data with positions: ``values[path]`` where the value was written, ``keys[path]`` its key."""

    name: str
    data: Any = None
    values: dict[Path_, Location] = field(default_factory=dict)
    keys: dict[Path_, Location] = field(default_factory=dict)
    errors: list[Diagnostic] = field(default_factory=list)
    fatal: bool = False  # unreadable, not UTF-8 or not YAML: there is no data to check further

    def at(self, path: Path_, key: bool = False) -> Location:
        """Where ``path`` was written (its key when ``key``), else the nearest enclosing entry, else line 1."""
        path = tuple(path)
        while True:
            loc = (self.keys.get(path) if key else None) or self.values.get(path)
            if loc is not None:
                return loc
            if not path:
                return Location(self.name, 1, 1)
            path, key = path[:-1], False

    def error(self, path: Path_, message: str, hint: str = "", key: bool = False) -> None:
        self.errors.append(Diagnostic.at(self.at(path, key), message, hint))


def parse_yaml(text: str, name: str) -> Source:
    """Plain data of a YAML text with positions; syntax errors and duplicate keys go to ``errors``."""
    src = Source(name)
    try:
        loader = _MarkedLoader(text)
        top = loader.get_single_node()
    except yaml.reader.ReaderError as e:
        line = text.count("\n", 0, e.position) + 1
        col = e.position - (text.rfind("\n", 0, e.position) + 1) + 1
        src.errors.append(Diagnostic(name, line, col, f"character U+{e.character:04X} is not allowed in YAML",
                                     "remove control characters from the file"))
        src.fatal = True
        return src
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        what = e.problem or e.context or "malformed YAML"
        if e.context and e.problem:
            what += f" ({e.context})"
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        src.errors.append(Diagnostic(name, line, col, f"YAML syntax error: {what}"))
        src.fatal = True
        return src
    except yaml.YAMLError as e:
        src.errors.append(Diagnostic(name, 1, 1, f"YAML error: {e}"))
        src.fatal = True
        return src
    if top is not None:
        src.data = _Builder(src, loader).build(top, ())
    return src


def load_source(path: Path | str, name: str | None = None) -> Source:
    """Read and parse one YAML file; an unreadable or non-UTF-8 file is one error in ``errors``."""
    name = name or str(path)
    try:
        text = read_text(path, name)
    except SourceDecodeError as e:
        src = Source(name)
        src.errors.append(Diagnostic.at(e.location, e.reason, "save the file as UTF-8 text"))
        src.fatal = True
        return src
    except OSError as e:
        src = Source(name)
        reason = e.strerror or str(e)
        hint = "name a file, not a folder" if Path(path).is_dir() else ""
        src.errors.append(Diagnostic(name, 1, 1, f"cannot read the file: {reason}", hint))
        src.fatal = True
        return src
    return parse_yaml(text, name)


class _Builder:
    def __init__(self, src: Source, loader: _MarkedLoader) -> None:
        self.src, self.loader = src, loader

    def loc(self, node: Node) -> Location:
        return Location(self.src.name, node.start_mark.line + 1, node.start_mark.column + 1)

    def build(self, node: Node, path: Path_) -> Any:
        self.src.values[path] = self.loc(node)
        if isinstance(node, MappingNode):
            out: dict[Any, Any] = {}
            first: dict[Any, Location] = {}
            for knode, vnode in node.value:
                if not isinstance(knode, ScalarNode):
                    self.src.errors.append(Diagnostic.at(self.loc(knode), "mapping keys must be plain names"))
                    continue
                key = self.scalar(knode)
                if not isinstance(key, (str, int, float, bool)) or key is None:
                    key = knode.value
                if key in first:
                    self.src.errors.append(Diagnostic.at(self.loc(knode), f"duplicate key '{knode.value}'",
                                                         f"first given at line {first[key].line}"))
                    continue
                first[key] = self.loc(knode)
                self.src.keys[(*path, key)] = self.loc(knode)
                out[key] = self.build(vnode, (*path, key))
            return out
        if isinstance(node, SequenceNode):
            return [self.build(item, (*path, i)) for i, item in enumerate(node.value)]
        return self.scalar(node)

    def scalar(self, node: ScalarNode) -> Any:
        try:
            return self.loader.construct_object(node)
        except yaml.YAMLError:
            return node.value
