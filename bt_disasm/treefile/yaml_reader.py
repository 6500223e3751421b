"""Read the YAML tree format into BehaviorTree.CPP v4 XML elements, recording line/column of everything.

The reader works on PyYAML's composed node graph rather than on constructed Python objects, because
only the nodes carry marks (positions); it also lets us catch duplicate keys, which plain
``yaml.safe_load`` silently merges. The format itself is documented in :mod:`bt_disasm.treefile`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from .content import INVALID_TAG, NAME_RE, FileContent, TreeDef
from .diagnostics import Location, did_you_mean
from .document import SourceMap

TOP_LEVEL_KEYS = ("main_tree_to_execute", "include", "trees")
PORTS_KEY = "_ports"
CHILDREN_KEY = "children"
CHILD_KEY = "child"
PER_ROBOT = "PerRobot"
# Attributes PerRobot fills in itself on every SubTree it expands to.
PER_ROBOT_RESERVED = ("name", "robot")
_STR_TAG = "tag:yaml.org,2002:str"


class _MarkedLoader(yaml.SafeLoader):
    """A SafeLoader used only to compose the node graph (which keeps marks) and to construct scalars."""


def check_robot_names(robots: Sequence[str]) -> list[str]:
    """Return the problems with a robot list: names become py_trees node names and blackboard namespaces."""
    problems = []
    for robot in robots:
        if not isinstance(robot, str) or not NAME_RE.match(robot) or "." in robot:
            problems.append(
                f"robot name {robot!r} cannot name a subtree: use letters, digits, '_' or '-' "
                "('.' separates py_trees node names, '/' blackboard namespaces)"
            )
    duplicates = sorted({r for r in robots if list(robots).count(r) > 1})
    if duplicates:
        problems.append(f"robot names must be unique, repeated: {', '.join(map(str, duplicates))}")
    return problems


class YamlReader:
    """Converts one YAML tree file; node positions go to the shared :class:`SourceMap`."""

    def __init__(self, path: str, text: str, robots: Sequence[str], source: SourceMap) -> None:
        self.path = path
        self.text = text
        self.robots = list(robots)
        self.source = source
        self.content = FileContent(path)
        self._loader: _MarkedLoader | None = None

    # -- helpers --------------------------------------------------------------------------------
    def _loc(self, node: Node) -> Location:
        mark = node.start_mark
        return Location(self.path, mark.line + 1, mark.column + 1)

    def _error(self, node: Node | Location, message: str, hint: str = "") -> None:
        loc = node if isinstance(node, Location) else self._loc(node)
        self.content.error(loc, message, hint)

    def _pairs(self, node: MappingNode) -> list[tuple[ScalarNode, Node]]:
        """Key/value pairs of a mapping; non-scalar and repeated keys are reported and skipped."""
        seen: dict[str, ScalarNode] = {}
        pairs = []
        for key, value in node.value:
            if not isinstance(key, ScalarNode):
                self._error(key, "mapping keys must be plain names")
                continue
            if key.value in seen:
                first = self._loc(seen[key.value])
                self._error(key, f"duplicate key '{key.value}'", f"first given at line {first.line}")
                continue
            seen[key.value] = key
            pairs.append((key, value))
        return pairs

    def _scalar_text(self, node: ScalarNode) -> str | None:
        """The XML attribute string for a YAML scalar (``None`` for null); bools become true/false."""
        assert self._loader is not None
        try:
            value = self._loader.construct_object(node)
        except yaml.YAMLError:
            return str(node.value)
        if value is None:
            return None
        if isinstance(value, bool):
            return "true" if value else "false"
        if isinstance(value, (int, float, str)):
            return str(value)
        return str(node.value)  # dates and other exotic scalars: keep what was written

    @staticmethod
    def _is_null(node: Node | None) -> bool:
        return node is None or (isinstance(node, ScalarNode) and node.tag == "tag:yaml.org,2002:null")

    def _placeholder(self, loc: Location) -> ET.Element:
        elem = ET.Element(INVALID_TAG)
        self.source.set_node(elem, loc)
        return elem

    # -- entry point ----------------------------------------------------------------------------
    def read(self) -> FileContent:
        """Parse the file; YAML syntax errors are fatal, malformed nodes are not."""
        start = Location(self.path, 1, 1)
        try:
            self._loader = _MarkedLoader(self.text)  # checks the characters: may raise ReaderError
            top = self._loader.get_single_node()
        except yaml.reader.ReaderError as e:
            line = self.text.count("\n", 0, e.position) + 1
            col = e.position - (self.text.rfind("\n", 0, e.position) + 1) + 1
            return self.content.fail(Location(self.path, line, col),
                                     f"YAML syntax error: character U+{e.character:04X} is not allowed in YAML",
                                     "remove control characters from the file")
        except yaml.MarkedYAMLError as e:
            mark = e.problem_mark or e.context_mark
            loc = Location(self.path, mark.line + 1, mark.column + 1) if mark else start
            what = e.problem or e.context or "malformed YAML"
            if e.context and e.problem:
                what += f" ({e.context})"
            return self.content.fail(loc, f"YAML syntax error: {what}")
        except yaml.YAMLError as e:
            return self.content.fail(start, f"YAML error: {e}")
        if top is None:
            return self.content.fail(start, "the tree file is empty", "it needs at least a `trees:` mapping")
        if not isinstance(top, MappingNode):
            return self.content.fail(
                self._loc(top), "the top level of a tree file must be a mapping", "start with `trees:`"
            )
        seen_trees = False
        for key, value in self._pairs(top):
            if key.value == "main_tree_to_execute":
                self._read_main(value)
            elif key.value == "include":
                self._read_includes(value)
            elif key.value == "trees":
                seen_trees = True
                self._read_trees(value)
            else:
                self._error(key, f"unknown top-level key '{key.value}'", did_you_mean(key.value, TOP_LEVEL_KEYS))
        if not seen_trees and not self.content.includes:
            self._error(start, "the file defines no trees", "add a `trees:` mapping of tree ID -> root node")
        return self.content

    # -- top-level sections ---------------------------------------------------------------------
    def _read_main(self, node: Node) -> None:
        text = self._scalar_text(node) if isinstance(node, ScalarNode) else None
        if not text:
            self._error(node, "main_tree_to_execute must be the ID of a tree")
            return
        self.content.main_tree = (text, self._loc(node))

    def _read_includes(self, node: Node) -> None:
        items = node.value if isinstance(node, SequenceNode) else [node]
        for item in items:
            text = self._scalar_text(item) if isinstance(item, ScalarNode) else None
            if not text:
                self._error(item, "include entries must be file paths (relative to this file)")
                continue
            self.content.includes.append((text, self._loc(item)))

    def _read_trees(self, node: Node) -> None:
        if not isinstance(node, MappingNode):
            self._error(node, "`trees` must be a mapping of tree ID -> root node")
            return
        for key, body in self._pairs(node):
            loc = self._loc(key)
            bt = ET.Element("BehaviorTree", {"ID": key.value})
            self.source.set_node(bt, loc)
            self.source.set_attr(bt, "ID", loc)
            bt.extend(self._read_tree_body(bt, loc, body))
            self.content.trees.append(TreeDef(key.value, bt, loc))

    def _read_tree_body(self, bt: ET.Element, loc: Location, body: Node) -> list[ET.Element]:
        """A tree body is a node, optionally with a `_ports` mapping beside the node type key."""
        tree_id = bt.attrib["ID"]
        if isinstance(body, ScalarNode) and not self._is_null(body):
            return self._nodes(body)
        if not isinstance(body, MappingNode):
            self._error(loc, f"tree '{tree_id}' has no root node", "give it one node, e.g. `Sequence: {...}`")
            return [self._placeholder(loc)]
        node_pairs = []
        for key, value in self._pairs(body):
            if key.value == PORTS_KEY:
                self._read_tree_ports(bt, value)
            else:
                node_pairs.append((key, value))
        if len(node_pairs) != 1:
            found = ", ".join(k.value for k, _ in node_pairs) or "none"
            self._error(
                loc,
                f"tree '{tree_id}' must have exactly one root node, found {len(node_pairs)} ({found})",
                "wrap several nodes in a Sequence" if node_pairs else "add a root node, e.g. `Sequence:`",
            )
            return [self._placeholder(loc)]
        key, value = node_pairs[0]
        return self._make_node(key.value, key, value)

    def _read_tree_ports(self, bt: ET.Element, node: Node) -> None:
        """`_ports` become attributes of <BehaviorTree>: default values for the tree's ports."""
        if not isinstance(node, MappingNode):
            self._error(node, f"`{PORTS_KEY}` of tree '{bt.attrib['ID']}' must be a mapping of port -> default value")
            return
        for key, value in self._pairs(node):
            if key.value in ("ID", "name"):
                self._error(key, f"'{key.value}' cannot be a tree port", "py_trees reserves ID and name")
                continue
            self._set_attribute(bt, key, value)

    # -- nodes ------------------------------------------------------------------------------------
    def _nodes(self, node: Node) -> list[ET.Element]:
        """Elements for one node entry (a list, because PerRobot expands to one SubTree per robot)."""
        if isinstance(node, ScalarNode) and node.tag == _STR_TAG and node.value:
            return self._make_node(node.value, node, None)
        if isinstance(node, MappingNode):
            pairs = self._pairs(node)
            if len(pairs) == 1:
                key, value = pairs[0]
                return self._make_node(key.value, key, value)
            keys = [k.value for k, _ in pairs]
            hint = "a node is `Type: {attributes}` with exactly one key"
            if {CHILDREN_KEY, CHILD_KEY, "name"} & set(keys):
                hint += "; indent the attributes under the node type"
            self._error(node, f"a node must have exactly one key (its type), found {len(keys)}: {', '.join(keys)}", hint)
            return [self._placeholder(self._loc(node))]
        if isinstance(node, SequenceNode):
            self._error(node, "expected a node, found a list", "children go in a `children:` list of a composite")
        elif self._is_null(node):
            self._error(node, "expected a node, found nothing")
        else:
            self._error(node, f"expected a node type name, found {node.value!r}")
        return [self._placeholder(self._loc(node))]

    def _make_node(self, type_name: str, key: ScalarNode, attrs: Node | None) -> list[ET.Element]:
        loc = self._loc(key)
        if not NAME_RE.match(type_name):
            self._error(key, f"'{type_name}' is not a valid node type name")
            return [self._placeholder(loc)]
        elem = ET.Element(type_name)
        self.source.set_node(elem, loc)
        if not self._is_null(attrs):
            if isinstance(attrs, MappingNode):
                self._read_attributes(elem, type_name, attrs)
            else:
                self._error(
                    attrs,
                    f"the attributes of '{type_name}' must be a mapping",
                    f"write `- {type_name}` for no attributes, or `{type_name}: {{port: value}}`",
                )
        if type_name == PER_ROBOT:
            return self._expand_per_robot(elem, loc)
        return [elem]

    def _read_attributes(self, elem: ET.Element, type_name: str, attrs: MappingNode) -> None:
        pairs = self._pairs(attrs)
        keys = {k.value for k, _ in pairs}
        if {CHILD_KEY, CHILDREN_KEY} <= keys:
            self._error(attrs, f"'{type_name}' has both `child` and `children`", "use one of them")
        for key, value in pairs:
            name = key.value
            if name == CHILDREN_KEY:
                if isinstance(value, SequenceNode):
                    for item in value.value:
                        elem.extend(self._nodes(item))
                elif not self._is_null(value):
                    self._error(value, "`children` must be a list of nodes", "use `child:` for a single node")
            elif name == CHILD_KEY:
                # A list under `child` is kept as several children: the decorator check then says why.
                items = value.value if isinstance(value, SequenceNode) else [value]
                for item in items:
                    elem.extend(self._nodes(item))
            else:
                self._set_attribute(elem, key, value)

    def _set_attribute(self, elem: ET.Element, key: ScalarNode, value: Node) -> None:
        name = key.value
        if not NAME_RE.match(name):
            self._error(key, f"'{name}' is not a valid attribute name")
            return
        if not isinstance(value, ScalarNode):
            self._error(value, f"attribute '{name}' must be a single value, not a list or mapping",
                        "XML attributes are strings; ports take one value or a {key}")
            self.source.mark_invalid(elem, name)
            return
        text = self._scalar_text(value)
        if text is None:
            self._error(value, f"attribute '{name}' has no value", "write '' for an empty string")
            self.source.mark_invalid(elem, name)
            return
        elem.set(name, text)
        self.source.set_attr(elem, name, self._loc(key))

    def _expand_per_robot(self, elem: ET.Element, loc: Location) -> list[ET.Element]:
        """``PerRobot: {ID: T, ...}`` -> one ``<SubTree ID="T" name=R robot=R .../>`` per robot R."""
        ok = True
        if not elem.get("ID"):
            self._error(loc, "PerRobot needs `ID`: the tree to run once per robot")
            ok = False
        for reserved in PER_ROBOT_RESERVED:
            if reserved in elem.attrib:
                self._error(self.source.attr(elem, reserved),
                            f"PerRobot sets `{reserved}` itself (to the robot name)", f"remove `{reserved}`")
                ok = False
        if len(elem):
            self._error(loc, "PerRobot takes no children", "its tree is given by `ID`")
            ok = False
        if not self.robots:
            self._error(loc, "PerRobot needs the robot list, but the loader was given no robots")
            ok = False
        for problem in check_robot_names(self.robots):
            self._error(loc, problem)
            ok = False
        if not ok:
            return [self._placeholder(loc)]
        expanded = []
        for robot in self.robots:
            sub = ET.Element("SubTree", {"ID": elem.attrib["ID"], "name": robot, "robot": robot})
            self.source.set_node(sub, loc)
            self.source.set_attr(sub, "ID", self.source.attr(elem, "ID"))
            for reserved in PER_ROBOT_RESERVED:
                self.source.set_attr(sub, reserved, loc, generated=True)
            for name, value in elem.attrib.items():
                if name != "ID":
                    sub.set(name, value)
                    self.source.set_attr(sub, name, self.source.attr(elem, name))
            expanded.append(sub)
        return expanded
