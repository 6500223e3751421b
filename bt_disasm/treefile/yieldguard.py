"""The default yield guard: a tree for several robots in which no node obeys the coordinator's order to yield
gets one round each robot's subtree.

Why: the coordinator resolves a deadlock (a cycle of waits, or a robot blocked by one that rests) by telling
one robot to get out of the way, and only the tree can move it. A user's first tree rarely has a step for
that; on the wide tray (``tests/data/wide_tray_deadlock.yaml``) such a tree stalled from the first tick, both
robots waiting on each other until the watchdog. The guard is the shipped trees' ``yield_if_asked`` block made
reactive, in BehaviorTree.CPP's own nodes, so the exported XML (Groot2, BT.CPP) shows exactly what runs::

    ReactiveFallback  <robot>_yield_guard
        ReactiveSequence  asked  (YieldRequested is checked every tick)
            YieldRequested
            Sequence  park_until_released: ReleaseReservations, PlanMove(goal: park), AwaitRelease
        SubTree  (the robot's own tree, as written: PerRobot's SubTree, or a branch written out for it)

While no order stands the robot's tree runs untouched. An order (given only to a robot at rest with free
hands) halts it; the robot gives back its claims, parks and waits. When the order ends, its tree starts
again from the top; when the park fails, the order is cancelled (PlanMove) and its tree starts again too.

A tree with a ``YieldRequested`` anywhere decides for itself how its robots yield and is left as it is.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from typing import Any

from .document import TreeDocument

YIELD_NODE = "YieldRequested"
GUARD_NODES = (YIELD_NODE, "ReleaseReservations", "PlanMove", "AwaitRelease")  # bt_disasm's behaviours


def has_yield_node(doc: TreeDocument) -> bool:
    """Does any node of the document obey the coordinator's order to yield (the guard's own included)?"""
    return doc.root.find(f".//{YIELD_NODE}") is not None


def _node(tag: str, attrs: dict[str, str], children: list[ET.Element] = ()) -> ET.Element:
    elem = ET.Element(tag, attrs)
    elem.extend(children)
    return elem


def _guard(subtree: ET.Element, robot: str, name: str) -> ET.Element:
    r = {"robot": robot}
    park = _node("Sequence", {"name": "park_until_released", "memory": "true"}, [
        _node("ReleaseReservations", {"name": "give_back", **r}),
        _node("PlanMove", {"name": "to_park", "goal": "park", **r}),
        _node("AwaitRelease", {"name": "parked", **r}),
    ])
    asked = _node("Sequence", {"name": "asked", "memory": "false"}, [_node(YIELD_NODE, {"name": "asked_to_yield", **r}), park])
    return _node("Selector", {"name": name, "memory": "false"}, [asked, subtree])


def _robots(elem: ET.Element, robots: list[str]) -> set[str] | None:
    """The robots ``elem`` and the nodes under it act for (their literal ``robot`` attributes); None when that
    cannot be told from the main tree (a ``{key}`` for a robot, or a SubTree that names none)."""
    out: set[str] = set()
    for e in elem.iter():
        value = e.get("robot")
        if value is None:
            if e.tag == "SubTree":
                return None
        elif value in robots:
            out.add(value)
        else:
            return None
    return out


def add_yield_guards(doc: TreeDocument, registry: Mapping[str, Any]) -> list[str]:
    """Wrap each robot's subtree in the default yield guard, when the document has several robots, no
    ``YieldRequested``, and ``registry`` has the guard's node types (the tree language itself knows nothing of
    robots). A robot's subtree is a largest part of the main tree whose nodes all act for that one robot: a
    ``SubTree`` with ``robot`` set to its name (as ``PerRobot`` writes it), or a branch written out for it.
    Returns the robots guarded (``doc.yield_guarded`` too); the inserted elements take the wrapped element's
    source position, so a diagnostic about them points at the line that made them. Once guarded, a document
    has a ``YieldRequested``, so a second call changes nothing."""
    main = doc.trees.get(doc.main_tree_id or "")
    if (len(doc.robots) < 2 or main is None or doc.diagnostics or any(n not in registry for n in GUARD_NODES)
            or has_yield_node(doc)):
        return []
    guarded: list[str] = []

    def visit(parent: ET.Element) -> None:
        for i, elem in enumerate(list(parent)):
            rs = _robots(elem, doc.robots)
            if rs is None or len(rs) > 1:
                visit(elem)
                continue
            if not rs:
                continue
            (robot,) = rs
            k = guarded.count(robot)
            parent.remove(elem)
            guard = _guard(elem, robot, f"{robot}_yield_guard" + (f"_{k + 1}" if k else ""))
            parent.insert(i, guard)
            loc, inner = doc.location(elem), set(elem.iter())
            for e in guard.iter():
                if e not in inner:
                    doc.source.set_node(e, loc)
                    for attr in e.attrib:
                        doc.source.set_attr(e, attr, loc, generated=True)
            guarded.append(robot)

    visit(main)
    doc.yield_guarded = list(dict.fromkeys(guarded))
    return doc.yield_guarded
