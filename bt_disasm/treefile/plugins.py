"""Third-party node types: the registry a tree file is validated against, extended by plugins.

Why a registry and not py_trees' global auto-registry: the loader judges a file against exactly the
node types given to it, so a typo cannot silently pick up some class that happened to be imported.
Plugins extend that registry in two ways, both validated like built-ins:

* an entry point in the group ``bt_disasm.behaviours`` (``pyproject.toml``:
  ``[project.entry-points."bt_disasm.behaviours"] mynodes = "my_pkg.nodes"``), loaded every time;
* ``--plugin module.path`` on the command line (or ``plugins=[...]`` here).

What a plugin names (the entry point's object, or the module) may be a PortsMixin behaviour class
(registered under its class name), a mapping ``{tag: class}``, a function returning such a mapping,
or a module: its ``registry()`` if it has one, else its ``BEHAVIOURS`` sequence, else every concrete
PortsMixin behaviour class defined in it.
"""

from __future__ import annotations

import functools
import importlib
import importlib.metadata
import inspect
import types
from collections.abc import Iterable, Mapping
from typing import Any

import py_trees
from py_trees.ports import PortsMixin

from .builtin_nodes import BUILTIN_NODES

ENTRY_POINT_GROUP = "bt_disasm.behaviours"


class PluginError(Exception):
    """A plugin that cannot be loaded or that defines unusable node types (the message says which)."""


def _is_node_class(obj: object) -> bool:
    return (inspect.isclass(obj) and issubclass(obj, PortsMixin) and issubclass(obj, py_trees.behaviour.Behaviour)
            and hasattr(obj, "INPUT_PORTS") and hasattr(obj, "OUTPUT_PORTS"))


def _check_entries(entries: Mapping[Any, Any], origin: str) -> dict[str, Any]:
    checked: dict[str, Any] = {}
    for tag, entry in entries.items():
        cls = entry.func if isinstance(entry, functools.partial) else entry
        if not isinstance(tag, str) or not tag:
            raise PluginError(f"{origin}: node tags must be non-empty strings, got {tag!r}")
        if not _is_node_class(cls):
            raise PluginError(f"{origin}: '{tag}' is not a py_trees Behaviour with PortsMixin ports ({entry!r})")
        checked[tag] = entry
    return checked


def nodes_from(obj: object, origin: str) -> dict[str, Any]:
    """The ``{tag: class}`` a plugin object contributes (see the module docstring for what it may be)."""
    if _is_node_class(obj):
        return {obj.__name__: obj}  # type: ignore[attr-defined]
    if isinstance(obj, Mapping):
        return _check_entries(obj, origin)
    if isinstance(obj, types.ModuleType):
        if callable(getattr(obj, "registry", None)):
            return nodes_from(obj.registry(), f"{origin}.registry()")
        if isinstance(getattr(obj, "BEHAVIOURS", None), Iterable):
            return _check_entries({c.__name__: c for c in obj.BEHAVIOURS}, f"{origin}.BEHAVIOURS")
        found = {name: cls for name, cls in vars(obj).items()
                 if _is_node_class(cls) and cls.__module__ == obj.__name__ and not inspect.isabstract(cls)}
        if not found:
            raise PluginError(f"{origin}: the module defines no PortsMixin behaviours (and no registry())")
        return found
    if callable(obj):
        try:
            result = obj()
        except Exception as e:  # a plugin's own bug: report it, not a traceback
            raise PluginError(f"{origin}: calling it failed: {type(e).__name__}: {e}") from e
        return nodes_from(result, f"{origin}()")
    raise PluginError(f"{origin}: expected a node class, a {{tag: class}} mapping, a function or a module, "
                      f"got {type(obj).__name__}")


def module_nodes(path: str) -> dict[str, Any]:
    """Node types of ``--plugin path``: a module (``pkg.mod``) or an object in one (``pkg.mod:obj``)."""
    module_name, _, attr = path.partition(":")
    try:
        module = importlib.import_module(module_name)
    except Exception as e:
        raise PluginError(f"--plugin {path}: cannot import '{module_name}': {type(e).__name__}: {e}") from e
    obj: object = module
    if attr:
        try:
            obj = getattr(module, attr)
        except AttributeError as e:
            raise PluginError(f"--plugin {path}: module '{module_name}' has no '{attr}'") from e
    return nodes_from(obj, f"--plugin {path}")


def entry_point_nodes(group: str = ENTRY_POINT_GROUP) -> dict[str, Any]:
    """Node types of every installed entry point in *group*."""
    found: dict[str, Any] = {}
    for ep in sorted(importlib.metadata.entry_points(group=group), key=lambda e: e.name):
        origin = f"entry point '{ep.name}' ({ep.value}) in group {group}"
        try:
            obj = ep.load()
        except Exception as e:
            raise PluginError(f"{origin}: cannot load it: {type(e).__name__}: {e}") from e
        _merge(found, nodes_from(obj, origin), origin)
    return found


def _merge(into: dict[str, Any], extra: Mapping[str, Any], origin: str) -> None:
    """Add *extra*; a tag that already means another class is an error (as in BT.CPP's factory)."""
    for tag, entry in extra.items():
        if tag in into and into[tag] is not entry:
            raise PluginError(f"{origin}: node type '{tag}' is already defined by {into[tag]!r}")
        into[tag] = entry


def default_registry() -> dict[str, Any]:
    """bt_disasm's own node types: the disassembly behaviours plus :data:`BUILTIN_NODES`."""
    import bt_disasm.behaviours as behaviours

    registry: dict[str, Any] = {}
    _merge(registry, BUILTIN_NODES, "bt_disasm.treefile.builtin_nodes")
    _merge(registry, behaviours.registry(), "bt_disasm.behaviours.registry()")
    return registry


def extended_registry(
    base: Mapping[str, Any] | None = None, plugins: Iterable[str] = (), entry_points: bool = True,
) -> dict[str, Any]:
    """*base* (default: :func:`default_registry`) plus entry-point plugins plus ``--plugin`` modules.

    Raises :class:`PluginError` with a one-line reason for anything unusable.
    """
    registry = dict(default_registry() if base is None else base)
    if entry_points:
        _merge(registry, entry_point_nodes(), f"entry points in group {ENTRY_POINT_GROUP}")
    for path in plugins:
        _merge(registry, module_nodes(path), f"--plugin {path}")
    return registry
