"""RankTargets: the paper's rule: class priority, then Euclidean distance, within 85% of the reach."""

from __future__ import annotations

import math

import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.config import UR10_REACH_M
from bt_disasm.worldmodel import TrackState

from .base import ROBOT_PORT, DisasmBehaviour


YIELD_WEIGHT = 0.5  # how strongly a robot leaves a target to another robot that is nearer to it
CROWD_RADIUS_M = 0.35  # targets this close to one another robot is picking crowd it (arms too close to work)
CROWD_WEIGHT = 1.0


class RankTargets(DisasmBehaviour):
    """``precedence: class`` is the paper's rule (nothing of a lower class while a higher one remains);
    ``physical`` makes every uncovered object a candidate, ordered by distance (plus ``class_step_m`` per class
    of priority: 0 by default, since sending every robot to the screws first crowds them into the middle of the
    pack while the leaf-cell stacks, the longest chains of work, wait), by how much
    nearer another robot is (so robots keep to their side and none idles while reachable work remains), and
    away from the targets the others are picking (arms side by side over neighbouring stacks block each other). A robot
    only takes objects it has a bin for."""

    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "reach_fraction": PortInformation(data_type=float, required=False, default_value=0.85, description="of the 1.3 m UR10 reach"),
        "precedence": PortInformation(data_type=str, required=False, default_value="class", description="class | physical"),
        "class_step_m": PortInformation(
            data_type=float, required=False, default_value=0.0, description="physical: extra distance per class of priority"
        ),
    }
    OUTPUT_PORTS = {"target": PortInformation(data_type=int, required=True, description="chosen track id")}

    def candidates(self, blocked_count: bool = False) -> list:
        """Targets this robot may take now, best first (``blocked_count``: also those only other robots are
        in the way of)."""
        sv = self.sv
        rc = sv.cell.robot(self.robot)
        shoulder = np.array([rc.base_xyz[0], rc.base_xyz[1], rc.base_xyz[2] + 0.1273])
        reach = self.get_input("reach_fraction") * UR10_REACH_M
        priority = {c: i for i, c in enumerate(sv.pack.classes)}
        active = sv.model.active()
        if not active:
            return []
        mode = self.get_input("precedence")
        if mode not in ("class", "physical"):
            raise ValueError(f"precedence '{mode}' should be class or physical")
        # strict precedence by class: nothing of a lower class while a higher one is still in the pack
        top = min(priority.get(t.object_class, len(priority)) for t in active)
        out = []
        for t in active:
            rank = priority.get(t.object_class, len(priority))
            if t.state != TrackState.DETECTED or (mode == "class" and rank != top):
                continue
            if sv.unreachable.get((self.robot, t.id), -1.0) > self.now:
                continue  # this robot just failed to reach it: try the next best one
            if not blocked_count and sv.blocked.get((self.robot, t.id), -1.0) > self.now:
                continue  # other robots are in the way: try another one meanwhile
            if t.occluded:
                continue  # seen only in part behind an arm or a carried object: wait for a clear view
            if t.stale:
                continue  # seen before what lay on it was lifted away: look again first
            if sv.model.covered(t) or np.linalg.norm(t.grasp_point - shoulder) > reach:
                continue
            if not sv.cell.has_bin(self.robot, t.object_class):
                continue  # nowhere to put it: a robot with a bin for that class will take it
            out.append(t)
        base = np.array(rc.base_xyz)
        others = [r for r in sv.cell.robots if r.name != self.robot]
        busy_at = [t.grasp_point[:2] for t in active if t.state in (TrackState.CLAIMED, TrackState.GRASPED) and t.owner != self.robot]

        class_step = self.get_input("class_step_m")

        def cost(t) -> tuple:
            mine = math.dist(t.grasp_point, base)
            if mode == "class":
                return (mine, t.id)
            nearest_other = min(
                (math.dist(t.grasp_point, o.base_xyz) for o in others if sv.cell.has_bin(o.name, t.object_class)), default=math.inf
            )
            crowd = sum(max(0.0, CROWD_RADIUS_M - math.dist(t.grasp_point[:2], p)) for p in busy_at)
            c = priority.get(t.object_class, len(priority)) * class_step + mine + YIELD_WEIGHT * max(0.0, mine - nearest_other) + CROWD_WEIGHT * crowd
            return (round(c, 9), t.id)

        out.sort(key=cost)
        return out

    def update(self) -> py_trees.common.Status:
        cands = self.candidates()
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
    stays where it is instead of going home and back)."""

    BT_NODE_KIND = "Condition"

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
        cands = self.candidates(blocked_count=self.get_input("blocked_count"))
        self.feedback_message = f"next: {cands[0].label}" if cands else "nothing known"
        return py_trees.common.Status.SUCCESS if cands else py_trees.common.Status.FAILURE


LOOK_SLACK_S = 0.6  # a robot resting at home looks again every half second (the wait in its tree)


class AwaitLook(TargetKnown):
    """After a drop with nothing known to take: wait where it is (RUNNING) for another robot's look from home
    instead of going home to look itself, when that look comes sooner than this robot could get home; SUCCESS as
    soon as a target may be taken, FAILURE (go home after all) when no such look comes or it brought nothing.

    Why: what a robot uncovers (the cell under the one it lifted) must be seen afresh before anyone picks it,
    and every robot's home view serves all of them. With a stack or two per robot that meant a trip home every
    second pick; at velocity scaling 0.1 a trip home costs some 10 s, and in a three-robot cell a third of all
    motion went into them. The others go home anyway; their look serves this robot too."""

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
            if o.name != robot and np.allclose(sv.world.robots[o.name].controller.final_q, o.home_q, atol=1e-6)
        ]
        if not looks:
            return
        trip = sv.motion.direct_duration(robot, np.asarray(sv.cell.robot(robot).home_q, dtype=float))
        if trip is not None and min(looks) - now < trip:
            self._until = min(looks) + LOOK_SLACK_S

    def _target_known(self) -> bool:
        """``candidates()`` is non-empty, recomputed only when it can have changed (ticked every step while
        waiting): the world model changed (a look, a claim, a grasp) or one of this robot's hold-offs ran out."""
        sv, now = self.sv, self.now
        if self._known is None or self._known[0] != sv.model.version or now >= self._known[1]:
            holds = [t for (r, _), t in (*sv.blocked.items(), *sv.unreachable.items()) if r == self.robot and t > now]
            self._known = (sv.model.version, min(holds, default=math.inf), bool(self.candidates()))
        return self._known[2]

    def update(self) -> py_trees.common.Status:
        if not self.get_input("enabled"):
            return py_trees.common.Status.FAILURE
        if self._target_known():
            self.feedback_message = "a look brought a target"
            return py_trees.common.Status.SUCCESS
        if self.now >= self._until:
            self.feedback_message = "no look from another robot comes sooner than the way home"
            return py_trees.common.Status.FAILURE
        self.feedback_message = f"waiting for another robot's look until t={self._until:.2f}"
        return py_trees.common.Status.RUNNING
