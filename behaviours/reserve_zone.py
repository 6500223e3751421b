"""ReserveZone: claim the target object and the workspace zones the robot will enter (RUNNING while busy)."""

from __future__ import annotations

import py_trees
from py_trees.ports import PortInformation

from bt_disasm.services import ObjectRecord

from .base import ROBOT_PORT, TARGET_IN, DisasmBehaviour


class ReserveZone(DisasmBehaviour):
    """Claim the target (FAILURE if another robot has it) and the listed zones (RUNNING while they are taken)."""

    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "target": TARGET_IN,
        "zones": PortInformation(data_type=str, required=False, default_value="", description="comma-separated zone names; empty: claim the object only"),
        "hold": PortInformation(data_type=str, required=False, default_value="until_exit", description="until_exit (released when the robot has left with the object) | until_home (the whole cycle, as the paper)"),
    }
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        sv = self.sv
        robot, target = self.robot, self.get_input("target")
        if not sv.reservations.claim(target, robot, self.now):
            return self.fail(f"target {target} is taken")
        zones = [z.strip() for z in self.get_input("zones").split(",") if z.strip()]
        try:
            got = sv.reservations.reserve(robot, zones, self.now, self.get_input("hold"))
        except KeyError as e:
            return self.fail(str(e))
        if not got:
            self.feedback_message = f"waiting for zone(s) {', '.join(zones)}"
            return py_trees.common.Status.RUNNING
        tr = sv.model.tracks[target]
        if sv.current.get(robot) is None or sv.current[robot].track_id != target:
            rec = ObjectRecord(track_id=target, object_class=tr.object_class, robot=robot, t_start=self.now)
            sv.current[robot] = rec
            sv.records.append(rec)
        return py_trees.common.Status.SUCCESS
