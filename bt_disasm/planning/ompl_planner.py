"""Joint-space motion planning with any OMPL geometric planner, selected by name.

Notes on OMPL 2.0.1's nanobind bindings that shaped this module (all checked in this venv):

* **Seeding.** OMPL has one process-wide seed generator: every ``ompl::RNG`` takes its seed from it when it is
  constructed (planners, the path simplifier and the state samplers all own one). ``ompl.util.RNG.setSeed(n)``
  re-seeds that generator; once any RNG exists it also prints "Random number generation already started. Changing
  seed now will not lead to deterministic sampling." -- but it *does* re-seed (``sGen_.seed(n)``), so every RNG
  created afterwards gets a reproducible seed. We therefore re-seed before building a fresh ``SimpleSetup`` and
  planner for every attempt, with the log level lowered to ``LOG_NONE`` for that one call to hide the spurious
  error. ``RNG.setLocalSeed`` exists but only on a Python-created ``RNG``; the bindings expose no planner's,
  sampler's or simplifier's RNG, so the global re-seed is the only handle. Because the generator is global, queries
  are serialised by a module lock (concurrent planning from several threads would interleave seeds).
* **What is deterministic.** Planners that stop at their first solution (RRT, RRTConnect, KPIECE1, BKPIECE1,
  LBKPIECE1, FMT, BFMT) give identical paths for identical seeds. Asymptotically optimal planners (RRTstar,
  InformedRRTstar, SORRTstar, AORRTC, BITstar, PRMstar) run until their time budget is spent, so their result
  depends on how many iterations fit in the wall-clock budget: set ``PlannerOptions.max_validity_checks`` to stop
  them on a validity-check budget instead (deterministic as long as the time limit is not hit first). PRM and
  PRMstar check for solutions on a second thread and are never bit-for-bit reproducible.
* **PRM deadlock.** PRM/PRMstar evaluate the termination condition on their helper thread; a Python termination
  condition there deadlocks the process on the GIL. So for those two only C++ (timed) termination is used and
  ``max_validity_checks`` is rejected.
* **Console output.** The log level is set to ``LOG_ERROR`` at import (OMPL's default prints every
  planner's INFO lines).
* **Resolution.** OMPL's motion validator takes a fraction of the space's maximum extent; we convert
  ``resolution_rad`` (Euclidean joint-space distance between checked states, which also bounds every joint's step)
  to that fraction. Our own segment checks use exactly OMPL's rule: ``n = ceil(|b - a| / resolution)`` sub-steps.
"""
from __future__ import annotations

import difflib
import inspect
import math
import threading
import time
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Callable

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

__all__ = [
    "PlannerOptions",
    "PlanResult",
    "available_planners",
    "plan_joint_path",
    "segment_is_valid",
    "path_is_valid",
]

ou.setLogLevel(ou.LOG_ERROR)

# OMPL's seed generator is process-global: one query at a time.
_LOCK = threading.RLock()
# Planners that call the termination condition from a helper thread (a Python one deadlocks there).
_THREADED_PLANNERS = frozenset({"PRM", "PRMstar"})


@lru_cache(maxsize=1)
def _planner_classes() -> dict[str, type]:
    return {
        name: cls
        for name, cls in vars(og).items()
        if inspect.isclass(cls) and issubclass(cls, ob.Planner) and cls is not ob.Planner
    }


def available_planners() -> list[str]:
    """Names of the ``ompl.geometric`` planners usable as ``PlannerOptions.planner``."""
    return sorted(_planner_classes())


@dataclass
class PlannerOptions:
    planner: str = "RRTConnect"  # any ompl.geometric planner class name (see available_planners())
    time_limit_s: float = 1.0  # solve budget per attempt; asymptotically optimal planners spend all of it
    simplify: bool = True
    simplify_time_s: float = 0.2
    resolution_rad: float = 0.05  # max Euclidean joint distance between two checked states along a motion
    attempts: int = 3  # re-solve with fresh (derived) seeds on failure
    try_direct: bool = True  # return the straight segment without planning when it is valid
    max_validity_checks: int | None = None  # also stop solve() after this many checks (deterministic AO planners)
    planner_params: dict[str, Any] = field(default_factory=dict)  # {"range": 0.5} -> planner.setRange(0.5)


@dataclass
class PlanResult:
    ok: bool
    path: np.ndarray  # (N, dof) including start and goal; (0, dof) on failure
    planning_time_s: float
    simplify_time_s: float
    planner: str
    validity_checks: int
    message: str
    direct: bool = False  # True when the straight segment was returned without calling a planner
    attempts_used: int = 0  # planner attempts made (0 for trivial/direct/invalid queries)
    segments_verified: bool = False  # every returned segment re-checked at resolution_rad

    @property
    def length(self) -> float:
        """Euclidean joint-space length of the path."""
        if len(self.path) < 2:
            return 0.0
        return float(np.linalg.norm(np.diff(self.path, axis=0), axis=1).sum())


class _CountingChecker:
    """Wraps the user's ``is_valid(q)``: counts calls and keeps Python exceptions out of OMPL's C++ stack."""

    def __init__(self, is_valid: Callable[[np.ndarray], bool], dof: int):
        self.is_valid = is_valid
        self.dof = dof
        self.count = 0
        self.error: BaseException | None = None

    def __call__(self, q: np.ndarray) -> bool:
        self.count += 1
        if self.error is not None:
            return False
        try:
            return bool(self.is_valid(q))
        except BaseException as exc:  # noqa: BLE001 - re-raised after the OMPL call returns
            self.error = exc
            return False

    def ompl_state(self, state) -> bool:
        return self(np.array(state[0 : self.dof], dtype=float))

    def reraise(self) -> None:
        if self.error is not None:
            err, self.error = self.error, None
            raise err


@lru_cache(maxsize=256)
def _bisection_order(n: int) -> np.ndarray:
    """Interior indices 1..n-1 in midpoint-first order (finds a collision in the middle of a segment early)."""
    order: list[int] = []
    queue = [(0, n)]
    while queue:
        nxt = []
        for lo, hi in queue:
            if hi - lo < 2:
                continue
            mid = (lo + hi) // 2
            order.append(mid)
            nxt.append((lo, mid))
            nxt.append((mid, hi))
        queue = nxt
    out = np.asarray(order, dtype=int)
    out.setflags(write=False)
    return out


def segment_is_valid(
    a: np.ndarray,
    b: np.ndarray,
    is_valid: Callable[[np.ndarray], bool],
    resolution: float,
    check_endpoints: bool = False,
) -> bool:
    """Whether the straight joint segment a->b is valid, checked every ``resolution`` (Euclidean) like OMPL's
    DiscreteMotionValidator: ``n = ceil(|b-a| / resolution)`` sub-steps, interior states midpoint-first."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if check_endpoints and not (is_valid(a) and is_valid(b)):
        return False
    d = b - a
    n = int(math.ceil(float(np.linalg.norm(d)) / resolution))
    for j in _bisection_order(n):
        if not is_valid(a + d * (j / n)):
            return False
    return True


def path_is_valid(path: np.ndarray, is_valid: Callable[[np.ndarray], bool], resolution: float) -> bool:
    """Every waypoint and every segment between consecutive waypoints valid at ``resolution``."""
    path = np.asarray(path, dtype=float)
    if any(not is_valid(q) for q in path):
        return False
    return all(segment_is_valid(path[i], path[i + 1], is_valid, resolution) for i in range(len(path) - 1))


def _derive_seed(seed: int, attempt: int) -> int:
    """A seed in [1, 2**31 - 1] (OMPL ignores 0) derived from the user's seed and the attempt number."""
    ss = np.random.SeedSequence([int(seed) & 0xFFFFFFFFFFFFFFFF, attempt])
    return int(ss.generate_state(1, dtype=np.uint64)[0] % (2**31 - 2)) + 1


def _seed_ompl(seed: int) -> None:
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)  # hide "Random number generation already started" (re-seeding still works)
    try:
        ou.RNG.setSeed(seed)
    finally:
        ou.setLogLevel(level)


def _resolve_planner(name: str) -> type:
    classes = _planner_classes()
    if name in classes:
        return classes[name]
    names = available_planners()
    close = difflib.get_close_matches(name, names, n=3, cutoff=0.5)
    lowered = {n.lower(): n for n in names}
    if name.lower() in lowered and lowered[name.lower()] not in close:
        close.insert(0, lowered[name.lower()])
    hint = f" Did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
    raise ValueError(f"Unknown OMPL planner {name!r}.{hint} Available planners: {', '.join(names)}")


def _apply_planner_params(planner, params: dict[str, Any]) -> None:
    for key, value in params.items():
        setter = "set" + key[:1].upper() + key[1:]
        fn = getattr(planner, setter, None)
        if fn is None:
            options = sorted(m[3:] for m in dir(planner) if m.startswith("set") and len(m) > 3)
            raise ValueError(f"{type(planner).__name__} has no parameter {key!r} (no {setter}()); settable: {options}")
        fn(value)


def _fail(dof: int, planner: str, checks: int, msg: str, **kw) -> PlanResult:
    return PlanResult(
        ok=False,
        path=np.empty((0, dof)),
        planning_time_s=kw.pop("planning_time_s", 0.0),
        simplify_time_s=kw.pop("simplify_time_s", 0.0),
        planner=planner,
        validity_checks=checks,
        message=msg,
        **kw,
    )


def _dedupe(path: np.ndarray, tol: float = 1e-12) -> np.ndarray:
    keep = [0]
    for i in range(1, len(path)):
        if np.max(np.abs(path[i] - path[keep[-1]])) > tol:
            keep.append(i)
    if keep[-1] != len(path) - 1:  # always end exactly on the goal row
        keep[-1] = len(path) - 1
    return path[keep]


def plan_joint_path(
    start,
    goal,
    lower,
    upper,
    is_valid: Callable[[np.ndarray], bool],
    options: PlannerOptions | None = None,
    seed: int = 0,
) -> PlanResult:
    """Plan a collision-free joint path from ``start`` to ``goal`` inside the box [lower, upper].

    ``is_valid(q)`` gets a float64 array of shape (dof,). The returned ``path`` holds the (simplified) waypoints,
    exactly ``start`` first and ``goal`` last; every waypoint and every straight segment between consecutive
    waypoints has been verified at ``options.resolution_rad`` (``segments_verified``). The same ``seed`` gives the
    same path for planners that stop at their first solution (see the module docstring for the rest).
    Raises ValueError for an unknown planner name or inconsistent arguments.
    """
    opts = options or PlannerOptions()
    cls = _resolve_planner(opts.planner)
    start = np.asarray(start, dtype=float).reshape(-1)
    goal = np.asarray(goal, dtype=float).reshape(-1)
    lower = np.asarray(lower, dtype=float).reshape(-1)
    upper = np.asarray(upper, dtype=float).reshape(-1)
    dof = start.size
    if not (goal.size == lower.size == upper.size == dof) or dof == 0:
        raise ValueError(f"start/goal/lower/upper sizes differ: {start.size}, {goal.size}, {lower.size}, {upper.size}")
    if not np.all(upper > lower):
        raise ValueError("every joint needs upper > lower")
    if opts.resolution_rad <= 0 or opts.attempts < 1 or opts.time_limit_s <= 0:
        raise ValueError("resolution_rad and time_limit_s must be > 0 and attempts >= 1")
    if opts.max_validity_checks is not None and opts.planner in _THREADED_PLANNERS:
        raise ValueError(f"max_validity_checks is not supported for {opts.planner} (its helper thread would deadlock)")

    checker = _CountingChecker(is_valid, dof)
    name = opts.planner
    res = float(opts.resolution_rad)

    for label, q in (("start", start), ("goal", goal)):
        if not np.all(np.isfinite(q)):
            return _fail(dof, name, checker.count, f"{label} state is not finite: {q}")
        if np.any(q < lower - 1e-9) or np.any(q > upper + 1e-9):
            bad = np.nonzero((q < lower - 1e-9) | (q > upper + 1e-9))[0].tolist()
            return _fail(dof, name, checker.count, f"{label} state outside the joint bounds (joints {bad})")
    start = np.clip(start, lower, upper)
    goal = np.clip(goal, lower, upper)
    for label, q in (("start", start), ("goal", goal)):
        ok = checker(q)
        checker.reraise()
        if not ok:
            return _fail(dof, name, checker.count, f"{label} state is invalid (in collision)")

    if np.max(np.abs(goal - start)) <= 1e-9:
        return PlanResult(True, np.stack([start, goal]), 0.0, 0.0, name, checker.count,
                          "start equals goal", direct=True, segments_verified=True)

    if opts.try_direct:
        t0 = time.perf_counter()
        free = segment_is_valid(start, goal, checker, res)
        checker.reraise()
        dt = time.perf_counter() - t0
        if free:
            return PlanResult(True, np.stack([start, goal]), dt, 0.0, name, checker.count,
                              "direct segment is valid", direct=True, segments_verified=True)

    extent = float(np.linalg.norm(upper - lower))
    fraction = min(1.0, res / extent)
    total_plan = 0.0
    total_simplify = 0.0
    failures: list[str] = []
    with _LOCK:
        for attempt in range(opts.attempts):
            _seed_ompl(_derive_seed(seed, attempt))
            space = ob.RealVectorStateSpace(dof)
            bounds = ob.RealVectorBounds(dof)
            for i in range(dof):
                bounds.setLow(i, float(lower[i]))
                bounds.setHigh(i, float(upper[i]))
            space.setBounds(bounds)
            ss = og.SimpleSetup(space)
            ss.setStateValidityChecker(checker.ompl_state)
            si = ss.getSpaceInformation()
            si.setStateValidityCheckingResolution(fraction)
            s_state = space.allocState()
            g_state = space.allocState()
            for i in range(dof):
                s_state[i] = float(start[i])
                g_state[i] = float(goal[i])
            ss.setStartAndGoalStates(s_state, g_state)  # must precede setup() (segfault otherwise)
            planner = cls(si)
            _apply_planner_params(planner, opts.planner_params)
            ss.setPlanner(planner)

            t0 = time.perf_counter()
            if opts.max_validity_checks is not None:
                budget = checker.count + int(opts.max_validity_checks)
                deadline = t0 + opts.time_limit_s
                ptc = ob.PlannerTerminationCondition(
                    lambda: checker.count >= budget or time.perf_counter() >= deadline
                )
                ss.solve(ptc)
            else:
                ss.solve(float(opts.time_limit_s))
            total_plan += time.perf_counter() - t0
            checker.reraise()
            if not ss.haveExactSolutionPath():
                failures.append(f"attempt {attempt + 1}: {ss.getLastPlannerStatus().asString()}")
                continue

            if opts.simplify and opts.simplify_time_s > 0:
                t1 = time.perf_counter()
                if opts.max_validity_checks is not None:  # the same budget rule as the solve, for the same reason
                    s_budget = checker.count + int(opts.max_validity_checks)
                    s_deadline = t1 + opts.simplify_time_s * 10
                    ss.simplifySolution(
                        ob.PlannerTerminationCondition(lambda: checker.count >= s_budget or time.perf_counter() >= s_deadline)
                    )
                else:
                    ss.simplifySolution(float(opts.simplify_time_s))
                total_simplify += time.perf_counter() - t1
                checker.reraise()

            states = ss.getSolutionPath().getStates()
            path = np.array([st[0:dof] for st in states], dtype=float)
            path[0] = start
            path[-1] = goal
            path = _dedupe(path)
            if len(path) < 2:
                path = np.stack([start, goal])
            verified = path_is_valid(path[1:-1], checker, res) if len(path) > 2 else True
            verified = verified and all(
                segment_is_valid(path[i], path[i + 1], checker, res) for i in range(len(path) - 1)
            )
            checker.reraise()
            if not verified:
                failures.append(f"attempt {attempt + 1}: returned path failed the re-check at {res} rad")
                continue
            return PlanResult(
                ok=True,
                path=path,
                planning_time_s=total_plan,
                simplify_time_s=total_simplify,
                planner=name,
                validity_checks=checker.count,
                message=f"solved on attempt {attempt + 1}; {len(path)} waypoints, segments verified at {res} rad",
                attempts_used=attempt + 1,
                segments_verified=True,
            )

    return _fail(dof, name, checker.count, f"no exact solution ({'; '.join(failures)})",
                 planning_time_s=total_plan, simplify_time_s=total_simplify, attempts_used=opts.attempts)
