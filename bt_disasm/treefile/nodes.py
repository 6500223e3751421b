"""What each XML tag means to py_trees' builder, and which attributes it accepts.

This mirrors the dispatch in ``py_trees.parsers.behaviour_tree_xml.build_tree_from_xml`` (registry
first, then the built-in composites and decorators, then SubTree) so validation judges a node exactly
as the builder will treat it, but without building anything.
"""

from __future__ import annotations

import enum
import functools
import inspect
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, get_origin

import py_trees
from py_trees.parsers.behaviour_tree_xml import COMPOSITE_NODES_TAGS, DECORATOR_NODES, get_class_from_registry
from py_trees.ports import PortsMixin
from py_trees.ports_utils import collect_type_hints, convert_str_to_type

from .content import INVALID_TAG


class NodeKind(enum.Enum):
    """How the builder treats a tag, which fixes how many children it may have."""

    LEAF = "leaf"
    COMPOSITE = "composite"
    DECORATOR = "decorator"
    SUBTREE = "subtree"
    UNKNOWN = "unknown"
    INVALID = "invalid"  # a node the reader could not make sense of (already reported)


# Attributes of the built-in composites that py_trees' builder reads (besides `name`).
COMPOSITE_ATTRIBUTES: dict[str, tuple[str, ...]] = {
    "sequence": ("memory",),
    "selector": ("memory",),
    "fallback": ("memory",),
    "parallel": ("policy",),
}
# `success_on_selected` exists in py_trees but the builder constructs it without its child list.
PARALLEL_POLICIES = ("success_on_all", "success_on_one")
SUBTREE_TAGS = ("subtree", "subtreeplus")
BUILTIN_COMPOSITES = ("Sequence", "Selector", "Fallback", "Parallel")
BUILTIN_DECORATORS = tuple(sorted(cls.__name__ for cls in DECORATOR_NODES.values()))
# Constructor arguments the builder always supplies itself.
BUILDER_ARGUMENTS = frozenset({"self", "name", "behaviour_class_name", "child", "children"})


@dataclass(frozen=True)
class Param:
    """A keyword argument of a node's constructor that a tree file may set as an attribute."""

    name: str
    required: bool
    annotation: Any = Any


@dataclass(frozen=True)
class NodeSpec:
    """The classification of one tag; ``cls`` is the registry class or the py_trees decorator class."""

    kind: NodeKind
    tag: str
    cls: type | None = None
    bound: frozenset[str] = field(default_factory=frozenset)  # arguments bound by a functools.partial
    problem: str = ""  # a registry entry that the builder would reject

    @property
    def has_ports(self) -> bool:
        """Whether attributes are ports (a registry class) rather than constructor arguments."""
        return self.cls is not None and issubclass(self.cls, PortsMixin)


def classify(tag: str, registry: Mapping[str, Any]) -> NodeSpec:
    """Say how py_trees' builder will treat *tag* given *registry* (same precedence as the builder)."""
    if tag == INVALID_TAG:
        return NodeSpec(NodeKind.INVALID, tag)
    if tag in registry:
        entry = registry[tag]
        try:
            cls = get_class_from_registry(tag, dict(registry))
        except (KeyError, TypeError) as e:
            return NodeSpec(NodeKind.LEAF, tag, problem=f"registry entry for '{tag}' is unusable: {e}")
        if not issubclass(cls, py_trees.behaviour.Behaviour):
            return NodeSpec(NodeKind.LEAF, tag, problem=f"registry entry for '{tag}' is not a py_trees Behaviour")
        bound = frozenset(entry.keywords) if isinstance(entry, functools.partial) else frozenset()
        if issubclass(cls, py_trees.decorators.Decorator):
            kind = NodeKind.DECORATOR
        elif issubclass(cls, py_trees.composites.Composite):
            kind = NodeKind.COMPOSITE
        else:
            kind = NodeKind.LEAF
        return NodeSpec(kind, tag, cls, bound)
    lowered = tag.lower()
    if lowered in COMPOSITE_NODES_TAGS:
        return NodeSpec(NodeKind.COMPOSITE, tag)
    if lowered in DECORATOR_NODES:
        return NodeSpec(NodeKind.DECORATOR, tag, DECORATOR_NODES[lowered])
    if lowered in SUBTREE_TAGS:
        return NodeSpec(NodeKind.SUBTREE, tag)
    return NodeSpec(NodeKind.UNKNOWN, tag)


def known_tags(registry: Mapping[str, Any]) -> list[str]:
    """Every node type a file may use, for did-you-mean hints."""
    return [*registry, *BUILTIN_COMPOSITES, *BUILTIN_DECORATORS, "SubTree", "PerRobot"]


@functools.lru_cache(maxsize=None)
def constructor_params(cls: type) -> dict[str, Param]:
    """Keyword arguments of *cls*'s constructor, following ``**kwargs`` up the MRO.

    Only the most-derived ``__init__`` decides what is required: a parent's required argument may be
    supplied by the subclass itself, so demanding it from the file would be wrong.
    """
    hints = collect_type_hints(cls)
    params: dict[str, Param] = {}
    first = True
    for klass in cls.__mro__:
        if klass is object:
            break
        if "__init__" not in vars(klass):
            continue
        try:
            signature = inspect.signature(klass.__init__)
        except (TypeError, ValueError):
            break
        forwards = False
        for p in signature.parameters.values():
            if p.kind is inspect.Parameter.VAR_KEYWORD:
                forwards = True
                continue
            if p.kind is inspect.Parameter.VAR_POSITIONAL or p.name in BUILDER_ARGUMENTS or p.name in params:
                continue
            required = first and p.default is inspect.Parameter.empty
            params[p.name] = Param(p.name, required, hints.get(p.name, Any))
        first = False
        if not forwards:
            break
    return params


def type_name(annotation: Any) -> str:
    """A readable name for a type annotation."""
    return getattr(annotation, "__name__", None) or str(annotation).replace("typing.", "")


def _converts(value: str, annotation: Any) -> bool:
    """Whether py_trees' own conversion turns *value* into *annotation*."""
    try:
        ok, _ = convert_str_to_type(value, annotation)
    except Exception:  # conversions raise whatever the target type raises
        return False
    return bool(ok)


def literal_problem(value: str, annotation: Any) -> str:
    """Why *value* cannot become *annotation* the way py_trees converts it (``""`` if it can)."""
    if annotation in (Any, object, str, inspect.Parameter.empty) or isinstance(annotation, str):
        return ""  # a string annotation (postponed evaluation) is not converted by py_trees either
    if _converts(value, annotation):
        return ""
    text = f"'{value}' is not a valid {type_name(annotation)}"
    if inspect.isclass(annotation) and issubclass(annotation, enum.Enum):
        text += f" (one of: {', '.join(enum_choices(annotation))})"
    return text


def enum_choices(annotation: type[enum.Enum]) -> list[str]:
    """How a tree file may spell each member: its name, and its value where that is a different string."""
    return [m.name if not isinstance(m.value, str) or m.value == m.name else f"{m.value} ({m.name})"
            for m in annotation]


class Choices(tuple):
    """The literal values a ``str`` port accepts (a node class's ``PORT_CHOICES[port]``)."""


def port_type(cls: Any, port: str) -> Any:
    """The type a port's literal is checked against: its choices where the class names them, else its data type."""
    choices = getattr(cls, "PORT_CHOICES", {}).get(port)
    return Choices(choices) if choices else cls.input_ports()[port].data_type


def port_literal_problem(value: str, data_type: Any) -> str:
    """Why *value* cannot be a constant for an input port of *data_type* (``""`` if it can).

    Stricter than :func:`literal_problem`: ``PortsMixin.setup_ports`` refuses what it cannot convert
    (``object`` and other unconvertible types included) instead of passing the string on.
    """
    if isinstance(data_type, Choices):
        return "" if value in data_type else f"'{value}' is not one of: {', '.join(data_type)}"
    if data_type is str:
        return ""
    if _converts(value, data_type):
        return ""
    if not (inspect.isclass(data_type) and issubclass(data_type, enum.Enum)) and data_type not in (int, float, bool):
        if get_origin(data_type) is None:
            return f"a value of type {type_name(data_type)} cannot be written as a literal; bind it to a {{key}}"
    return literal_problem(value, data_type) or f"'{value}' is not a valid {type_name(data_type)}"


def takes_python_object(annotation: Any) -> bool:
    """Whether an argument needs a Python object (callable, Any) that no tree file can spell."""
    return annotation is Any or (inspect.isclass(annotation) and annotation.__module__ == "collections.abc")
