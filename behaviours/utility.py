"""Small nodes the disassembly trees need around the six main behaviours: waiting in sim time, giving up
reservations after a failure, asking whether any work is left, and getting out of the others' way when the
coordinator says so."""

from __future__ import annotations

import py_trees
from py_trees.ports import PortInformation

from bt_disasm.faults.runtime import live_work

from .base import ROBOT_PORT, DisasmBehaviour

FROM_CELL = -1.0


class WaitSim(DisasmBehaviour):
    """RUNNING for ``seconds`` of sim time (py_trees' timers use the wall clock); by default the cell's
    ``coordination.idle_poll_s``, the pace at which an idle robot looks again (AwaitLook counts on it)."""

    INPUT_PORTS = {
        "seconds": PortInformation(data_type=float, required=False, default_value=FROM_CELL, description="sim-time seconds; -1: the cell's idle_poll_s")
    }
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = None

    def initialise(self) -> None:
        s = self.get_input("seconds")
        self._until = self.sv.world.time + (self.params.idle_poll_s if s == FROM_CELL else s)

    def update(self) -> py_trees.common.Status:
        return py_trees.common.Status.SUCCESS if self.sv.world.time >= self._until else py_trees.common.Status.RUNNING


class ReleaseReservations(DisasmBehaviour):
    """Give back this robot's claims on objects it does not hold, its pick corridor, and its zones."""

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = "write"

    def update(self) -> py_trees.common.Status:
        self.sv.give_back(self.robot, self.now)
        self.objects_written()
        return py_trees.common.Status.SUCCESS


class WorkRemains(DisasmBehaviour):
    """SUCCESS while objects are known and not removed, while another robot still moves (it may uncover
    more), or while another robot has not found the work done too (it may need this one to yield); FAILURE when
    the pack looks empty, every arm is at rest and every robot still up says so."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        sv = self.sv
        unfinished = self.objects.unfinished()
        if unfinished and (sv.faults is not None and sv.faults.down or self.coordinator.holdoffs.given_up):
            # what only robots that are down could take, or what every robot has given up on until something
            # is removed, is no work for anyone
            unfinished = live_work(sv, self.objects, unfinished, self.params.reach_fraction)
        if unfinished or self.objects.missing:  # missing: fell off a gripper, not found again yet
            return py_trees.common.Status.SUCCESS
        now = sv.world.time
        if any(r.controller.busy_until > now for n, r in sv.world.robots.items() if n != self.robot):
            return py_trees.common.Status.SUCCESS
        others = self.coordinator.no_work_left(self.robot)
        if others:  # they may still need this robot out of their way: it stops when they do
            self.feedback_message = f"no work left; waits for {', '.join(others)} to find the same"
            return py_trees.common.Status.SUCCESS
        return py_trees.common.Status.FAILURE


class Holding(DisasmBehaviour):
    """SUCCESS while this robot's gripper holds an object (so a failed cycle can still put it in a bin)."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = None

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
        "margin_m": PortInformation(data_type=float, required=False, default_value=FROM_CELL, description="added to the tray's footprint; -1: the cell's clear_margin_m"),
        "height_m": PortInformation(data_type=float, required=False, default_value=FROM_CELL, description="above the tray's top; -1: the cell's clear_height_m"),
    }
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = None

    def update(self) -> py_trees.common.Status:
        sv, p = self.sv, self.params
        margin = p.clear_margin_m if self.get_input("margin_m") == FROM_CELL else self.get_input("margin_m")
        height = p.clear_height_m if self.get_input("height_m") == FROM_CELL else self.get_input("height_m")
        q = sv.motion.start_q(self.robot)
        x, y, z = sv.motion.scene.arms[self.robot].kin.tool_pose(q)[:3, 3]
        over = sv.pack.over_tray(x, y, margin) and z < sv.pack.tray_top_z + height
        return py_trees.common.Status.FAILURE if over else py_trees.common.Status.SUCCESS


class SeesAwaited(DisasmBehaviour):
    """SUCCESS when this robot's last look, from where it stands, sees every place that awaits a look (where a
    lifted object lay, tracks to be seen again: ``WorldModel.awaiting_look``), or there is none; FAILURE when one
    lies out of its view or behind something, or it has not looked yet.

    Why: a robot whose work is only blocked by the others waits where it stands, looking every idle poll. Four
    robots all waiting at poses that look at their bins saw nothing for 15 s while the cells under two lifted
    ones waited to be seen (generated:101): the home view, which takes in the tray, is the one that turns
    uncovered objects into work. A robot whose view does not cover them goes home to wait and look."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        view = self.sv.last_views.get(self.robot)
        awaited = self.objects.awaiting_look()
        if not awaited:
            return py_trees.common.Status.SUCCESS
        unseen = len(awaited) if view is None else sum(not view.sees(p) for p in awaited)
        self.feedback_message = f"{unseen} of {len(awaited)} places awaiting a look out of view" if unseen else "sees what awaits a look"
        return py_trees.common.Status.FAILURE if unseen else py_trees.common.Status.SUCCESS


class YieldRequested(DisasmBehaviour):
    """SUCCESS when the coordinator has told this robot to get out of the others' way (a cycle of waits, or
    another robot blocked by this one at rest); then the tree parks it (PlanMove goal: park) and AwaitRelease
    holds it there."""

    BT_NODE_KIND = "Condition"

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = None

    def update(self) -> py_trees.common.Status:
        order = self.coordinator.yield_order(self.robot)
        if order is None:
            return py_trees.common.Status.FAILURE
        self.feedback_message = f"yield to {order.beneficiary}: {order.reason}"
        return py_trees.common.Status.SUCCESS


class AwaitRelease(DisasmBehaviour):
    """RUNNING while this robot's yield order stands (parked out of the way); SUCCESS once the coordinator
    releases it (the robot it yielded to has its object, or no longer needs the room)."""

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = None

    def initialise(self) -> None:
        self.coordinator.parked(self.robot, self.now)

    def update(self) -> py_trees.common.Status:
        if self.coordinator.released(self.robot):
            return py_trees.common.Status.SUCCESS
        order = self.coordinator.yield_order(self.robot)
        self.feedback_message = f"parked for {order.beneficiary}" if order else "parked"
        return py_trees.common.Status.RUNNING
