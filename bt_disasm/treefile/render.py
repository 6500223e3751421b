"""Seeing a built tree: a unicode outline, a graphviz graph, and (after a run) statuses and tick counts.

Built on ``py_trees.display``; what is added is readability: py_trees names nodes by their full path
(``robots.ur10_1.unless_down.until_no_work.cycles...``), so every line repeats its parents. Here each node shows
its own name, its type and, for PortsMixin nodes, what each port is bound to.
"""

from __future__ import annotations

import shutil
import uuid
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import py_trees
from py_trees.ports import PortsMixin
from py_trees.ports_utils import strip_trailing_uuid4


class GraphvizMissing(RuntimeError):
    """Rendering svg/png needs graphviz's ``dot`` program, which is not installed."""


UNBOUND = "<unbound>"


def port_bindings(node: py_trees.behaviour.Behaviour) -> dict[str, str]:
    """``{port: binding}`` of a PortsMixin node: ``=value`` for constants, the blackboard key otherwise.

    Constants are stored under node-specific keys (with a UUID), so their value is what identifies
    them; a port left to its own node-scoped key is shown as ``<unbound>``.
    """
    if not isinstance(node, PortsMixin) or node._blackboard_client is None:
        return {}
    bindings: dict[str, str] = {}
    own_prefix = node._scoped_node_name() + "/"
    for port in [*node.input_ports(), *node.output_ports()]:
        key = node._get_blackboard_key(port)
        if key.endswith("__const") and key.startswith(own_prefix):
            bindings[port] = "=" + str(py_trees.blackboard.Blackboard.storage.get(key))
        elif key.startswith(own_prefix):
            bindings[port] = UNBOUND
        else:
            bindings[port] = key
    return bindings


def short_name(node: py_trees.behaviour.Behaviour) -> str:
    """The node's own name: its full py_trees name without its parent's name in front."""
    parent = node.parent
    if parent is not None and node.name.startswith(parent.name + "."):
        return node.name[len(parent.name) + 1:]
    return node.name


def label(node: py_trees.behaviour.Behaviour, ports: bool = True) -> str:
    """``name [Type port=constant port→/blackboard/key ...]`` for one node."""
    parts = [type(node).__name__]
    if ports:
        parts += [f"{p}{b if b.startswith('=') else '→' + b}" for p, b in port_bindings(node).items()
                  if b != UNBOUND]  # ports left to their declared default
    return f"{strip_trailing_uuid4(short_name(node))} [{' '.join(parts)}]"  # unnamed nodes end in a UUID


@dataclass
class RunStats:
    """Counts ticks per node and remembers each node's last status: add it as a tree visitor.

    ``tree.visitors.append(stats)`` (py_trees calls ``run`` for every node ticked), then
    ``text_tree(tree.root, stats=stats)`` after the run.
    """

    full: bool = False  # py_trees visitor protocol: False visits only the nodes ticked this tick
    ticks: dict[uuid.UUID, int] = field(default_factory=dict)
    status: dict[uuid.UUID, py_trees.common.Status] = field(default_factory=dict)

    def initialise(self) -> None:
        """Called by py_trees before each tick; counts accumulate over the run."""

    def finalise(self) -> None:
        """Called by py_trees after each tick."""

    def run(self, behaviour: py_trees.behaviour.Behaviour) -> None:
        self.ticks[behaviour.id] = self.ticks.get(behaviour.id, 0) + 1
        self.status[behaviour.id] = behaviour.status


def text_tree(root: py_trees.behaviour.Behaviour, full_names: bool = False, ports: bool = True,
              stats: RunStats | None = None) -> str:
    """The unicode outline of ``py_trees.display.unicode_tree`` with readable labels (and run stats)."""
    text = py_trees.display.unicode_tree(root)
    if full_names and stats is None:
        return text
    lines = text.rstrip("\n").split("\n")
    nodes = list(_preorder(root))
    if len(lines) != len(nodes):  # py_trees changed its layout: keep its text rather than mislabel
        return text
    out = []
    for line, node in zip(lines, nodes, strict=True):
        at = line.rfind(node.name)
        if at < 0:
            out.append(line)
            continue
        shown = node.name if full_names else label(node, ports)
        if stats is not None:
            count = stats.ticks.get(node.id, 0)
            status = stats.status.get(node.id, py_trees.common.Status.INVALID)
            shown += f"  {status.value} ×{count}" if count else "  (never ticked)"
        out.append(line[:at] + shown + line[at + len(node.name):])
    return "\n".join(out) + "\n"


def _preorder(node: py_trees.behaviour.Behaviour) -> Any:
    yield node
    for child in node.children:
        yield from _preorder(child)


def dot_graph(root: py_trees.behaviour.Behaviour, full_names: bool = False) -> Any:
    """A ``pydot.Dot`` of the tree (``py_trees.display.dot_tree``), labelled with short names and types."""
    graph = py_trees.display.dot_tree(root)
    if full_names:
        return graph
    by_name: Mapping[str, py_trees.behaviour.Behaviour] = {n.name: n for n in root.iterate()}
    for dot_node in graph.get_nodes():
        node = by_name.get(dot_node.get_name().strip('"'))
        if node is not None:
            dot_node.set("label", f'"{strip_trailing_uuid4(short_name(node))}\\n{type(node).__name__}"')
    return graph


def graphviz_available() -> bool:
    """Whether graphviz's ``dot`` program is on PATH (pydot needs it for svg/png, not for dot text)."""
    return shutil.which("dot") is not None


def render_image(graph: Any, fmt: str) -> bytes:
    """*graph* rendered as ``svg`` or ``png``; raises :class:`GraphvizMissing` without graphviz."""
    if not graphviz_available():
        raise GraphvizMissing(
            f"--format {fmt} needs graphviz's `dot` program, which is not on PATH "
            "(install it: `apt-get install graphviz`, `brew install graphviz` or `conda install graphviz`; "
            "or write --format dot and render it elsewhere)"
        )
    return bytes(graph.create(format=fmt))
