"""Motion service: goals from IK, OMPL plans, time parameterisation, time-aware conflict checks, commitment.

Why one service: every behaviour that moves an arm (PlanMove, VacuumGrasp, Drop) needs the same chain, and
the coordination rule must hold for all of them: a trajectory is committed only after it has been checked,
instant by instant, against what every other robot has committed (both arms' geometry at the same time,
with a margin). On a conflict the start is delayed along the same path (velocity tuning); the static plan is
made against where the others will rest, so some delay always clears it.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np

from bt_disasm.sim.controller import Segment
from bt_disasm.sim.kinematics import pose_matrix, tool_down_rotation
from bt_disasm.sim.urdf import JOINT_VMAX

from .errors import BlockedError, ConflictError, MotionError
from .ompl_planner import PlannerOptions, plan_joint_path
from .scene import PlanningScene
from .trajectory import Trajectory, time_parameterize, time_parameterize_blended


FAILED_BACKOFF_S, FAILED_BACKOFF_MAX_S = 0.5, 8.0
ESCAPE_MIN_GAP_M = 0.005  # arms closer than this at the start of a plan are in touch: the other must move first
ESCAPE_SLACK_M = 0.001  # a way out may come this much closer than the gap it starts with (sampling, rounding)


@dataclass
class MotionOptions:
    planner: PlannerOptions = field(default_factory=PlannerOptions)
    # like MoveIt's max_velocity/acceleration_scaling_factor: they scale the joint limits. A Cartesian segment
    # is timed under those scaled limits and under the tool speed (a process limit, not scaled), as MoveIt
    # retimes a computeCartesianPath result with the scaled joint limits
    velocity_scaling: float = 1.0
    acceleration_scaling: float = 1.0
    acceleration_rad_s2: float = 2.5
    tool_speed_m_s: float = 0.25  # Cartesian segments (URScript movel default)
    tool_accel_m_s2: float = 1.2
    safety_distance_m: float = 0.03
    plan_margin_extra_m: float = 0.03  # margin on top of the safety distance for sampled checks
    check_dt_s: float = 1.0 / 60.0
    # a plan was checked against where the others rest, at the planner's joint resolution; sampled again in time
    # by the commitment check, it may come a little closer between the planner's states: against a robot at
    # rest, a shortfall up to this is the planner's to judge (it is not a conflict that waiting could end)
    rest_graze_m: float = 0.01
    delay_step_s: float = 0.1
    max_delay_s: float = 30.0
    cartesian_step_m: float = 0.01
    # time a plan with corners along a spline through them, not stopping at each (when the spline is free too)
    blend_corners: bool = True

    @property
    def vmax(self) -> np.ndarray:
        return np.asarray(JOINT_VMAX) * self.velocity_scaling

    @property
    def amax(self) -> np.ndarray:
        return np.full(6, self.acceleration_rad_s2 * self.acceleration_scaling)

    @property
    def robot_margin(self) -> float:
        return self.safety_distance_m + self.plan_margin_extra_m


@dataclass
class PlanningStats:
    queries: int = 0
    failures: int = 0
    times_ms: list[float] = field(default_factory=list)
    delays_s: list[float] = field(default_factory=list)
    validity_checks: int = 0
    blended: int = 0  # plans timed through their corners (time_parameterize_blended)

    def summary(self) -> dict:
        t = np.asarray(self.times_ms) if self.times_ms else np.zeros(1)
        return {
            "queries": self.queries,
            "failures": self.failures,
            "median_ms": float(np.median(t)),
            "p95_ms": float(np.percentile(t, 95)),
            "delayed_starts": int(sum(1 for d in self.delays_s if d > 0)),
            "total_delay_s": float(sum(self.delays_s)),
            "blended": self.blended,
        }


def cartesian_trajectory(qs: np.ndarray, tool_path: np.ndarray, opts: MotionOptions) -> Trajectory:
    """Trapezoidal profile along a dense IK path, limited by the tool speed and by the (scaled) joint limits."""
    seg_len = np.linalg.norm(np.diff(tool_path, axis=0), axis=1)
    seg_rot = np.max(np.abs(np.diff(qs, axis=0)), axis=1)
    # pure rotations (twist) have no tool-path length: count joint motion instead (rad * 0.1 m)
    seg = np.maximum(seg_len, seg_rot * 0.1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    L = float(s[-1])
    v = opts.tool_speed_m_s
    a = opts.tool_accel_m_s2 * opts.acceleration_scaling
    # joint-speed cap: the steepest dq/ds times v must stay under vmax
    dqds = np.max(np.abs(np.diff(qs, axis=0)) / np.maximum(seg, 1e-9)[:, None] / opts.vmax[None, :])
    if dqds > 0:
        v = min(v, 1.0 / dqds)
    if L < 1e-9:
        return Trajectory(np.array([0.0, 1e-3]), np.vstack([qs[0], qs[-1]]), np.zeros((2, 6)))
    t_acc = v / a
    if v * t_acc >= L:  # triangular
        t_acc = math.sqrt(L / a)
        v = a * t_acc
        T = 2 * t_acc
    else:
        T = 2 * t_acc + (L - v * t_acc) / v
    n = max(2, int(math.ceil(T / 0.01)) + 1)
    ts = np.linspace(0.0, T, n)
    ss = np.where(
        ts < t_acc,
        0.5 * a * ts**2,
        np.where(ts > T - t_acc, L - 0.5 * a * (T - ts) ** 2, 0.5 * a * t_acc**2 + v * (ts - t_acc)),
    )
    ss = np.clip(ss, 0.0, L)
    pos = np.column_stack([np.interp(ss, s, qs[:, j]) for j in range(6)])
    vel = np.gradient(pos, ts, axis=0)
    vel[0] = vel[-1] = 0.0
    return Trajectory(ts, pos, vel)


class MotionService:
    def __init__(self, world, scene: PlanningScene, world_model, options: MotionOptions, seed: int = 0):
        self.world, self.scene, self.opts = world, scene, options
        self.world_model = world_model
        self.seed = seed
        self.stats = PlanningStats()
        self._query = 0
        self.planned_paths: list[tuple[str, float, np.ndarray]] = []  # robot, time, tool path (for the recording)
        self.on_commit = None  # called (robot, time) after every commitment: the coordinator hears it moves again
        # failed queries by situation: (failures, sim time before which the same query fails at once)
        self._failed: dict[tuple, tuple[int, float]] = {}
        self._escape: dict[str, float] = {}  # robot -> the margin its way out of another's keeps (_start_margin)
        # --charge-compute: robot -> sim time its computer has finished its looks and plans (empty: compute is free)
        self.ready_at: dict[str, float] = {}

    # ------------------------------------------------------------------ helpers
    def controller(self, robot: str):
        return self.world.robots[robot].controller

    def others_rest(self, robot: str) -> dict[str, np.ndarray]:
        return {n: r.controller.final_q for n, r in self.world.robots.items() if n != robot}

    def start_q(self, robot: str) -> np.ndarray:
        return self.controller(robot).final_q

    def at_home(self, robot: str) -> bool:
        """Does ``robot`` rest (or will it, once its committed motion ends) at its home posture?"""
        return bool(np.allclose(self.start_q(robot), self.world.robots[robot].home_q, atol=1e-6))

    def situation(self, robot: str) -> tuple:
        """What a plan for ``robot`` depends on: the scene, where it starts, where the others will rest. Two
        queries in the same situation plan the same (PlanMove reuses a plan; a failed query is not repeated)."""
        return (self.scene.version, self.start_q(robot).tobytes(), *(q.tobytes() for q in self.others_rest(robot).values()))

    def tool_poses_down(self, robot: str, point, yaw_hint: float) -> list[np.ndarray]:
        """Tool-down poses at ``point`` for yaws hint, hint+90, +180, +270 (a cup is symmetric enough)."""
        return [pose_matrix(point, tool_down_rotation(yaw_hint + k * math.pi / 2)) for k in range(4)]

    def sync(self, exclude: set[int] = frozenset()) -> None:
        """Mirror the world model's active tracks into the planning scene before a query."""
        self.scene.sync_tracks(self.world_model, exclude)

    def ik_goal(self, robot: str, poses: list[np.ndarray], q_ref, ignore: frozenset[int] = frozenset(), accept=None) -> np.ndarray:
        """The collision-free IK solution closest to ``q_ref`` (weighted towards the big joints) over all
        ``poses``; ``accept(q, T)`` may veto a candidate (e.g. when the approach below it is blocked): it returns
        True, or the robots that stand in the way of the candidate (empty: something else does)."""
        others = self.others_rest(robot)
        cands = self._ik_candidates(robot, poses, q_ref)
        waits: list[frozenset[str]] = []
        invalid = []
        for q, T in cands:
            if self.scene.state_valid(robot, q, others, ignore, self.opts.robot_margin):
                verdict = True if accept is None else accept(q, T)
                if verdict is True:
                    return q
                if verdict:
                    waits.append(frozenset(verdict))
            else:
                invalid.append(q)
        for q in invalid:
            if len(others) == 1 and waits:
                break  # with one other robot every wait is on it: no fewer can be found
            if self._only_robots_in_way(robot, q, others, ignore):
                w = self.scene.blockers(robot, q, others, self.opts.robot_margin)
                if w:
                    waits.append(w)
        if waits:
            fewest = min(waits, key=lambda b: (len(b), sorted(b)))  # the goal that the fewest robots stand in the way of
            raise BlockedError(f"{robot}: every IK solution is blocked by another robot ({len(cands)} candidates; {', '.join(sorted(fewest))} in the way)", fewest)
        raise MotionError(f"{robot}: no collision-free IK solution ({len(cands)} candidates)")

    def plan_to_any(self, robot: str, goal_q: np.ndarray, poses: list[np.ndarray], label: str, planner: str | None = None) -> tuple[np.ndarray, Trajectory]:
        """A plan to ``goal_q`` (as ``plan_to``); when there is none, to another collision-free IK solution over
        ``poses`` that a straight joint move reaches. Why: the nearest IK solution may only be reached round the
        cell's fixtures, which a large held object (a cover) can leave no room for, while another posture over
        the same point is a straight move away. The alternatives are looked for only after a failure."""
        try:
            return goal_q, self.plan_to(robot, goal_q, label, planner)
        except BlockedError:
            raise
        except MotionError as first_error:
            others = self.others_rest(robot)
            for q, _ in self._ik_candidates(robot, poses, self.start_q(robot)):
                if np.allclose(q, goal_q) or not self.scene.state_valid(robot, q, others, frozenset(), self.opts.robot_margin):
                    continue
                if self.direct_duration(robot, q) is not None:
                    try:
                        return q, self.plan_to(robot, q, label, planner)
                    except MotionError:
                        continue
            raise first_error

    def _only_robots_in_way(self, robot: str, q, others: dict, ignore: frozenset[int], check_held: bool = True) -> bool:
        """Is ``q`` (found invalid) clear of the cell, so that only other robots block it? Then it is worth
        waiting for them (BlockedError), not giving the goal up (MotionError)."""
        return bool(others) and self.scene.state_valid(robot, q, None, ignore, check_held=check_held, robots=False)

    def near_ik(self, robot: str, T: np.ndarray, q_near, ignore: frozenset[int] = frozenset()) -> np.ndarray | None:
        """The valid IK solution for ``T`` within a small joint step of ``q_near`` (same posture), or None."""
        arm = self.scene.arms[robot]
        others = self.others_rest(robot)
        for q in arm.kin.ik_tool_candidates(T, q_near, arm.lower, arm.upper)[:1]:
            if np.max(np.abs(q - q_near)) < 1.0 and self.scene.state_valid(robot, q, others, ignore, self.opts.robot_margin):
                return q
        return None

    def held_in_place(self, robot: str) -> bool:
        """Does ``robot`` hold an object that still sits where it rested (a lift that never happened)? Then
        every joint-space plan starts in collision, and only a straight lift gets it out."""
        if robot not in self.scene.held:
            return False
        q, others, margin = self.start_q(robot), self.others_rest(robot), self.opts.robot_margin
        return not self.scene.state_valid(robot, q, others, frozenset(), margin) and self.scene.state_valid(
            robot, q, others, frozenset(), margin, check_held=False
        )

    def _ik_candidates(self, robot: str, poses: list[np.ndarray], q_ref) -> list[tuple[np.ndarray, np.ndarray]]:
        """Every IK solution (q, pose) over ``poses``, closest to ``q_ref`` first (the big joints weigh most)."""
        arm = self.scene.arms[robot]
        cands = [(q, T) for T in poses for q in arm.kin.ik_tool_candidates(T, q_ref, arm.lower, arm.upper)]
        cands.sort(key=lambda c: float(np.sum(np.abs(c[0] - q_ref) * np.array([2, 2, 1.5, 1, 1, 0.5]))))
        return cands

    def unobstructed_goal(self, robot: str, poses: list[np.ndarray], q_ref) -> np.ndarray | None:
        """The IK goal ``ik_goal`` would pick if no other robot were there (None if the cell alone rules
        every solution out)."""
        cands = self._ik_candidates(robot, poses, q_ref)
        return next((q for q, _ in cands if self.scene.state_valid(robot, q, None, robots=False)), None)

    def direct_duration(self, robot: str, goal_q: np.ndarray, step_rad: float = 0.05) -> float | None:
        """Duration of the straight joint-space move from where ``robot`` will rest to ``goal_q`` if only the
        cell (not the other robots) is in its way; None if the cell blocks it."""
        start = self.start_q(robot)
        n = max(2, int(math.ceil(float(np.max(np.abs(goal_q - start))) / step_rad)) + 1)
        for f in np.linspace(0.0, 1.0, n)[1:-1]:
            if not self.scene.state_valid(robot, start + f * (goal_q - start), None, robots=False):
                return None
        return time_parameterize(np.vstack([start, goal_q]), self.opts.vmax, self.opts.amax, method="trapezoid").duration

    # ------------------------------------------------------------------ planning
    def _start_margin(self, robot: str, start: np.ndarray, others: dict, label: str) -> float:
        """The robot margin a plan from ``start`` keeps: the full one, or, where only other robots make the start
        invalid (a protective stop left the arms inside each other's margin), the distance they are apart now:
        the way out may not come any closer, and no plan could leave otherwise (both would wait for ever)."""
        margin = self.opts.robot_margin
        self._escape.pop(robot, None)
        if self.scene.state_valid(robot, start, others, frozenset(), margin, claims=False):
            return margin
        if not self.scene.state_valid(robot, start, None, frozenset(), 0.0, robots=False, claims=False):
            return margin  # the cell itself is in the way: nothing to relax
        apart = self.scene.min_robot_distance({robot: start, **others}, margin, focus=robot)
        if apart < ESCAPE_MIN_GAP_M:
            blockers = self.scene.blockers(robot, start, others, margin)
            raise BlockedError(f"{robot}: {label}: it touches {', '.join(sorted(blockers)) or 'another robot'}, who must move first", blockers)
        self._escape[robot] = apart - ESCAPE_SLACK_M
        return self._escape[robot]

    def plan_to(self, robot: str, goal_q: np.ndarray, label: str, planner: str | None = None) -> Trajectory:
        """OMPL joint-space plan from where the robot will rest to ``goal_q``, time-parameterised
        (``planner`` overrides the run's default planner for this query)."""
        arm = self.scene.arms[robot]
        others = self.others_rest(robot)
        start = self.start_q(robot)
        margin = self.opts.robot_margin
        # a query that just used up its budget in the same situation (same start, goal, rests and scene) would
        # most likely again: it fails at once until a back-off in sim time (doubling per failure, up to
        # FAILED_BACKOFF_MAX_S) has passed, so a tree that retries it every tick does not burn a core on it
        situation = (robot, np.round(goal_q, 6).tobytes(), planner, *self.situation(robot))
        failures, until = self._failed.get(situation, (0, -math.inf))
        if self.world.time < until:
            raise MotionError(f"{robot}: {label}: no path ({failures} failed queries in this situation; next try at t={until:.1f} s)")

        margin = self._start_margin(robot, start, others, label)

        def valid(q) -> bool:
            # the way there may pass through another robot's claimed corridor (its descent and lift, not
            # committed yet, are checked in time against this move when they are); only the goal, from
            # ik_goal, must keep out of it
            return self.scene.state_valid(robot, q, others, frozenset(), margin, claims=False)

        self._query += 1
        self.stats.queries += 1
        t0 = time.perf_counter()
        popts = dataclasses.replace(self.opts.planner, planner=planner) if planner else self.opts.planner
        res = plan_joint_path(start, goal_q, arm.lower, arm.upper, valid, popts, seed=self.seed * 100003 + self._query)
        self.stats.times_ms.append((time.perf_counter() - t0) * 1000)
        self.stats.validity_checks += res.validity_checks
        if not res.ok:
            self._escape.pop(robot, None)  # no way out was found: nothing will be committed under the relaxed margin
            self.stats.failures += 1
            backoff = min(FAILED_BACKOFF_S * 2**failures, FAILED_BACKOFF_MAX_S)
            self._failed[situation] = (failures + 1, self.world.time + backoff)
            raise MotionError(f"{robot}: {label}: {res.message}")
        self._failed.pop(situation, None)
        traj = time_parameterize(res.path, self.opts.vmax, self.opts.amax, method="trapezoid")
        if self.opts.blend_corners and len(res.path) > 2:
            # a way round an obstacle has corners: through them without stopping, if the spline is free too
            blended = time_parameterize_blended(res.path, self.opts.vmax, self.opts.amax, valid, arm.lower, arm.upper, popts.resolution_rad)
            if blended is not None and blended.duration < traj.duration:
                self.stats.blended += 1
                return blended
        return traj

    def cartesian(self, robot: str, poses: list[np.ndarray], ignore: frozenset[int], label: str, check_held: bool = True) -> Trajectory:
        """Straight-line tool motion through ``poses`` by IK interpolation (closest solution at each step)."""
        arm = self.scene.arms[robot]
        others = self.others_rest(robot)
        q = self.start_q(robot)
        T_prev = arm.kin.tool_pose(q)
        qs, tips = [q], [T_prev[:3, 3]]
        for T_goal in poses:
            dist = float(np.linalg.norm(T_goal[:3, 3] - T_prev[:3, 3]))
            R_rel = T_prev[:3, :3].T @ T_goal[:3, :3]
            ang = math.acos(max(-1.0, min(1.0, (np.trace(R_rel) - 1) / 2)))
            n = max(1, int(math.ceil(max(dist / self.opts.cartesian_step_m, ang / 0.05))))
            axis = _rotation_axis(R_rel)
            for i in range(1, n + 1):
                f = i / n
                T = np.eye(4)
                T[:3, :3] = T_prev[:3, :3] @ _axis_angle(axis, ang * f)
                T[:3, 3] = T_prev[:3, 3] + f * (T_goal[:3, 3] - T_prev[:3, 3])
                cands = arm.kin.ik_tool_candidates(T, q, arm.lower, arm.upper)
                if not cands or np.max(np.abs(cands[0] - q)) > 0.35:
                    raise MotionError(f"{robot}: {label}: Cartesian path leaves the reachable set")
                q = cands[0]
                if not self.scene.state_valid(robot, q, others, ignore, self.opts.robot_margin, check_held):
                    if self._only_robots_in_way(robot, q, others, ignore, check_held):
                        who = self.scene.blockers(robot, q, others, self.opts.robot_margin, check_held)
                        raise BlockedError(f"{robot}: {label}: Cartesian path blocked by {', '.join(sorted(who)) or 'another robot'}", who)
                    raise MotionError(f"{robot}: {label}: Cartesian path in collision")
                qs.append(q)
                tips.append(T[:3, 3])
            T_prev = T_goal
        return cartesian_trajectory(np.array(qs), np.array(tips), self.opts)

    # ------------------------------------------------------------------ coordination
    def commit(self, robot: str, traj: Trajectory, label: str) -> Segment:
        """Check ``traj`` in time against every other robot's commitments; commit at the earliest clear start."""
        ctrl = self.controller(robot)
        now = self.world.time
        t0 = max(now, ctrl.busy_until, self.ready_at.get(robot, now))
        others = {n: r.controller for n, r in self.world.robots.items() if n != robot}
        if others:
            horizon = max(c.busy_until for c in others.values())
            delay = 0.0
            dt = self.opts.check_dt_s
            while True:
                start = t0 + delay
                end = max(start + traj.duration, horizon) + dt
                conflict = self._first_conflict(robot, traj, start, end, others)
                if conflict is None:
                    break
                if start > horizon + traj.duration + 1.0 or delay > self.opts.max_delay_s:
                    t_c, who = conflict
                    raise ConflictError(f"{robot}: {label}: no conflict-free start within {delay:.1f} s ({who} in the way)", frozenset([who]))
                delay += self.opts.delay_step_s
            self.stats.delays_s.append(delay)
            t0 = t0 + delay
        seg = ctrl.commit(t0, traj, label)
        self._escape.pop(robot, None)
        if self.on_commit is not None:
            self.on_commit(robot, now)
        arm = self.scene.arms[robot]
        tips = np.array([arm.kin.tool_pose(q)[:3, 3] for q in traj.positions[:: max(1, len(traj.positions) // 60)]])
        self.planned_paths.append((robot, now, tips))
        return seg

    def _first_conflict(self, robot, traj, start, end, others) -> tuple[float, str] | None:
        """The first sampled time ``robot`` on ``traj`` (from ``start``) comes within the margin of another
        robot's commitments, and that robot; None if it never does."""
        ts = np.arange(start, end, self.opts.check_dt_s)
        mine = traj.sample_many(np.clip(ts - start, 0.0, traj.duration))
        theirs = {n: c.q_many(ts) for n, c in others.items()}
        margin = min(self.opts.robot_margin, self._escape.get(robot, math.inf))  # a way out keeps the gap it starts with
        for k, t in enumerate(ts):
            qs = {robot: mine[k], **{n: v[k] for n, v in theirs.items()}}
            if self.scene.min_robot_distance(qs, margin, focus=robot) < margin - 1e-9:
                near = {n: self.scene.min_robot_distance({robot: mine[k], n: theirs[n][k]}, margin) for n in theirs}
                # against a robot at rest (its commitments over), a graze the planner let pass is no conflict
                short = {n: d for n, d in near.items() if d < margin - (self.opts.rest_graze_m if t >= others[n].busy_until else 0.0) - 1e-9}
                if short:
                    return float(t), min(short, key=short.get)
        return None


def _rotation_axis(R: np.ndarray) -> np.ndarray:
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    n = np.linalg.norm(v)
    return v / n if n > 1e-9 else np.array([0.0, 0.0, 1.0])


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    x, y, z = axis
    c, s, C = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return np.array(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )
