"""Checks on a :class:`TreeDocument` that run before anything is built.

py_trees' builder stops at the first problem, often with a bare KeyError or assertion and no hint of
where in the file it was; these checks find every problem we can foresee, each with its position.
Each check is a small method on :class:`_Validator`, so adding one means adding a method.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from typing import Any

from py_trees.parsers.behaviour_tree_xml import is_key
from py_trees.ports import CONST_PREFIX, DOT_REPLACEMENT

from .btcpp import AUTOREMAP, BTCPP_BUILTINS, METADATA_ATTRIBUTES, SCRIPT_ATTRIBUTES
from .builtin_nodes import BUILTIN_NODES
from .diagnostics import Diagnostic, Location, did_you_mean, sorted_diagnostics
from .document import MAIN_TREE_ATTR, TreeDocument
from .yieldguard import YIELD_NODE, has_yield_node
from .nodes import (
    COMPOSITE_ATTRIBUTES,
    PARALLEL_POLICIES,
    NodeKind,
    NodeSpec,
    classify,
    constructor_params,
    known_tags,
    literal_problem,
    port_literal_problem,
    port_type,
    takes_python_object,
)

SUBTREE_OWN_ATTRIBUTES = ("ID", "name")
SUBTREE_NAME_RE = re.compile(r"^[A-Za-z0-9_\-]+$")


def validate(doc: TreeDocument, registry: Mapping[str, Any]) -> list[Diagnostic]:
    """Return every problem in *doc* (reading problems included), sorted by position; ``[]`` if none."""
    return _Validator(doc, with_builtins(registry)).run()


def with_builtins(registry: Mapping[str, Any]) -> dict[str, Any]:
    """*registry* plus the node types every file may use (BT.CPP's built-ins, SimTimeout, Compare); the
    registry's own entries win, as in py_trees."""
    return {**BUILTIN_NODES, **registry}


def tree_keys(bt: ET.Element) -> set[str]:
    """Port names of a ``<BehaviorTree>``: its declared ports plus every ``{key}`` its nodes refer to."""
    used = {a for a in bt.attrib if a != "ID" and a not in METADATA_ATTRIBUTES}
    for elem in bt.iter():
        if elem is bt:
            continue
        for value in elem.attrib.values():
            try:
                match = is_key(value)
            except ValueError:
                continue
            if match:
                used.add(match.group(1))
    return used


def _special_attribute_hint(attr: str) -> str:
    if attr in SCRIPT_ATTRIBUTES:
        return "BT.CPP's scripted pre/post conditions are not supported (see docs/trees.md)"
    return ""


class _Validator:
    """One validation pass over a document; collects diagnostics instead of stopping at the first."""

    def __init__(self, doc: TreeDocument, registry: Mapping[str, Any]) -> None:
        self.doc = doc
        self.registry = registry
        self.trees = doc.trees
        self.errors: list[Diagnostic] = list(doc.diagnostics)
        self._used_keys: dict[str, set[str]] = {}
        self._param_uses: dict[tuple[str, str], list[tuple[str, Any, bool, Location]]] = {}

    def error(self, loc: Location, message: str, hint: str = "") -> None:
        self.errors.append(Diagnostic.at(loc, message, hint))

    def run(self) -> list[Diagnostic]:
        main_ok = self.check_main_tree()
        for bt in self.trees.values():
            self.check_tree(bt)
        acyclic = self.check_subtree_recursion()
        if acyclic:
            self.check_parameter_values()
            self.check_overrides_used()
        self.check_robot_names()
        if main_ok and acyclic:
            self.check_unique_names(self.trees[self.doc.main_tree_id or ""])
        return sorted_diagnostics(self.errors)

    # -- parameters -------------------------------------------------------------------------------
    def parameter_uses(self, tree_id: str, port: str) -> list[tuple[str, Any, bool, Location]]:
        """Where tree port *port* of *tree_id* ends up typed: ``(what, type, is_port, location)``.

        Follows SubTrees that pass the port on (``x: "{port}"``), so a literal given at the top is
        checked against the node that finally reads it. Needs acyclic SubTrees.
        """
        key = (tree_id, port)
        if key in self._param_uses:
            return self._param_uses[key]
        uses: list[tuple[str, Any, bool, Location]] = []
        self._param_uses[key] = uses
        ref = "{" + port + "}"
        for elem in self.trees[tree_id].iter():
            for attr, value in elem.attrib.items():
                if value != ref or attr == "name":
                    continue
                spec = classify(elem.tag, self.registry)
                loc = self.doc.location(elem, attr)
                if spec.kind is NodeKind.SUBTREE and elem.get("ID") in self.trees and attr != "ID":
                    uses.extend(self.parameter_uses(elem.get("ID", ""), attr))
                elif spec.has_ports and spec.cls is not None:
                    inputs = spec.cls.input_ports()  # type: ignore[attr-defined]
                    if attr in inputs:
                        uses.append((f"input port '{attr}' of '{elem.tag}'", port_type(spec.cls, attr), True, loc))
                elif spec.kind is NodeKind.DECORATOR and spec.cls is not None:
                    param = constructor_params(spec.cls).get(attr)
                    if param is not None and not takes_python_object(param.annotation):
                        uses.append((f"argument '{attr}' of '{elem.tag}'", param.annotation, False, loc))
        return uses

    def _check_parameter_value(self, tree_id: str, port: str, value: str, loc: Location, what: str) -> None:
        try:
            if is_key(value):
                return
        except ValueError:
            return  # reported by check_value
        for use, annotation, is_port, use_loc in self.parameter_uses(tree_id, port):
            problem = port_literal_problem(value, annotation) if is_port else literal_problem(value, annotation)
            if problem:
                self.error(loc, f"{what} is used as {use}: {problem}", f"it is used at {use_loc}")
                return

    def check_parameter_values(self) -> None:
        """Literal parameter values (defaults, SubTree arguments, ``--set``) must suit the nodes using them."""
        for tree_id, bt in self.trees.items():
            for port, value in bt.attrib.items():
                if port == "ID":
                    continue
                override = self.doc.overrides.get((tree_id, port))
                what = (f"{override.spelling}: parameter '{port}' of tree '{tree_id}'" if override
                        else f"default '{value}' of parameter '{port}' of tree '{tree_id}'")
                self._check_parameter_value(tree_id, port, value, self.doc.location(bt, port), what)
            for elem in bt.iter():
                if classify(elem.tag, self.registry).kind is not NodeKind.SUBTREE:
                    continue
                target = elem.get("ID", "")
                if target not in self.trees:
                    continue
                for attr, value in elem.attrib.items():
                    if attr in SUBTREE_OWN_ATTRIBUTES:
                        continue
                    self._check_parameter_value(target, attr, value, self.doc.location(elem, attr),
                                                f"value '{value}' passed to port '{attr}' of tree '{target}'")

    def check_overrides_used(self) -> None:
        """A ``--set Tree.port`` whose default no SubTree of that tree uses would silently do nothing."""
        main = self.doc.main_tree_id
        for (tree_id, port), override in self.doc.overrides.items():
            if tree_id == main:
                continue
            calls = [e for bt in self.trees.values() for e in bt.iter()
                     if classify(e.tag, self.registry).kind is NodeKind.SUBTREE and e.get("ID") == tree_id]
            if calls and all(port in e.attrib for e in calls):
                where = self.doc.location(calls[0], port)
                value = calls[0].get(port, "")
                key = is_key(value) if self.check_value(value, where) else None
                hint = (f"set the main tree's parameter instead: --set {key.group(1)}=..." if key and main
                        and key.group(1) in self.trees[main].attrib else f"change the value given at {where}")
                self.error(self.doc.location(self.trees[tree_id], port),
                           f"{override.spelling} has no effect: every SubTree of '{tree_id}' passes '{port}' "
                           f"itself ('{value}' at {where})", hint)

    def check_robot_names(self) -> None:
        """A literal ``robot`` value must be one of the cell's robots (the run would fail at its first tick)."""
        robots = self.doc.robots
        if not robots:
            return
        for bt in self.trees.values():
            for elem in bt.iter():
                value = elem.get("robot")
                if not value or self.doc.source.is_generated(elem, "robot"):
                    continue
                try:
                    if is_key(value):
                        continue
                except ValueError:
                    continue
                if value not in robots:
                    self.error(self.doc.location(elem, "robot"), f"robot '{value}' is not in the cell",
                               did_you_mean(value, robots) or f"the cell's robots: {', '.join(robots)}")

    # -- document level --------------------------------------------------------------------------
    def check_main_tree(self) -> bool:
        main = self.doc.main_tree_id
        if main is None:
            return False  # the reader already said why
        if main not in self.trees:
            self.error(self.doc.location(self.doc.root, MAIN_TREE_ATTR), f"main tree '{main}' is not defined",
                       did_you_mean(main, self.trees) or f"trees: {', '.join(self.trees) or 'none'}")
            return False
        return True

    def check_subtree_recursion(self) -> bool:
        """py_trees expands SubTrees while building, so a tree that contains itself never finishes."""
        graph = {tid: [e for e in bt.iter() if classify(e.tag, self.registry).kind is NodeKind.SUBTREE]
                 for tid, bt in self.trees.items()}
        state: dict[str, str] = {}  # tree ID -> "active" | "done"
        acyclic = True

        def visit(tree_id: str, path: list[str]) -> None:
            nonlocal acyclic
            state[tree_id] = "active"
            for sub in graph[tree_id]:
                target = sub.get("ID", "")
                if target not in self.trees:
                    continue
                if state.get(target) == "active":
                    cycle = path[path.index(target):] + [target]
                    self.error(self.doc.location(sub), f"SubTree recursion: {' -> '.join(cycle)}",
                               "a tree cannot contain itself, even through other trees")
                    acyclic = False
                elif target not in state:
                    visit(target, path + [target])
            state[tree_id] = "done"

        for tree_id in self.trees:
            if tree_id not in state:
                visit(tree_id, [tree_id])
        return acyclic

    def check_unique_names(self, main: ET.Element) -> None:
        """Predict py_trees' node names (parent names joined by '.') and namespaces; both must be unique.

        py_trees refuses duplicate node names after building; here we can say which line. Two SubTrees
        with the same name in one namespace would also silently share all their blackboard keys.
        """
        names: dict[str, Location] = {}
        namespaces: dict[str, Location] = {}

        def walk(elem: ET.Element, prefix: str, namespace: str) -> None:
            spec = classify(elem.tag, self.registry)
            if spec.kind is NodeKind.SUBTREE:
                name, target = elem.get("name"), self.trees.get(elem.get("ID", ""))
                if not name or target is None:
                    return  # unnamed SubTrees get a UUID namespace: nothing can clash
                loc = self.doc.location(elem)
                ns = namespace.rstrip("/") + "/" + name
                if ns in namespaces:
                    self.error(loc, f"two SubTrees use the blackboard namespace '{ns}'",
                               f"the other is at {namespaces[ns]}; give them different names")
                    return
                namespaces[ns] = loc
                walk(target, f"{prefix}.{name}" if prefix else name, ns)
                return
            if elem.tag == "BehaviorTree":
                for child in elem:
                    walk(child, prefix, namespace)
                return
            child_prefix = prefix
            explicit = elem.get("name")
            if explicit and spec.kind is not NodeKind.INVALID:
                full = f"{prefix}.{explicit}" if prefix else explicit
                loc = self.doc.location(elem, "name")
                if full in names:
                    self.error(loc, f"duplicate node name '{full}'",
                               f"also used at {names[full]}; py_trees needs unique names, rename one")
                else:
                    names[full] = loc
                child_prefix = full
            for child in elem:
                walk(child, child_prefix, namespace)

        walk(main, "", "/")

    # -- per tree and per node --------------------------------------------------------------------
    def check_tree(self, bt: ET.Element) -> None:
        roots = list(bt)
        tree_id = bt.get("ID", "")
        if len(roots) != 1:
            self.error(self.doc.location(bt), f"tree '{tree_id}' must have exactly one root node, found {len(roots)}",
                       "wrap them in a Sequence" if roots else "")
        for attr, value in bt.attrib.items():
            if attr != "ID":
                self.check_value(value, self.doc.location(bt, attr))
        for root in roots:
            self.check_node(root, bt)

    def check_node(self, elem: ET.Element, bt: ET.Element) -> None:
        """Check *elem* and its children; *bt* is the enclosing <BehaviorTree>."""
        spec = classify(elem.tag, self.registry)
        loc = self.doc.location(elem)
        children = list(elem)
        self.check_name(elem, spec)
        if spec.problem:
            self.error(loc, spec.problem)
        elif spec.kind is NodeKind.UNKNOWN:
            unsupported = elem.tag in BTCPP_BUILTINS
            self.error(loc, f"{'BT.CPP node' if unsupported else 'unknown node type'} '{elem.tag}'"
                       + (" is not supported by bt-disasm" if unsupported else ""),
                       "docs/trees.md lists BT.CPP's nodes and what they map to" if unsupported else
                       did_you_mean(elem.tag, known_tags(self.registry))
                       or "leaves must be in the registry given to the loader")
        elif spec.kind is NodeKind.SUBTREE:
            self.check_subtree(elem)
        elif spec.kind is not NodeKind.INVALID:
            if spec.has_ports:
                self.check_port_attributes(elem, spec)
            elif spec.kind is NodeKind.COMPOSITE:
                self.check_composite_attributes(elem)
            else:
                self.check_decorator_attributes(elem, spec, bt)
        self.check_child_count(elem, spec, len(children))
        for child in children:
            self.check_node(child, bt)

    def check_name(self, elem: ET.Element, spec: NodeSpec) -> None:
        """Names are literal text: py_trees joins them into node paths and, for SubTrees, namespaces."""
        name = elem.get("name")
        if name is None or self.doc.source.is_generated(elem, "name"):
            return
        loc = self.doc.location(elem, "name")
        if "{" in name or "}" in name:
            self.error(loc, f"node names are literal text, '{name}' looks like a blackboard key",
                       "names cannot come from the blackboard; write a plain name")
        elif spec.kind is NodeKind.SUBTREE and not SUBTREE_NAME_RE.match(name):
            self.error(loc, f"SubTree name '{name}' cannot be a blackboard namespace",
                       "use letters, digits, '_' or '-' ('/' separates namespaces, '.' node names)")

    def check_child_count(self, elem: ET.Element, spec: NodeSpec, count: int) -> None:
        loc = self.doc.location(elem)
        tag = elem.tag
        if spec.kind is NodeKind.DECORATOR and count != 1:
            self.error(loc, f"decorator '{tag}' must have exactly one child, found {count}",
                       "give it one `child:`; wrap several nodes in a Sequence" if count else "add a `child:`")
        elif spec.kind is NodeKind.COMPOSITE and count == 0:
            self.error(loc, f"composite '{tag}' has no children", "add a `children:` list")
        elif spec.kind in (NodeKind.LEAF, NodeKind.SUBTREE) and count and not spec.problem:
            what = "a SubTree" if spec.kind is NodeKind.SUBTREE else f"leaf '{tag}'"
            self.error(loc, f"{what} cannot have children, found {count}")

    # -- attributes -------------------------------------------------------------------------------
    def check_value(self, value: str, loc: Location) -> bool | None:
        """Check a value's `{key}` syntax; True for a key, False for a literal, None if malformed."""
        try:
            match = is_key(value)
        except ValueError:
            self.error(loc, f"malformed blackboard reference '{value}'",
                       "a key is the whole value in one pair of braces, e.g. \"{target}\"")
            return None
        if match is None:
            if CONST_PREFIX in value or DOT_REPLACEMENT in value:
                self.error(loc, f"value '{value}' contains text py_trees reserves for constants")
                return None
            return False
        key = match.group(1)
        if key.startswith(("/", "@")):
            self.error(
                loc, f"root blackboard key '{value}' is not supported",
                f"py_trees' builder would scope it inside the subtree ('<namespace>/{key}'), so it would not be "
                f"shared; bind a tree port instead and pass it down from the main tree, e.g. "
                f"`PerRobot: {{ID: ..., {key.lstrip('/@')}: \"{{{key.lstrip('/@')}}}\"}}`",
            )
            return None
        return True

    def _literal(self, value: str, annotation: Any, loc: Location, what: str) -> None:
        problem = literal_problem(value, annotation)
        if problem:
            self.error(loc, f"{what}: {problem}")

    def check_port_attributes(self, elem: ET.Element, spec: NodeSpec) -> None:
        assert spec.cls is not None
        cls: Any = spec.cls
        inputs, outputs = cls.input_ports(), cls.output_ports()
        params = {n: p for n, p in constructor_params(cls).items() if n not in inputs and n not in outputs}
        tag = elem.tag
        for attr, value in elem.attrib.items():
            if attr == "name" or attr in METADATA_ATTRIBUTES:
                continue
            loc = self.doc.location(elem, attr)
            kind = self.check_value(value, loc)
            if attr in inputs:
                problem = port_literal_problem(value, port_type(cls, attr)) if kind is False else ""
                if problem:
                    self.error(loc, f"input port '{attr}' of '{tag}': {problem}")
            elif attr in outputs:
                if kind is False:
                    self.error(loc, f"output port '{attr}' of '{tag}' must be bound to a blackboard key",
                               f"write `{attr}: \"{{{attr}}}\"`")
            elif attr in params:
                if kind is True:
                    self.error(loc, f"'{attr}' is a constructor argument of '{tag}', not a port: "
                               "it takes a literal value, not a blackboard key")
                elif kind is False:
                    self._literal(value, params[attr].annotation, loc, f"argument '{attr}' of '{tag}'")
            else:
                choices = [*inputs, *outputs, *params, "name"]
                self.error(loc, f"'{tag}' has no port or argument '{attr}'",
                           _special_attribute_hint(attr) or did_you_mean(attr, choices)
                           or f"it has: {', '.join(choices)}")
        loc = self.doc.location(elem)
        check = getattr(cls, "check_tree_attributes", None)
        for attr, message, hint in check(elem) if check is not None else ():
            self.error(self.doc.location(elem, attr) if attr else loc, message, hint)
        unknown = [a for a in elem.attrib if a not in inputs and a not in outputs and a not in params and a != "name"]
        for port, info in inputs.items():
            if info.required and not info.has_default and not self.doc.source.is_written(elem, port):
                misspelt = did_you_mean(port, unknown)
                self.error(loc, f"required input port '{port}' of '{tag}' is not set",
                           f"is {misspelt[len('did you mean '):-1]} meant to be '{port}'?" if misspelt else
                           f"bind it to a key (`{port}: \"{{{port}}}\"`) or give a value")
        for param in params.values():
            if param.required and not self.doc.source.is_written(elem, param.name) and param.name not in spec.bound:
                self.error(loc, f"'{tag}' needs the constructor argument '{param.name}'",
                           "set it as an attribute, or bind it with functools.partial in the registry")

    def check_composite_attributes(self, elem: ET.Element) -> None:
        allowed = COMPOSITE_ATTRIBUTES[elem.tag.lower()]
        for attr, value in elem.attrib.items():
            if attr == "name" or attr in METADATA_ATTRIBUTES:
                continue
            loc = self.doc.location(elem, attr)
            if attr not in allowed:
                self.error(loc, f"'{elem.tag}' has no attribute '{attr}'",
                           _special_attribute_hint(attr) or did_you_mean(attr, allowed)
                           or f"it takes: name, {', '.join(allowed)}")
            elif attr == "memory" and value.lower() not in ("true", "false"):
                self.error(loc, f"memory of '{elem.tag}' must be true or false, not '{value}'")
            elif attr == "policy" and value not in PARALLEL_POLICIES:
                hint = ("py_trees' builder cannot construct it (it needs the selected children)"
                        if value == "success_on_selected" else did_you_mean(value, PARALLEL_POLICIES))
                self.error(loc, f"Parallel policy must be one of {', '.join(PARALLEL_POLICIES)}, not '{value}'",
                           hint)

    def check_decorator_attributes(self, elem: ET.Element, spec: NodeSpec, bt: ET.Element) -> None:
        assert spec.cls is not None
        params = constructor_params(spec.cls)
        tag = elem.tag
        for attr, value in elem.attrib.items():
            if attr == "name" or attr in METADATA_ATTRIBUTES:
                continue
            loc = self.doc.location(elem, attr)
            if attr not in params:
                self.error(loc, f"'{tag}' has no argument '{attr}'",
                           _special_attribute_hint(attr) or did_you_mean(attr, params)
                           or f"it takes: {', '.join(['name', *params])}")
                continue
            kind = self.check_value(value, loc)
            if takes_python_object(params[attr].annotation):
                self.error(loc, f"argument '{attr}' of '{tag}' needs a Python object, which a tree file cannot give")
            elif kind is False:
                self._literal(value, params[attr].annotation, loc, f"argument '{attr}' of '{tag}'")
            elif kind is True and (value[1:-1] not in bt.attrib or value[1:-1] in SUBTREE_OWN_ATTRIBUTES):
                # py_trees resolves such a key while building, so it must be a port of the enclosing tree
                # (whose value, default or passed in by the SubTree, is a constant).
                self.error(loc, f"argument '{attr}' of '{tag}' is the key '{value}', which is not a port of tree "
                           f"'{bt.get('ID')}'", "built-in node arguments must be constant when the tree is built: "
                           f"give a value, or declare '{value[1:-1]}' in the tree's _ports")
        for param in params.values():
            if param.required and not self.doc.source.is_written(elem, param.name):
                if takes_python_object(param.annotation):
                    self.error(self.doc.location(elem), f"'{tag}' needs a Python object for '{param.name}', "
                               "so it cannot be used in a tree file", "write a PortsMixin leaf instead")
                else:
                    self.error(self.doc.location(elem), f"'{tag}' needs the argument '{param.name}'")

    def check_subtree(self, elem: ET.Element) -> None:
        loc = self.doc.location(elem)
        tree_id = elem.get("ID")
        for attr, value in elem.attrib.items():
            if attr == AUTOREMAP:
                if value.lower() not in ("true", "false"):
                    self.error(self.doc.location(elem, attr), f"{AUTOREMAP} must be true or false, not '{value}'")
            elif attr not in SUBTREE_OWN_ATTRIBUTES and attr not in METADATA_ATTRIBUTES:
                self.check_value(value, self.doc.location(elem, attr))
        if not tree_id:
            self.error(loc, "a SubTree needs an ID (the tree to instantiate)")
            return
        if tree_id not in self.trees:
            self.error(self.doc.location(elem, "ID"), f"unknown SubTree ID '{tree_id}'",
                       did_you_mean(tree_id, self.trees) or f"trees: {', '.join(self.trees) or 'none'}")
            return
        used = self.used_keys(tree_id)
        for attr in elem.attrib:
            if (attr in SUBTREE_OWN_ATTRIBUTES or attr in used or self.doc.source.is_generated(elem, attr)
                    or attr in (AUTOREMAP, *METADATA_ATTRIBUTES)):
                continue
            hint = did_you_mean(attr, used) or (f"'{tree_id}' uses: {', '.join(sorted(used))}" if used else "")
            if attr.startswith("_"):
                hint = _special_attribute_hint(attr) or "of BT.CPP's special attributes, SubTrees take _autoremap"
            self.error(self.doc.location(elem, attr),
                       f"SubTree attribute '{attr}' is not a port of tree '{tree_id}' (not in its _ports, "
                       "and no node in it uses that key)", hint)

    def used_keys(self, tree_id: str) -> set[str]:
        """Port names of a tree: its declared `_ports` plus every `{key}` its nodes refer to."""
        if tree_id not in self._used_keys:
            self._used_keys[tree_id] = tree_keys(self.trees[tree_id])
        return self._used_keys[tree_id]


def tree_warnings(doc: TreeDocument) -> list[Diagnostic]:
    """What may go wrong though the file is valid: a tree for several robots in which no node obeys the
    coordinator's order to yield (``YieldRequested``). The loader wraps each robot's subtree (a ``SubTree`` per
    robot, as ``PerRobot`` writes) in the default yield guard (:mod:`.yieldguard`), and the warning says so;
    a robot it found no such subtree for waits until the watchdog ends the run when robots block each other
    (a simple first tree stalled on the wide tray from the first tick: docs/trees.md, "Getting out of each
    other's way"). A warning: a tree that never lets its robots block each other needs none."""
    if len(doc.robots) < 2:
        return []
    if not doc.yield_guarded and has_yield_node(doc):
        return []  # the tree decides itself how its robots yield
    main = doc.trees.get(doc.main_tree_id or "")
    loc = doc.location(main) if main is not None else Location(doc.path, 1, 1)
    hint = ("start each robot's cycle with the yield_if_asked block of trees/robot_worker.yaml to decide how it "
            "yields (docs/trees.md, \"Getting out of each other's way\")")
    out = []
    if doc.yield_guarded:
        out.append(Diagnostic.at(loc, f"no node of this tree obeys the coordinator's order to yield ({YIELD_NODE}): the "
                                      f"subtrees of {', '.join(doc.yield_guarded)} run under the default yield guard (asked to "
                                      "yield, a robot gives back its claims, parks and waits to be released)", hint,
                                 severity="warning"))
    unguarded = [r for r in doc.robots if r not in doc.yield_guarded]
    if unguarded:
        out.append(Diagnostic.at(loc, f"no node of this tree obeys the coordinator's order to yield ({YIELD_NODE}): robots "
                                      f"that block each other ({', '.join(unguarded)}) wait until the watchdog ends the run",
                                 hint, severity="warning"))
    return out
