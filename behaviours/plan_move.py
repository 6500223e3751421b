"""PlanMove: IK goal (closest collision-free solution), OMPL plan, time parameterisation, conflict-checked
commitment, then execution over ticks in sim time (RUNNING until the arm arrives).

The geometry of a goal (pregrasp and its pick corridor, drop pose, parking pose, the detour rule) is asked of
``bt_disasm.planning``; who waits on whom is told to the coordinator. This node requests, polls and cancels.
"""

from __future__ import annotations

import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.planning import pick
from bt_disasm.planning.errors import BlockedError, ConflictError, MotionError
from bt_disasm.planning.parking import parking_pose

from .base import ROBOT_PORT, DisasmBehaviour

GOALS = ("pregrasp", "drop", "home", "park")


class PlanMove(DisasmBehaviour):
    """Move to ``goal`` (pregrasp over the target, drop over its bin, home, park out of the others' way): IK,
    OMPL, timing, conflict-checked commitment; RUNNING until the arm arrives, FAILURE if no motion can be
    found, a protective stop hits, or (while still waiting to start, hands free) the coordinator asks this
    robot to yield."""

    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "goal": PortInformation(data_type=str, required=True, description="pregrasp | drop | home | park"),
        "target": PortInformation(data_type=int, required=False, default_value=0, description="track id (pregrasp, drop)"),
        "planner": PortInformation(data_type=str, required=False, default_value="", description="OMPL planner; empty: the run's default"),
        "escape": PortInformation(
            data_type=bool, required=False, default_value=False,
            description="if the arm starts in collision with perceived objects (stopped in the pack), lift straight up first",
        ),
    }
    OUTPUT_PORTS = {}

    def initialise(self) -> None:
        p = self.params
        self._segment = None
        self._error: str | None = None
        self._planned = False
        self._retry_at = self.now
        self._give_up_at = self.now + p.conflict_give_up_s
        self._detour_until = self.now + p.detour_wait_s
        self._corridor = None
        self._drop_poses: list[np.ndarray] = []
        self._replan = False  # the committed segment is an escape lift: plan the move itself after it
        self._last_plan = None  # (situation, goal_q, trajectory): a retry in the same situation reuses the plan
        self._escaped = False
        if self.get_input("goal") == "pregrasp":
            self.sv.motion.scene.release(self.robot)

    def terminate(self, new_status: py_trees.common.Status) -> None:
        # a pregrasp reached keeps its pick corridor for VacuumGrasp; any other end gives it back
        if self.get_input("goal") == "pregrasp" and new_status != py_trees.common.Status.SUCCESS and self.services is not None:
            self.sv.motion.scene.release(self.robot)

    def _what(self) -> str:
        goal = self.get_input("goal")
        tr = self.objects.tracks.get(self.get_input("target")) if goal in ("pregrasp", "drop") else None
        return f"{goal} ({tr.label})" if tr is not None else goal

    def _try_plan(self) -> None:
        goal = self.get_input("goal")
        try:
            self._segment = self._plan()
            self._planned = True
            if goal == "pregrasp":
                tr = self.objects.tracks[self.get_input("target")]
                self.sv.removals.approached(self.robot, tr.id, tr.object_class, self.now)
        except ConflictError as e:
            if e.blockers:
                self.coordinator.blocked(self.robot, e.blockers, self._what(), "their motion or rest", self.now)
            if self.now >= self._give_up_at:
                self._error = str(e)
            self._retry_at = self.now + self.params.conflict_retry_s
            self.feedback_message = f"waiting: {e}"
        except (MotionError, KeyError) as e:
            self._error = str(e)
            blocked = isinstance(e, BlockedError)
            if blocked and e.blockers:
                self.coordinator.blocked(self.robot, e.blockers, self._what(), "rest pose or claimed corridor", self.now)
            if goal == "pregrasp":
                start = self.sv.motion.start_q(self.robot)
                from_home = self.sv.motion.at_home(self.robot)
                self.coordinator.hold_off(self.robot, self.get_input("target"), self.now, blocked, e.blockers if blocked else frozenset(), from_home)
                if not blocked:
                    self.coordinator.failed_from(self.robot, start.tobytes())
            elif goal == "park":
                self.coordinator.cancel_yield(self.robot, self.now, str(e))

    def _goal_q(self, goal: str) -> np.ndarray:
        sv, robot, p = self.sv, self.robot, self.params
        motion = sv.motion
        q_ref = motion.start_q(robot)
        if goal == "home":
            return np.asarray(sv.cell.robot(robot).home_q, dtype=float)
        if goal == "park":
            q = parking_pose(motion, sv.cell, sv.pack, robot)
            if q is None:
                raise MotionError(f"{robot}: no free parking pose")
            return q
        if goal not in ("pregrasp", "drop"):
            raise MotionError(f"unknown goal '{goal}' (goals: {', '.join(GOALS)})")
        tr = self.objects.tracks[self.get_input("target")]
        if goal == "drop":
            self._drop_poses = pick.drop_poses(motion, sv.cell, robot, tr, p.drop_fit_m, sv.removals.drop_points())
            return motion.ik_goal(robot, self._drop_poses, q_ref)
        ignore = pick.stack_bodies(motion, self.objects, tr, p.hover_m)
        others = motion.others_rest(robot)

        def corridor_clear(q, T):  # the descent below this pose and the lift must be free too
            corridor = pick.pick_corridor(motion, sv.cell, sv.pack, robot, tr, q, T, ignore, p.hover_m)
            if corridor is None:
                return frozenset()
            blockers = motion.scene.claim_blockers(robot, *corridor, others, motion.opts.robot_margin)
            if blockers:
                return blockers  # only these robots are in the way of the descent or the lift
            self._corridor = corridor
            return True

        return pick.pregrasp_goal(motion, sv.cell, robot, tr, q_ref, accept=corridor_clear)

    def _plan(self):
        sv, robot = self.sv, self.robot
        goal = self.get_input("goal")
        motion = sv.motion
        motion.sync()
        if goal != "pregrasp" and motion.held_in_place(robot):
            # a lift that never happened (blocked, then given up): straight up first
            T = pick.lift_pose(sv.cell, sv.pack, motion.scene.arms[robot].kin.tool_pose(motion.start_q(robot)))
            segment = motion.commit(robot, motion.cartesian(robot, [T], frozenset(), "escape", check_held=False), "escape")
            self._replan = True
            return segment
        if self.get_input("escape") and not self._escaped and not motion.scene.state_valid(
            robot, motion.start_q(robot), motion.others_rest(robot), frozenset(), motion.opts.robot_margin
        ):
            # stopped in the pack (a robot gone down): straight up clear of what it may touch, then plan
            self._escaped = True
            T = pick.lift_pose(sv.cell, sv.pack, motion.scene.arms[robot].kin.tool_pose(motion.start_q(robot)))
            touched = frozenset(motion.scene.track_bodies.values())
            segment = motion.commit(robot, motion.cartesian(robot, [T], touched, "escape", check_held=False), "escape")
            self._replan = True
            return segment
        # a retry (after a conflict with the others' commitments or a detour wait) in the same situation as the
        # last attempt (same start, same rests of the others, same scene) plans the same: reuse that plan and
        # only check its timing again
        situation = motion.situation(robot)
        if self._last_plan is not None and self._last_plan[0] == situation:
            goal_q, traj = self._last_plan[1], self._last_plan[2]
        else:
            goal_q = self._goal_q(goal)
            if np.max(np.abs(goal_q - motion.start_q(robot))) < 1e-6:
                return None
            planner = self.get_input("planner") or None
            if goal == "drop":  # over the bin any posture will do: another one if the nearest has no path
                goal_q, traj = motion.plan_to_any(robot, goal_q, self._drop_poses, goal, planner)
            else:
                traj = motion.plan_to(robot, goal_q, goal, planner=planner)
            self._last_plan = (situation, goal_q, traj)
        if self.now < self._detour_until and motion.others_rest(robot):
            pick.check_detour(motion, robot, goal, goal_q, traj.duration, self.params.detour_ratio, self.params.detour_slack_s)
        segment = motion.commit(robot, traj, goal)
        if goal == "pregrasp" and self._corridor is not None:
            motion.scene.claim(robot, *self._corridor)  # the others keep out of the coming descent and lift
        return segment

    def update(self) -> py_trees.common.Status:
        goal = self.get_input("goal")
        if goal == "pregrasp" and not self._planned and self.holds(self.get_input("target")):
            self.feedback_message = "holds it already: nothing to approach"
            return py_trees.common.Status.SUCCESS
        if goal == "drop" and self.sv.grippers[self.robot].held is None:
            return self.fail("nothing held to put away (the object slipped off the cup)")
        if not self._planned and self._error is None and goal != "park" and self.asked_to_yield() and self.sv.grippers[self.robot].held is None:
            return self.fail("yielding: the coordinator asks this robot to get out of the way")
        if not self._planned and self._error is None and self.now >= self._retry_at:
            self._try_plan()
        if self._error is not None:
            return self.fail(self._error)
        if not self._planned:
            return py_trees.common.Status.RUNNING
        if self._segment is not None and self._segment.aborted:
            return self.fail("protective stop")
        if self._replan and self.now >= self._segment.end:
            self._replan, self._planned, self._segment = False, False, None
            return py_trees.common.Status.RUNNING
        if self._segment is None or self.now >= self._segment.end:
            if goal == "home":
                self.sv.reservations.release_zones(self.robot, self.now, at_home=True)
                self.sv.removals.home(self.robot, self.now)
            elif goal == "park":
                self.coordinator.parked(self.robot, self.now)
            return py_trees.common.Status.SUCCESS
        self.feedback_message = f"moving to {goal} until t={self._segment.end:.2f}"
        return py_trees.common.Status.RUNNING
