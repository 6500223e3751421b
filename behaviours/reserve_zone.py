"""ReserveZone: claim the target object and the workspace zones the robot will enter (RUNNING while busy)."""

from __future__ import annotations

import py_trees
from py_trees.ports import PortInformation

from .base import ROBOT_PORT, TARGET_IN, DisasmBehaviour


class ReserveZone(DisasmBehaviour):
    """Claim the target (FAILURE if another robot has it) and the listed zones (RUNNING while they are taken)."""

    PORT_CHOICES = {"hold": ("until_exit", "until_home")}  # checked by the tree validator (the port is a str)
    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "target": TARGET_IN,
        "zones": PortInformation(data_type=str, required=False, default_value="", description="comma-separated zone names; empty: claim the object only"),
        "hold": PortInformation(data_type=str, required=False, default_value="until_exit", description="until_exit (released when the robot has left with the object) | until_home (the whole cycle, as the paper)"),
    }
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = "write"  # a claim changes the object's state

    def update(self) -> py_trees.common.Status:
        sv = self.sv
        robot, target = self.robot, self.get_input("target")
        held = self.holds(target)  # its own already: nothing to claim, its removal has started
        if not held and not sv.reservations.claim(target, robot, self.now):
            return self.fail(f"target {target} is taken")
        self.objects_written()
        zones = [z.strip() for z in self.get_input("zones").split(",") if z.strip()]
        try:
            got = sv.reservations.reserve(robot, zones, self.now, self.get_input("hold"))
        except KeyError as e:
            return self.fail(str(e))
        if not got:
            self.feedback_message = f"waiting for zone(s) {', '.join(zones)}"
            return py_trees.common.Status.RUNNING
        if not held:
            sv.removals.started(robot, target, self.objects.tracks[target].object_class, self.now)
        return py_trees.common.Status.SUCCESS
