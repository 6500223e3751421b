"""RankTargets and its conditions: ask the coordination service's allocation which target this robot may take.

The rule itself (the paper's class precedence, or the physical cost with its named weights) lives in
``bt_disasm.coordination.allocation``; these nodes only ask it and write the answer to a port.
"""

from __future__ import annotations


import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.config import UR10_REACH_M
from bt_disasm.coordination.allocation import RobotSite, policy_named, rank_candidates
from bt_disasm.worldmodel import TrackState

from .base import ROBOT_PORT, DisasmBehaviour

FROM_CELL = -1.0  # a numeric port left at this takes the cell's coordination parameter


class RankTargets(DisasmBehaviour):
    """``precedence: class`` is the paper's rule (nothing of a lower class while a higher one remains, then
    nearest first); ``physical`` makes every uncovered object a candidate, ordered by the physical cost (see
    ``PhysicalCost``). A robot only takes objects it has a bin for."""

    PORT_CHOICES = {"precedence": ("class", "physical")}  # checked by the tree validator (the port is a str)
    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "reach_fraction": PortInformation(
            data_type=float, required=False, default_value=FROM_CELL, description="of the 1.3 m UR10 reach; -1: the cell's coordination.reach_fraction"
        ),
        "precedence": PortInformation(data_type=str, required=False, default_value="class", description="class | physical"),
        "class_step_m": PortInformation(
            data_type=float, required=False, default_value=FROM_CELL, description="physical: extra distance per class of priority; -1: the cell's"
        ),
    }
    OUTPUT_PORTS = {"target": PortInformation(data_type=int, required=True, description="chosen track id")}
    OBJECTS_ACCESS = "write"  # gives back a claim its robot left behind (update)

    def _port_or_param(self, port: str, param: str) -> float:
        v = self.get_input(port)
        return getattr(self.params, param) if v == FROM_CELL else float(v)

    def _site(self, name: str) -> RobotSite:
        cell = self.sv.cell
        return RobotSite(name, cell.robot(name).base_xyz, frozenset(b.object_class for b in cell.bins if b.serves(name)))

    def candidates(self, blocked_count: bool = False) -> list:
        """Targets this robot may take now, best first (``blocked_count``: also those only other robots are
        in the way of)."""
        sv, model = self.sv, self.objects
        policy = policy_named(self.get_input("precedence"), self.params, self._port_or_param("class_step_m", "class_step_m"))
        ranked = rank_candidates(
            self._site(self.robot),
            [self._site(r.name) for r in sv.cell.robots if r.name != self.robot and not (sv.faults and sv.faults.is_down(r.name))],
            model.active(),
            sv.pack.classes,
            policy,
            self.coordinator.holdoffs,
            self.now,
            model.covered,
            self._port_or_param("reach_fraction", "reach_fraction") * UR10_REACH_M,
            include_blocked=blocked_count,
        )
        return [c.track for c in ranked]

    def update(self) -> py_trees.common.Status:
        sv, robot = self.sv, self.robot
        held = self.objects.grasped_by(robot) if sv.grippers[robot].held is not None else None
        if held is not None:  # what it holds goes first: its move to the bin failed, and the tree has no branch for it
            self._set_output("target", held.id)
            self.feedback_message = f"putting away {held.label} first"
            return py_trees.common.Status.SUCCESS
        if sv.grippers[robot].held is None and any(t.owner == robot and t.state == TrackState.CLAIMED for t in self.objects.active()):
            # choosing again with free hands: the attempt that claimed it ended without it (a tree with no
            # recovery branch, ReleaseReservations, left its claim behind, and nobody could take the target)
            sv.give_back(robot, self.now, zones=False)
            self.objects_written()
        cands = self.candidates()
        self.coordinator.chose(robot, bool(cands))
        if not cands:
            self.feedback_message = "no reachable candidate"
            return py_trees.common.Status.FAILURE
        self._set_output("target", cands[0].id)
        self.feedback_message = f"target {cands[0].label}"
        return py_trees.common.Status.SUCCESS


class TargetKnown(RankTargets):
    """SUCCESS when ``enabled`` and this robot already knows a target it may take now (what RankTargets would
    choose from): after a drop it can go from the bin straight to it instead of first going home to look.
    The look from home is what uncovers objects nobody has seen, so without such a target the robot goes.
    ``blocked_count``: a target that only other robots are in the way of counts too (waiting for it, the robot
    stays where it is instead of going home and back), unless the coordinator says this robot may not wait where
    it stands (it has just failed to reach a target from there)."""

    BT_NODE_KIND = "Condition"
    OBJECTS_ACCESS = "read"

    INPUT_PORTS = {
        **RankTargets.INPUT_PORTS,
        "enabled": PortInformation(data_type=bool, required=False, default_value=True, description="false: always FAILURE"),
        "blocked_count": PortInformation(
            data_type=bool, required=False, default_value=False, description="a target only other robots are in the way of counts"
        ),
    }
    OUTPUT_PORTS = {}

    def update(self) -> py_trees.common.Status:
        if not self.get_input("enabled"):
            return py_trees.common.Status.FAILURE
        if self.get_input("blocked_count") and not self.coordinator.may_wait_at(self.robot, self.sv.motion.start_q(self.robot).tobytes()):
            self.feedback_message = "failed to reach a target from here"
            return py_trees.common.Status.FAILURE
        cands = self.candidates(blocked_count=self.get_input("blocked_count"))
        self.feedback_message = f"next: {cands[0].label}" if cands else "nothing known"
        return py_trees.common.Status.SUCCESS if cands else py_trees.common.Status.FAILURE


class AwaitLook(TargetKnown):
    """After a drop with nothing known to take: wait where it is (RUNNING) for another robot's look from home
    instead of going home to look itself, when that look comes sooner than this robot could get home; SUCCESS as
    soon as a target may be taken, FAILURE (go home after all) when no such look comes, it brought nothing, or
    the coordinator asks this robot to yield.

    Why: what a robot uncovers (the cell under the one it lifted) must be seen afresh before anyone picks it,
    and every robot's home view serves all of them. The others go home anyway; their look serves this robot
    too. A robot resting at home looks again every ``idle_poll_s``; this waits that long past the other's
    arrival, plus ``look_slack_s``."""

    def initialise(self) -> None:
        sv, robot = self.sv, self.robot
        self._until = -1.0
        self._known: tuple | None = None  # (model version, recheck time, whether a target may be taken)
        if not self.get_input("enabled"):
            return
        now = self.now
        looks = [
            max(now, sv.world.robots[o.name].controller.busy_until)
            for o in sv.cell.robots
            # at home or on its way there: it looks on arrival
            if o.name != robot and not (sv.faults and sv.faults.is_down(o.name)) and sv.motion.at_home(o.name)
        ]
        if not looks:
            return
        trip = sv.motion.direct_duration(robot, np.asarray(sv.cell.robot(robot).home_q, dtype=float))
        if trip is not None and min(looks) - now < trip:
            self._until = min(looks) + self.params.idle_poll_s + self.params.look_slack_s

    def _target_known(self) -> bool:
        """``candidates()`` is non-empty, recomputed only when it can have changed (ticked every step while
        waiting): the world model changed (a look, a claim, a grasp) or one of this robot's hold-offs ran out."""
        now = self.now
        if self._known is None or self._known[0] != self.objects.version or now >= self._known[1]:
            self._known = (self.objects.version, self.coordinator.holdoffs.next_expiry(self.robot, now), bool(self.candidates()))
        return self._known[2]

    def update(self) -> py_trees.common.Status:
        if not self.get_input("enabled"):
            return py_trees.common.Status.FAILURE
        if self._target_known():
            self.feedback_message = "a look brought a target"
            return py_trees.common.Status.SUCCESS
        if self.now >= self._until or self.asked_to_yield():
            self.feedback_message = "no look from another robot comes sooner than the way home"
            return py_trees.common.Status.FAILURE
        self.feedback_message = f"waiting for another robot's look until t={self._until:.2f}"
        return py_trees.common.Status.RUNNING


