"""Common base of bt_disasm behaviours: py_trees ports plus the services handed over in ``setup``.

Why PortsMixin: py_trees' own typed ports carry the blackboard wiring that tree files declare
(``target: "{target}"``), so remapping, namespaces per robot and constant values work exactly as in
BehaviorTree.CPP without a second mechanism.
"""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.ports import PortInformation, PortsMixin

from bt_disasm.services import Services

ROBOT_PORT = PortInformation(data_type=str, required=True, description="robot this node acts for")
TARGET_IN = PortInformation(data_type=int, required=True, description="world-model track id of the target")


class DisasmBehaviour(PortsMixin, py_trees.behaviour.Behaviour):
    """Abstract: subclasses declare INPUT_PORTS / OUTPUT_PORTS (that also registers them by class name)."""

    def __init__(self, name: str, behaviour_class_name: str | None = None, **kwargs: Any):
        super().__init__(name=name, behaviour_class_name=behaviour_class_name, **kwargs)
        self.services: Services | None = None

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
    def robot(self) -> str:
        return self.get_input("robot")

    @property
    def now(self) -> float:
        return self.sv.world.time

    def fail(self, message: str) -> py_trees.common.Status:
        self.feedback_message = message
        self.sv.log("WARN", f"{self.robot}/{self.name}: {message}")
        return py_trees.common.Status.FAILURE
