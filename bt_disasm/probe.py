"""What an episode measures about itself besides the task: where the wall time goes and what each robot did
when (the activity spans behind ``--gantt``); with ``charge_compute`` the measured compute delays the
robot's next move, as it would on a real robot.

Why one probe object: the executor calls it at four points of its loop (after the tick, before and around
the physics step, at the end) and stays unaware of what is measured.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from typing import Any

import py_trees

from .activity import ActivityLog, active_label, summarize
from .walltime import PROCESS_T0, WallClock

#: MotionService queries that are planning compute (IK, OMPL, Cartesian paths, timing, conflict checks)
PLANNING_CALLS = ("ik_goal", "near_ik", "unobstructed_goal", "direct_duration", "plan_to", "cartesian", "commit", "held_in_place")

_first_episode_in_process = True


class EpisodeProbe:
    def __init__(self, services: Any, robots: list[str], charge_compute: bool = False):
        self.sv = services
        self.robots = list(robots)
        self.charge_compute = charge_compute
        self.clock = WallClock()
        self.activity = ActivityLog(self.robots)
        self.tick_s = 0.0
        self.first_tick_t: float | None = None
        self.compute_charged_s = {n: 0.0 for n in self.robots}
        self._last_look: str | None = None
        self._workers: dict[str, Any] = {}
        motion = services.motion
        if charge_compute:
            motion.ready_at = {}  # robot -> sim time its computer is done (MotionService.commit starts no sooner)
        self.clock.wrap(motion, PLANNING_CALLS, "planning", self._planned)
        for robot, cam in services.cameras.items():
            self.clock.wrap(cam, ("capture",), "perception", lambda _n, _a, dt, robot=robot: self._looked(robot, "render", dt))
        self.clock.wrap(services.perception, ("detect",), "perception", lambda _n, _a, dt: self._looked(self._last_look, "detect", dt))

    # --------------------------------------------------------------- compute hooks
    def _record(self, robot: str | None):
        return self.sv.removals.current(robot) if robot is not None else None

    def _charge(self, robot: str, dt: float) -> float:
        """Advance ``robot``'s compute-ready time by ``dt`` (from now, or from when its last compute ends)."""
        if not self.charge_compute:
            return 0.0
        ready = self.sv.motion.ready_at
        now = self.sv.world.time
        ready[robot] = max(ready.get(robot, now), now) + dt
        self.compute_charged_s[robot] += dt
        return dt

    def _planned(self, name: str, args: tuple, dt: float) -> None:
        robot = args[0] if args and isinstance(args[0], str) else None
        if robot is None:
            return
        sim = self._charge(robot, dt)
        self.activity.instant(robot, "plan", self.sv.world.time, dt, self._current(robot), sim)

    def _looked(self, robot: str | None, step: str, dt: float) -> None:
        if step == "render":
            self._last_look = robot
            self._render_s = dt
            return
        if robot is None:
            return
        sim = self._charge(robot, dt)  # the camera's own frame time is not compute
        self.activity.instant(robot, "perceive", self.sv.world.time, dt + getattr(self, "_render_s", 0.0), self._current(robot), sim)

    def _current(self, robot: str):
        rec = self.sv.removals.current(robot)
        if rec is not None and rec.t_end is not None and rec.t_end <= self.sv.world.time:
            return None  # back home: that removal is over
        return rec

    # --------------------------------------------------------------- loop hooks
    def start(self, workers: dict[str, Any]) -> None:
        self._workers = workers
        self.first_tick_t = time.perf_counter()

    def ticked(self, t_tick_start: float) -> None:
        self.tick_s += time.perf_counter() - t_tick_start

    @contextmanager
    def timing(self, bucket: str):
        t = time.perf_counter()
        try:
            yield
        finally:
            self.clock.add(bucket, time.perf_counter() - t)

    def sample(self, t: float, dt: float) -> None:
        """Each robot's activity during the coming physics step."""
        w = self.sv.world
        for n in self.robots:
            label = active_label(w.robots[n].controller, t)
            worker = self._workers.get(n)
            running = worker is not None and worker.status == py_trees.common.Status.RUNNING
            tip = worker.tip() if running else None
            self.activity.sample(t, dt, n, label, running, type(tip).__name__ if tip is not None else None, self._current(n))

    # --------------------------------------------------------------- results
    def activity_into(self, report: dict, recorder: Any = None) -> None:
        spans = self.activity.report(kept=self.sv.removals.records)
        report["activity"] = spans
        report["activity_s"] = summarize(spans)
        if self.charge_compute:
            report["compute_charged_s"] = {k: round(v, 3) for k, v in self.compute_charged_s.items()}
        if recorder is not None:
            with self.timing("recording"):
                recorder.log_activity(spans)

    def finish(self, report: dict, t_init: float) -> None:
        global _first_episode_in_process
        t_end = time.perf_counter()
        start = PROCESS_T0 if _first_episode_in_process else t_init
        _first_episode_in_process = False
        first = self.first_tick_t or t_end
        self.clock.seconds["startup"] = first - start
        perc = self.sv.perception
        if getattr(perc, "load_s", None) is not None:
            self.clock.detail["perception/load"] = perc.load_s
        report["wall_breakdown_s"] = self.clock.breakdown(t_end - start, self.tick_s)
        report["charge_compute"] = self.charge_compute


def without_wall_time(report: dict) -> dict:
    """``report`` less what depends on the machine and its load (wall times, measured compute): what two runs
    of the same seed share exactly (without ``--charge-compute``)."""
    out = {k: v for k, v in report.items() if k not in ("wall_time_s", "wall_breakdown_s", "compute_charged_s")}
    if "activity" in out:
        out["activity"] = [{k: v for k, v in s.items() if k != "wall_s"} for s in out["activity"]]
    return out
