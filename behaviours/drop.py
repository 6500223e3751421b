"""Drop: release over the bin of the object's class, mark the object removed, release reservations."""

from __future__ import annotations

import py_trees
from py_trees.ports import PortInformation

from bt_disasm.worldmodel import TrackState
from bt_disasm.sim.gripper import RELEASE_CLEAR_M

from .base import ROBOT_PORT, TARGET_IN, DisasmBehaviour


class Drop(DisasmBehaviour):
    """Releases, then stays still for ``settle_s`` of sim time (the vacuum vents and the object falls clear
    of the cup before the arm moves on)."""

    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "target": TARGET_IN,
        "settle_s": PortInformation(data_type=float, required=False, default_value=0.4, description="wait after release"),
    }
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = "write"

    def initialise(self) -> None:
        self._until = None

    def update(self) -> py_trees.common.Status:
        if self._until is not None:
            return py_trees.common.Status.SUCCESS if self.now >= self._until else py_trees.common.Status.RUNNING
        sv, robot = self.sv, self.robot
        name = sv.grippers[robot].release(clear_m=RELEASE_CLEAR_M)  # clear of the cup: it falls, not hangs
        if name is None:
            return self.fail("nothing held")
        target = self.get_input("target")
        self.objects.set_state(target, TrackState.REMOVED, robot)
        self.objects_written()
        sv.world.objects[name].removed = True
        sv.motion.scene.detach(robot)
        sv.reservations.release_claims(robot, self.now)
        sv.reservations.release_zones(robot, self.now, at_home=False)
        tool = sv.world.link_pose(robot, "tool_link")[0]
        sv.removals.dropped(robot, self.now, (float(tool[0]), float(tool[1])), self.objects.tracks[target].height_m)
        sv.log("INFO", f"{robot} dropped {name}")
        self._until = self.now + self.get_input("settle_s")
        return py_trees.common.Status.RUNNING
