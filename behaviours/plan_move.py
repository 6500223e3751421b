"""PlanMove: IK goal (closest collision-free solution), OMPL plan, time parameterisation, conflict-checked
commitment, then execution over ticks in sim time (RUNNING until the arm arrives)."""

from __future__ import annotations

import math

import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.planning.errors import BlockedError, ConflictError, MotionError
from bt_disasm.planning.scene import HELD_DEPTH_M
from bt_disasm.worldmodel import footprint_overlap

from .base import ROBOT_PORT, DisasmBehaviour

GOALS = ("pregrasp", "drop", "home")
RETRY_S = 0.3  # after a conflict with where another robot will rest, look again this much later
RETRY_FOR_S = 20.0
UNREACHABLE_FOR_S = 3.0  # a target this robot could not reach is left to others (or later) this long
BLOCKED_FOR_S = 0.5  # ... and this long when only other robots were in the way (they move on)
DROP_FIT_M = 0.06  # an object this much narrower than its bin both ways may be dropped turned a quarter turn
# a way round another robot this much longer than the straight move it blocks is worth waiting for it to move
# on (it rests at the start of a pick or a drop for a second or two), for up to DETOUR_WAIT_S
DETOUR_RATIO, DETOUR_SLACK_S, DETOUR_WAIT_S = 1.5, 0.7, 2.0


def stack_bodies(sv, track) -> frozenset[int]:
    """Planning-scene bodies of the target and what lies under it (touched on the vertical moves)."""
    sv.motion.sync()
    scene = sv.motion.scene
    ids = [t.id for t in sv.model.active() if t.id == track.id or footprint_overlap(t, track) > 0.2]
    return frozenset(scene.track_bodies[i] for i in ids if i in scene.track_bodies)


HOVER_M = 0.002  # the grasp stops this far above the perceived surface: the cup seals without pressing


def lift_top_z(sv, grasp_tool_z: float) -> float:
    """Tool height after the lift: high enough that the held object (assumed HELD_DEPTH_M deep) clears the
    tray walls when it turns."""
    return max(grasp_tool_z + sv.cell.lift_height_m, sv.pack.tray_top_z + HELD_DEPTH_M + 0.05)


def lift_pose(sv, T: np.ndarray) -> np.ndarray:
    """``T`` raised straight up to the lift height (``lift_top_z``): where a pick, or an escape from one, goes."""
    up = np.array(T, dtype=float)
    up[2, 3] = lift_top_z(sv, up[2, 3])
    return up


def pick_corridor(sv, robot: str, track, q_pre: np.ndarray, T_pre: np.ndarray, ignore: frozenset[int]):
    """The vertical moves a pick from the pregrasp ``q_pre`` will make, as configurations at the grasp, halfway
    up and at the top of the lift (the arm sweeps between them: two ends alone leave a gap at the elbow) plus
    the column the object rises through; None if any is unreachable or in collision (``ignore``: the target
    and what it rests on)."""
    motion = sv.motion
    T_grasp = T_pre.copy()
    T_grasp[2, 3] = track.grasp_point[2] + HOVER_M
    q_grasp = motion.near_ik(robot, T_grasp, q_pre, ignore)
    if q_grasp is None:
        return None
    T_lift = lift_pose(sv, T_grasp)
    q_lift = motion.near_ik(robot, T_lift, q_grasp, ignore)
    if q_lift is None:
        return None
    T_mid = T_grasp.copy()
    T_mid[2, 3] = (T_grasp[2, 3] + T_lift[2, 3]) / 2
    q_mid = motion.near_ik(robot, T_mid, q_grasp, ignore)
    if q_mid is None:
        return None
    cx, cy, sx, sy, yaw = track.footprint
    rise = T_lift[2, 3] - T_grasp[2, 3]
    column = (cx, cy, sx, sy, yaw, track.top_z - HELD_DEPTH_M, track.top_z + rise)
    return [q_grasp, q_mid, q_lift], column


class PlanMove(DisasmBehaviour):
    """Move to ``goal`` (pregrasp over the target, drop over its bin, home): IK, OMPL, timing, conflict-checked
    commitment; RUNNING until the arm arrives, FAILURE if no motion can be found or a protective stop hits."""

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
        self._planned = False
        self._retry_at = self.now
        self._give_up_at = self.now + RETRY_FOR_S
        self._detour_until = self.now + DETOUR_WAIT_S
        self._corridor = None
        self._replan = False  # the committed segment is an escape lift: plan the move itself after it
        if self.get_input("goal") == "pregrasp":
            self.sv.motion.scene.release(self.robot)

    def terminate(self, new_status: py_trees.common.Status) -> None:
        # a pregrasp reached keeps its pick corridor for VacuumGrasp; any other end gives it back
        if self.get_input("goal") == "pregrasp" and new_status != py_trees.common.Status.SUCCESS and self.services is not None:
            self.sv.motion.scene.release(self.robot)

    def _try_plan(self) -> None:
        try:
            self._segment = self._plan()
            self._planned = True
        except ConflictError as e:
            if self.now >= self._give_up_at:
                self._error = str(e)
            self._retry_at = self.now + RETRY_S
            self.feedback_message = f"waiting: {e}"
        except (MotionError, KeyError) as e:
            self._error = str(e)
            if self.get_input("goal") == "pregrasp":
                blocked = isinstance(e, BlockedError)
                self.sv.hold_off(self.robot, self.get_input("target"), BLOCKED_FOR_S if blocked else UNREACHABLE_FOR_S, blocked)

    def _goal_q(self, goal: str) -> np.ndarray:
        sv, robot = self.sv, self.robot
        motion = sv.motion
        q_ref = motion.start_q(robot)
        if goal == "home":
            return np.asarray(sv.cell.robot(robot).home_q, dtype=float)
        tr = sv.model.tracks[self.get_input("target")]
        if goal == "pregrasp":
            point = tr.grasp_point + np.array([0.0, 0.0, sv.cell.approach_height_m])
            ignore = stack_bodies(sv, tr)
            others = motion.others_rest(robot)

            def corridor_clear(q, T) -> bool:  # the descent below this pose and the lift must be free too
                corridor = pick_corridor(sv, robot, tr, q, T, ignore)
                if corridor is None or motion.scene.claim_blocked(robot, *corridor, others, motion.opts.robot_margin):
                    return False
                self._corridor = corridor
                return True

            return motion.ik_goal(robot, motion.tool_poses_down(robot, point, tr.footprint[4]), q_ref, accept=corridor_clear)
        if goal == "drop":
            b = sv.cell.bin_for(robot, tr.object_class)
            # release low over the bin (the cell's clearance above its walls) so nothing bounces out
            point = np.array([b.center[0], b.center[1], b.size[2] + sv.cell.drop_clearance_m])
            # turn the tool so the object's long side lies along the bin's long side
            bin_long = 0.0 if b.size[0] >= b.size[1] else np.pi / 2
            yaw = bin_long if tr.grasp_tool_yaw is None else bin_long - (tr.long_axis_yaw - tr.grasp_tool_yaw)
            poses = motion.tool_poses_down(robot, point, yaw)
            sx, sy = tr.footprint[2:4]
            if max(sx, sy) + DROP_FIT_M <= min(b.size[0], b.size[1]):
                return motion.ik_goal(robot, poses, q_ref)  # it fits either way round: any quarter turn
            return motion.ik_goal(robot, [poses[0], poses[2]], q_ref)  # aligned, or turned half a turn
        raise MotionError(f"unknown goal '{goal}' (goals: {', '.join(GOALS)})")

    def _plan(self):
        sv, robot = self.sv, self.robot
        goal = self.get_input("goal")
        motion = sv.motion
        motion.sync()
        if goal != "pregrasp" and motion.held_in_place(robot):
            # a lift that never happened (blocked, then given up): straight up first
            T = lift_pose(sv, motion.scene.arms[robot].kin.tool_pose(motion.start_q(robot)))
            segment = motion.commit(robot, motion.cartesian(robot, [T], frozenset(), "escape", check_held=False), "escape")
            self._replan = True
            return segment
        goal_q = self._goal_q(goal)
        if np.max(np.abs(goal_q - motion.start_q(robot))) < 1e-6:
            return None
        traj = motion.plan_to(robot, goal_q, goal, planner=self.get_input("planner") or None)
        if self.now < self._detour_until and motion.others_rest(robot):
            self._check_detour(goal, goal_q, traj.duration)
        segment = motion.commit(robot, traj, goal)
        if goal == "pregrasp" and self._corridor is not None:
            motion.scene.claim(robot, *self._corridor)  # the others keep out of the coming descent and lift
        return segment

    def _check_detour(self, goal: str, goal_q: np.ndarray, duration: float) -> None:
        """ConflictError (wait and plan again) if the others force a long way round, or a far-off goal, where
        the cell alone allows a straight move much shorter."""
        motion, robot = self.sv.motion, self.robot
        if goal == "home":
            free_q = goal_q
        else:
            T = motion.scene.arms[robot].kin.tool_pose(goal_q)
            poses = motion.tool_poses_down(robot, T[:3, 3], math.atan2(T[1, 0], T[0, 0]))
            free_q = motion.unobstructed_goal(robot, poses, motion.start_q(robot))
        if free_q is None:
            return
        direct = motion.direct_duration(robot, free_q)
        if direct is not None and duration > DETOUR_RATIO * direct + DETOUR_SLACK_S:
            raise ConflictError(f"{robot}: {goal}: the way round another robot takes {duration:.1f} s, the straight move {direct:.1f} s")

    def update(self) -> py_trees.common.Status:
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
            if self.get_input("goal") == "home":
                self.sv.reservations.release_zones(self.robot, self.now, at_home=True)
                rec = self.sv.current.get(self.robot)
                if rec is not None and rec.t_drop is not None and rec.t_end is None:
                    rec.t_end = self.now
            return py_trees.common.Status.SUCCESS
        self.feedback_message = f"moving to {self.get_input('goal')} until t={self._segment.end:.2f}"
        return py_trees.common.Status.RUNNING
