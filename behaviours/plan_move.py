"""PlanMove: IK goal (closest collision-free solution), OMPL plan, time parameterisation, conflict-checked
commitment, then execution over ticks in sim time (RUNNING until the arm arrives)."""

from __future__ import annotations

import dataclasses

import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.planning.errors import MotionError

from .base import ROBOT_PORT, DisasmBehaviour

GOALS = ("pregrasp", "drop", "home")


class PlanMove(DisasmBehaviour):
    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "goal": PortInformation(data_type=str, required=True, description="pregrasp | drop | home"),
        "target": PortInformation(data_type=int, required=False, default_value=0, description="track id (pregrasp, drop)"),
        "planner": PortInformation(data_type=str, required=False, default_value="", description="OMPL planner; empty: the run's default"),
    }
    OUTPUT_PORTS = {}

    def initialise(self) -> None:
        self._segment = None
        self._error: str | None = None
        try:
            self._segment = self._plan()
        except (MotionError, KeyError) as e:
            self._error = str(e)

    def _goal_q(self, goal: str) -> np.ndarray:
        sv, robot = self.sv, self.robot
        motion = sv.motion
        q_ref = motion.start_q(robot)
        if goal == "home":
            return np.asarray(sv.cell.robot(robot).home_q, dtype=float)
        tr = sv.model.tracks[self.get_input("target")]
        if goal == "pregrasp":
            point = tr.grasp_point + np.array([0.0, 0.0, sv.cell.approach_height_m])
            return motion.ik_goal(robot, motion.tool_poses_down(robot, point, tr.footprint[4]), q_ref)
        if goal == "drop":
            b = sv.cell.bin_for(robot, tr.object_class)
            point = np.array([b.center[0], b.center[1], sv.cell.drop_height_m])
            yaw = 0.0 if b.size[0] >= b.size[1] else np.pi / 2
            return motion.ik_goal(robot, motion.tool_poses_down(robot, point, yaw), q_ref)
        raise MotionError(f"unknown goal '{goal}' (goals: {', '.join(GOALS)})")

    def _plan(self):
        sv, robot = self.sv, self.robot
        goal = self.get_input("goal")
        motion = sv.motion
        motion.sync()
        goal_q = self._goal_q(goal)
        if np.max(np.abs(goal_q - motion.start_q(robot))) < 1e-6:
            return None
        planner = self.get_input("planner")
        saved = motion.opts.planner
        if planner:
            motion.opts.planner = dataclasses.replace(saved, planner=planner)
        try:
            traj = motion.plan_to(robot, goal_q, goal)
        finally:
            motion.opts.planner = saved
        return motion.commit(robot, traj, goal)

    def update(self) -> py_trees.common.Status:
        if self._error is not None:
            return self.fail(self._error)
        if self._segment is None or self.now >= self._segment.end:
            if self.get_input("goal") == "home":
                rec = self.sv.current.get(self.robot)
                if rec is not None and rec.t_drop is not None and rec.t_end is None:
                    rec.t_end = self.now
            return py_trees.common.Status.SUCCESS
        self.feedback_message = f"moving to {self.get_input('goal')} until t={self._segment.end:.2f}"
        return py_trees.common.Status.RUNNING
