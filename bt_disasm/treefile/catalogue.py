"""The node catalogue: every node type a tree file may use, with its ports, as text or as Groot2's model.

Why one description for both: ``bt-disasm nodes`` (for people) and the ``<TreeNodesModel>`` (for
Groot2, like BT.CPP's ``writeTreeNodesModelXML``) must never disagree with what validation accepts,
so both are derived from the same classification the validator uses (:mod:`.nodes`).
"""

from __future__ import annotations

import enum
import inspect
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import py_trees
from py_trees.parsers.behaviour_tree_xml import DECORATOR_NODES

from .btcpp import model_skips
from .document import BTCPP_FORMAT
from .nodes import NodeKind, classify, constructor_params, takes_python_object, type_name

INPUT, OUTPUT, ARGUMENT = "input", "output", "argument"
# BT.CPP's model element per kind of node.
MODEL_TAGS = {"action": "Action", "condition": "Condition", "decorator": "Decorator", "control": "Control",
              "subtree": "SubTree"}


@dataclass(frozen=True)
class PortDoc:
    """One attribute a node accepts: a port (input/output) or a constructor argument."""

    name: str
    direction: str  # input | output | argument
    type: str
    default: str | None = None  # as a tree file would write it; None: no default
    required: bool = False
    doc: str = ""


@dataclass(frozen=True)
class NodeDoc:
    """One node type: its tag, what kind of node it is, where it comes from, and its attributes."""

    tag: str
    kind: str  # action | condition | decorator | control | subtree
    origin: str
    doc: str
    ports: list[PortDoc] = field(default_factory=list)


def _first_line(obj: Any) -> str:
    """The first paragraph of a class's *own* docstring (an inherited one describes the base class)."""
    own = vars(obj).get("__doc__") if inspect.isclass(obj) else getattr(obj, "__doc__", None)
    text = inspect.cleandoc(own) if isinstance(own, str) else ""
    paragraph = text.split("\n\n", 1)[0]
    return " ".join(paragraph.split())


def _literal(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, enum.Enum):
        return str(value.value) if isinstance(value.value, str) else value.name
    return str(value)


def _signature_defaults(cls: type) -> dict[str, Any]:
    defaults: dict[str, Any] = {}
    for klass in cls.__mro__:
        if klass is object or "__init__" not in vars(klass):
            continue
        try:
            for p in inspect.signature(klass.__init__).parameters.values():
                if p.default is not inspect.Parameter.empty:
                    defaults.setdefault(p.name, p.default)
        except (TypeError, ValueError):
            break
    return defaults


def _type_text(annotation: Any) -> str:
    if inspect.isclass(annotation) and issubclass(annotation, enum.Enum):
        return " | ".join(m.value if isinstance(m.value, str) else m.name for m in annotation)
    return type_name(annotation)


def _arguments(cls: type, skip: Iterable[str] = ()) -> list[PortDoc]:
    defaults = _signature_defaults(cls)
    docs = []
    for param in constructor_params(cls).values():
        if param.name in skip or takes_python_object(param.annotation):
            continue
        default = defaults.get(param.name, inspect.Parameter.empty)
        docs.append(PortDoc(param.name, ARGUMENT, _type_text(param.annotation),
                            None if default is inspect.Parameter.empty else _literal(default),
                            param.required, "literal, fixed when the tree is built"))
    return docs


def _registry_node(tag: str, entry: Any) -> NodeDoc:
    spec = classify(tag, {tag: entry})
    cls: Any = spec.cls
    ports: list[PortDoc] = []
    for direction, table in ((INPUT, cls.input_ports()), (OUTPUT, cls.output_ports())):
        for name, info in table.items():
            ports.append(PortDoc(name, direction, _type_text(info.data_type),
                                 None if not info.has_default else _literal(info.default_value),
                                 bool(info.required and not info.has_default), info.description))
    ports += _arguments(cls, skip=[*cls.input_ports(), *cls.output_ports(), *spec.bound])
    kind = getattr(cls, "BT_NODE_KIND", None)
    if kind is None:
        kind = {NodeKind.DECORATOR: "decorator", NodeKind.COMPOSITE: "control"}.get(spec.kind, "action")
    return NodeDoc(tag, kind.lower(), f"{cls.__module__}.{cls.__qualname__}", _first_line(cls), ports)


def _builtin_nodes(registry: Mapping[str, Any]) -> list[NodeDoc]:
    memory = PortDoc("memory", ARGUMENT, "bool", "true", False,
                     "true: resume at the running child; false: restart from the first child every tick")
    docs = [
        NodeDoc("Sequence", "control", "py_trees.composites.Sequence", _first_line(py_trees.composites.Sequence),
                [memory]),
        NodeDoc("Selector", "control", "py_trees.composites.Selector", _first_line(py_trees.composites.Selector),
                [memory]),
        NodeDoc("Fallback", "control", "py_trees.composites.Selector", "Another name for Selector (BT.CPP's name).",
                [memory]),
        NodeDoc("Parallel", "control", "py_trees.composites.Parallel", _first_line(py_trees.composites.Parallel),
                [PortDoc("policy", ARGUMENT, "success_on_all | success_on_one", "success_on_one", False,
                         "success_on_all: SUCCESS when every child succeeded; success_on_one: when one did")]),
    ]
    for cls in sorted(set(DECORATOR_NODES.values()), key=lambda c: c.__name__):
        docs.append(NodeDoc(cls.__name__, "decorator", f"py_trees.decorators.{cls.__name__}", _first_line(cls),
                            _arguments(cls)))
    docs.append(NodeDoc("SubTree", "subtree", "py_trees.parsers.behaviour_tree_xml",
                        "Instantiates the tree `ID` in the blackboard namespace `name`; other attributes are "
                        "its ports (remapped with {key}, or literal values).",
                        [PortDoc("ID", ARGUMENT, "tree ID", None, True, "the tree to instantiate"),
                         PortDoc("name", ARGUMENT, "str", None, False, "instance name and blackboard namespace")]))
    docs.append(NodeDoc("PerRobot", "subtree", "bt_disasm.treefile (YAML only)",
                        "Expands to one SubTree per robot of the cell: name=robot=<robot name>.",
                        [PortDoc("ID", ARGUMENT, "tree ID", None, True, "the tree each robot runs")]))
    return [d for d in docs if d.tag not in registry]  # a registry entry overrides a built-in


def catalogue(registry: Mapping[str, Any]) -> list[NodeDoc]:
    """Every node type: the registry's (sorted by tag) first, then the built-ins it does not override."""
    return [_registry_node(tag, registry[tag]) for tag in sorted(registry)] + _builtin_nodes(registry)


def format_text(nodes: Iterable[NodeDoc]) -> str:
    """A readable listing, one block per node type."""
    lines: list[str] = []
    for node in nodes:
        lines.append(f"{node.tag}  [{node.kind}]  {node.origin}")
        if node.doc:
            lines.append(f"    {node.doc}")
        for p in node.ports:
            default = "required" if p.required else ("" if p.default is None else f"default {p.default!r}")
            lines.append(f"    {p.direction:<8} {p.name:<16} {p.type:<8} {default:<18} {p.doc}".rstrip())
        lines.append("")
    return "\n".join(lines)


def model_element(nodes: Iterable[NodeDoc]) -> ET.Element:
    """``<TreeNodesModel>`` (BehaviorTree.CPP v4 / Groot2) for *nodes*: the custom ones only, as BT.CPP's
    ``writeTreeNodesModelXML`` writes it (BT.CPP's built-ins, SubTree and PerRobot are left out)."""
    model = ET.Element("TreeNodesModel")
    for node in nodes:
        if node.kind == "subtree" or model_skips(node.tag):
            continue
        elem = ET.SubElement(model, MODEL_TAGS[node.kind], {"ID": node.tag})
        for p in node.ports:
            attrs = {"name": p.name, "type": p.type}
            if p.default is not None:
                attrs["default"] = p.default
            port = ET.SubElement(elem, "output_port" if p.direction == OUTPUT else "input_port", attrs)
            port.text = p.doc or None
        if node.doc:
            fields = ET.SubElement(elem, "MetadataFields")
            ET.SubElement(fields, "Metadata", {"description": node.doc})
    return model


def subtree_models(root: ET.Element) -> list[ET.Element]:
    """``<SubTree ID=...>`` model entries for the trees of *root* whose ports have non-empty defaults.

    BT.CPP reads a tree's port defaults from these (it ignores attributes of ``<BehaviorTree>``); a port
    declared without a default would be mandatory there, so ports whose default is empty are left out.
    """
    out = []
    for bt in root.findall("BehaviorTree"):
        ports = {k: v for k, v in bt.attrib.items() if k != "ID" and not k.startswith("_") and v != ""}
        if ports:
            elem = ET.Element("SubTree", {"ID": bt.get("ID", "")})
            for name, default in ports.items():
                ET.SubElement(elem, "input_port", {"name": name, "default": default})
            out.append(elem)
    return out


def format_xml(nodes: Iterable[NodeDoc]) -> str:
    """A complete BT.CPP v4 file holding only the node model (Groot2: import it as a node palette)."""
    root = ET.Element("root", {"BTCPP_format": BTCPP_FORMAT})
    root.append(model_element(nodes))
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


__all__ = ["NodeDoc", "PortDoc", "catalogue", "format_text", "format_xml", "model_element", "subtree_models"]
