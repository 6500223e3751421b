"""Drop: release over a bin (the object's class's, after PlanMove goal: drop), mark the object removed, release
reservations; FAILURE, holding on, when the tool is over no bin."""

from __future__ import annotations

import py_trees
from py_trees.ports import PortInformation

from bt_disasm.worldmodel import TrackState
from bt_disasm.sim.gripper import RELEASE_CLEAR_M

from .base import ROBOT_PORT, TARGET_IN, DisasmBehaviour


class Drop(DisasmBehaviour):
    """Releases, then stays still for ``settle_s`` of sim time (the vacuum vents and the object falls clear
    of the cup before the arm moves on). FAILURE, still holding, when the tool is over no bin."""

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
        if sv.grippers[robot].held is None:
            return self.fail("nothing held")
        tool = sv.world.link_pose(robot, "tool_link")[0]
        if sv.cell.bin_at(float(tool[0]), float(tool[1])) is None:
            # a tree with no move to the bin released a cover over the pack: it fell on what it had covered,
            # was counted removed, and the run ended SUCCESS with 1 of 5 objects out
            return self.fail("not over a bin: nothing released (move there first: PlanMove goal: drop)")
        name = sv.grippers[robot].release(clear_m=RELEASE_CLEAR_M)  # clear of the cup: it falls, not hangs
        target = self.get_input("target")
        self.objects.set_state(target, TrackState.REMOVED, robot)
        self.objects_written()
        sv.world.objects[name].removed = True
        sv.motion.scene.detach(robot)
        sv.reservations.release_claims(robot, self.now)
        sv.reservations.release_zones(robot, self.now, at_home=False)
        sv.removals.dropped(robot, self.now, (float(tool[0]), float(tool[1])), self.objects.tracks[target].height_m)
        sv.log("INFO", f"{robot} dropped {name}")
        self._until = self.now + self.get_input("settle_s")
        return py_trees.common.Status.RUNNING
