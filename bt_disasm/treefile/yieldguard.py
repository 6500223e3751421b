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
        SubTree  (the robot's own tree, as written)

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


def _node(tag: str, attrs: dict[str, str], children: list[ET.Element] = ()) -> ET.Element:
    elem = ET.Element(tag, attrs)
    elem.extend(children)
    return elem


def _guard(subtree: ET.Element, robot: str) -> ET.Element:
    r = {"robot": robot}
    park = _node("Sequence", {"name": "park_until_released", "memory": "true"}, [
        _node("ReleaseReservations", {"name": "give_back", **r}),
        _node("PlanMove", {"name": "to_park", "goal": "park", **r}),
        _node("AwaitRelease", {"name": "parked", **r}),
    ])
    asked = _node("Sequence", {"name": "asked", "memory": "false"}, [_node(YIELD_NODE, {"name": "asked_to_yield", **r}), park])
    return _node("Selector", {"name": f"{robot}_yield_guard", "memory": "false"}, [asked, subtree])


def add_yield_guards(doc: TreeDocument, registry: Mapping[str, Any]) -> list[str]:
    """Wrap each robot's subtree (a ``SubTree`` of the main tree whose ``robot`` is a robot's name, as
    ``PerRobot`` writes it) in the default yield guard, when the document has several robots, no
    ``YieldRequested``, and ``registry`` has the guard's node types (the tree language itself knows nothing of
    robots). Returns the robots guarded (in ``doc.yield_guarded`` too); the inserted elements take their
    SubTree's source position, so a diagnostic about them points at the line that made them. Once guarded,
    a document has a ``YieldRequested``, so a second call changes nothing."""
    main = doc.trees.get(doc.main_tree_id or "")
    if (len(doc.robots) < 2 or main is None or doc.diagnostics or any(n not in registry for n in GUARD_NODES)
            or doc.root.find(f".//{YIELD_NODE}") is not None):
        return []
    parents = {child: parent for parent in main.iter() for child in parent}
    guarded: list[str] = []
    for sub in [e for e in main.iter("SubTree") if e.get("robot") in doc.robots]:
        robot = sub.get("robot")
        parent = parents[sub]
        i = list(parent).index(sub)
        parent.remove(sub)
        guard = _guard(sub, robot)
        parent.insert(i, guard)
        loc = doc.location(sub)
        for elem in guard.iter():
            if elem is not sub:
                doc.source.set_node(elem, loc)
                for attr in elem.attrib:
                    doc.source.set_attr(elem, attr, loc, generated=True)
        guarded.append(robot)
    doc.yield_guarded = guarded
    return guarded
