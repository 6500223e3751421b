"""Common base of bt_disasm behaviours: py_trees ports, the shared object list on the blackboard, and the
services handed over in ``setup``.

Why PortsMixin: py_trees' own typed ports carry the blackboard wiring that tree files declare
(``target: "{target}"``), so remapping, namespaces per robot and constant values work exactly as in
BehaviorTree.CPP without a second mechanism. Why a blackboard client for ``/objects``: the shared object list
is the one piece of state the design puts on the blackboard; each node declares whether it reads or writes
it, so py_trees' blackboard tools (and the recording) show who does what to it.
"""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.ports import PortInformation, PortsMixin

from bt_disasm.coordination import CoordinationParams, Coordinator
from bt_disasm.services import Services
from bt_disasm.worldmodel import TrackState, WorldModel

ROBOT_PORT = PortInformation(data_type=str, required=True, description="robot this node acts for")
TARGET_IN = PortInformation(data_type=int, required=True, description="world-model track id of the target")
OBJECTS_KEY = "/objects"


class DisasmBehaviour(PortsMixin, py_trees.behaviour.Behaviour):
    """Abstract: subclasses declare INPUT_PORTS / OUTPUT_PORTS (that also registers them by class name) and
    ``OBJECTS_ACCESS`` (None, "read" or "write": what they do to the shared object list)."""

    OBJECTS_ACCESS: str | None = "read"

    def __init__(self, name: str, behaviour_class_name: str | None = None, **kwargs: Any):
        super().__init__(name=name, behaviour_class_name=behaviour_class_name, **kwargs)
        self.services: Services | None = None
        self._objects_bb = None
        if self.OBJECTS_ACCESS is not None:
            access = py_trees.common.Access.WRITE if self.OBJECTS_ACCESS == "write" else py_trees.common.Access.READ
            self._objects_bb = self.attach_blackboard_client(name=f"{name}.objects")
            self._objects_bb.register_key(key=OBJECTS_KEY, access=access)

    def setup(self, **kwargs: Any) -> None:
        services = kwargs.get("services")
        if not isinstance(services, Services):
            raise RuntimeError(f"{self.name}: setup() needs services=Services(...)")
        self.services = services

    @property
    def sv(self) -> Services:
        assert self.services is not None, "setup() was not called"
        return self.services

    @property
    def objects(self) -> WorldModel:
        """The shared object list, read from the blackboard (``/objects``)."""
        assert self._objects_bb is not None, f"{type(self).__name__} declares no access to {OBJECTS_KEY}"
        return self._objects_bb.get(OBJECTS_KEY)

    def objects_written(self) -> None:
        """Tell the blackboard this node changed the object list (its activity stream shows the write)."""
        self._objects_bb.set(OBJECTS_KEY, self.objects, overwrite=True)

    @property
    def coordinator(self) -> Coordinator:
        return self.sv.coordinator

    @property
    def params(self) -> CoordinationParams:
        return self.sv.coordinator.params

    @property
    def robot(self) -> str:
        return self.get_input("robot")

    @property
    def now(self) -> float:
        return self.sv.world.time

    def holds(self, track_id: int | None) -> bool:
        """This robot's cup holds the object of ``track_id``: the steps of a pick up to the grasp are done. A tree
        with no branch of its own for an object still held (its move to the bin failed) chooses it again
        (RankTargets), and ReserveZone, PlanMove to its pregrasp and VacuumGrasp then succeed at once, so the
        pick's own move to the bin is tried again."""
        tr = self.objects.tracks.get(track_id) if track_id is not None else None
        return (tr is not None and tr.state == TrackState.GRASPED and tr.owner == self.robot
                and self.sv.grippers[self.robot].held is not None)

    def asked_to_yield(self) -> bool:
        """Has the coordinator told this robot to get out of the others' way? (Nodes that wait poll this.)"""
        return self.coordinator.yield_order(self.robot) is not None

    def fail(self, message: str) -> py_trees.common.Status:
        self.feedback_message = message
        self.sv.log("WARN", f"{self.robot}/{self.name}: {message}")
        return py_trees.common.Status.FAILURE
