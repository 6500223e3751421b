"""Drop: release over the bin of the object's class, mark the object removed, release reservations."""

from __future__ import annotations

import py_trees

from bt_disasm.worldmodel import TrackState

from .base import ROBOT_PORT, TARGET_IN, DisasmBehaviour


class Drop(DisasmBehaviour):
    INPUT_PORTS = {"robot": ROBOT_PORT, "target": TARGET_IN}
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        sv, robot = self.sv, self.robot
        name = sv.grippers[robot].release()
        if name is None:
            return self.fail("nothing held")
        target = self.get_input("target")
        sv.model.set_state(target, TrackState.REMOVED, robot)
        sv.world.objects[name].removed = True
        sv.motion.scene.detach(robot)
        sv.reservations.release_claims(robot, self.now)
        sv.reservations.release_zones(robot, self.now, at_home=False)
        rec = sv.current.get(robot)
        if rec is not None:
            rec.t_drop = self.now
        sv.log("INFO", f"{robot} dropped {name}")
        return py_trees.common.Status.SUCCESS
