"""Tree parameters: the ``_ports`` of a tree, with defaults that the command line can override.

A parameter is a port of a ``<BehaviorTree>`` (an attribute of it in XML). py_trees reads those
attributes as the tree's default port values, so overriding a parameter is setting that attribute
before the tree is built, exactly what ``parse_behaviour_tree_xml(input_mappings=...)`` does for the
main tree. ``--set name=value`` names a parameter of the main tree; ``--set Tree.name=value`` one of
any tree (its default, used wherever a SubTree does not pass that port).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from .diagnostics import Diagnostic, did_you_mean
from .document import TreeDocument


@dataclass(frozen=True)
class Override:
    """One ``--set`` assignment, as given on the command line."""

    tree_id: str | None  # None: the main tree
    port: str
    value: str

    @property
    def spelling(self) -> str:
        name = f"{self.tree_id}.{self.port}" if self.tree_id else self.port
        return f"--set {name}={self.value}"


def parse_assignments(items: Iterable[str]) -> dict[str, str]:
    """``["a=1", "Tree.b=x"]`` -> ``{"a": "1", "Tree.b": "x"}``; raises ValueError for a malformed item."""
    result: dict[str, str] = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise ValueError(f"--set expects name=value, got '{item}'")
        result[name.strip()] = value
    return result


def _split(name: str) -> tuple[str | None, str]:
    tree_id, dot, port = name.rpartition(".")
    return (tree_id, port) if dot else (None, name)


def apply_overrides(doc: TreeDocument, overrides: Mapping[str, str]) -> list[Diagnostic]:
    """Set parameter values on *doc* (in place); return diagnostics for names that are no parameter.

    Only declared parameters may be set (a misspelt ``--set`` would otherwise silently do nothing).
    Values are checked afterwards by :func:`validate` like any default written in the file, with the
    ``--set`` named in the message.
    """
    problems: list[Diagnostic] = []
    trees = doc.trees
    for name, value in overrides.items():
        tree_id, port = _split(name)
        override = Override(tree_id, port, str(value))
        target = tree_id or doc.main_tree_id
        where = doc.location(doc.root)
        if target is None:
            continue  # no main tree: already an error of its own
        if target not in trees:
            hint = did_you_mean(target, trees)
            problems.append(Diagnostic.at(where, f"{override.spelling}: there is no tree '{target}'",
                                          hint or f"trees: {', '.join(trees)}"))
            continue
        bt = trees[target]
        params = [a for a in bt.attrib if a != "ID"]
        if port not in params:
            hint = did_you_mean(port, params) or (
                f"its parameters: {', '.join(params)}" if params else "it has no parameters"
            )
            hint += "; declare it in the tree's `_ports` to make it settable"
            # no tree named: the main tree's parameter was meant for a tree it uses
            elsewhere = [] if tree_id else [t for t, other in trees.items() if t != target and port in other.attrib and port != "ID"]
            if elsewhere:
                other = elsewhere[0]
                calls = [e for t in trees.values() for e in t.iter() if e.get("ID") == other and e is not trees[other]]
                if calls and all(port in e.attrib for e in calls):  # its callers all pass it: a --set of it does nothing
                    hint = (f"tree '{other}' declares it, and every call of '{other}' passes it ('{calls[0].get(port)}' at "
                            f"{doc.location(calls[0], port)}): change it there, or pass it a parameter of '{target}' (`_ports`)")
                else:
                    hint = f"tree '{other}' declares it: --set {other}.{port}={override.value} (or {hint})"
            problems.append(Diagnostic.at(doc.location(bt), f"{override.spelling}: tree '{target}' has no parameter '{port}'", hint))
            continue
        bt.set(port, override.value)
        doc.overrides[(target, port)] = override
    return problems
