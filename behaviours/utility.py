"""Small nodes the disassembly trees need around the six main behaviours: waiting in sim time, giving up
reservations after a failure, and asking whether any work is left."""

from __future__ import annotations

import py_trees
from py_trees.ports import PortInformation

from .base import ROBOT_PORT, DisasmBehaviour


class WaitSim(DisasmBehaviour):
    """RUNNING for ``seconds`` of sim time (py_trees' timers use the wall clock)."""

    INPUT_PORTS = {"seconds": PortInformation(data_type=float, required=True, description="sim-time seconds")}
    OUTPUT_PORTS = {}

    def initialise(self) -> None:
        self._until = self.sv.world.time + self.get_input("seconds")

    def update(self) -> py_trees.common.Status:
        return py_trees.common.Status.SUCCESS if self.sv.world.time >= self._until else py_trees.common.Status.RUNNING


class ReleaseReservations(DisasmBehaviour):
    """Give back this robot's claims on objects it does not hold, its pick corridor, and its zones."""

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        sv = self.sv
        sv.reservations.release_claims(self.robot, self.now)
        sv.motion.scene.release(self.robot)  # and any pick corridor
        if sv.grippers[self.robot].held is None:
            sv.reservations.release_zones(self.robot, self.now)
        rec = sv.current.get(self.robot)
        if rec is not None and rec.t_drop is None and sv.grippers[self.robot].held is None:
            sv.records.remove(rec)  # an aborted attempt is not a removal
            sv.current.pop(self.robot)
        return py_trees.common.Status.SUCCESS


class WorkRemains(DisasmBehaviour):
    """SUCCESS while objects are known and not removed, or while another robot still moves (it may uncover
    more); FAILURE when the pack looks empty and every arm is at rest."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        sv = self.sv
        if sv.model.unfinished():
            return py_trees.common.Status.SUCCESS
        now = sv.world.time
        if any(r.controller.busy_until > now for n, r in sv.world.robots.items() if n != self.robot):
            return py_trees.common.Status.SUCCESS
        return py_trees.common.Status.FAILURE


class Holding(DisasmBehaviour):
    """SUCCESS while this robot's gripper holds an object (so a failed cycle can still put it in a bin)."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        held = self.sv.grippers[self.robot].held is not None
        return py_trees.common.Status.SUCCESS if held else py_trees.common.Status.FAILURE


class ClearOfPack(DisasmBehaviour):
    """SUCCESS when this robot's tool, where the arm will rest, is out of the space where the picks happen: not
    over the tray's footprint (grown by ``margin_m``) below ``height_m`` above the tray's top (home poses look
    down from higher up). A robot that waits for blocked work must not wait there: left at a pregrasp whose
    pick failed, it would stand in the way of the very robots it waits for."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "margin_m": PortInformation(data_type=float, required=False, default_value=0.1, description="added to the tray's footprint"),
        "height_m": PortInformation(data_type=float, required=False, default_value=0.3, description="above the tray's top"),
    }
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        sv = self.sv
        q = sv.motion.start_q(self.robot)
        x, y, z = sv.motion.scene.arms[self.robot].kin.tool_pose(q)[:3, 3]
        over = sv.pack.over_tray(x, y, self.get_input("margin_m")) and z < sv.pack.tray_top_z + self.get_input("height_m")
        return py_trees.common.Status.FAILURE if over else py_trees.common.Status.SUCCESS
