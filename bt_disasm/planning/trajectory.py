"""Time parameterisation of piecewise-linear joint paths under per-joint velocity and acceleration limits.

Approach: rest-to-rest per straight segment
-------------------------------------------
A planner returns waypoints joined by *straight* joint-space segments, and only those segments were
collision-checked. A cubic spline through the waypoints (``toppra.SplineInterpolator``) overshoots at the corners
and leaves that validated corridor. Passing through a corner at non-zero speed needs an infinite acceleration (the
velocity direction jumps), so an exact path follower must stop at every corner. We therefore parameterise every
segment separately, rest-to-rest, along ``q(s) = (1 - s) p_i + s p_{i+1}``, ``s in [0, 1]``:

* ``method="toppra"``: TOPPRA (``toppra.algorithm.TOPPRA``, ``JointVelocityConstraint``,
  ``JointAccelerationConstraint``, seidel solver) on an exact linear geometric path (``_LinearPath``; q'' = 0), with
  ``toppra_gridpoints`` uniform gridpoints, zero path velocity at both ends. Between gridpoints the path
  acceleration is constant (as in ``toppra.parametrizer.ParametrizeConstAccel``); on a straight line joint
  accelerations are ``d * s''``, so the limits TOPPRA enforces at the gridpoints hold everywhere.
* ``method="trapezoid"``: the analytic bang-coast-bang (or bang-bang) profile in ``s`` with
  ``s'_max = min_j vmax_j / |d_j|`` and ``s''_max = min_j amax_j / |d_j|``: every joint moves synchronously and the
  limiting joint sits exactly on its limit. For a straight segment with box limits this profile *is* the
  time-optimal one, so TOPPRA can only match it (from above, by its discretisation error: +0.2 % at 20 gridpoints,
  < 0.01 % at 50) while costing ~3.4 ms instead of ~0.3 ms per segment (both including the sampling at
  ``dt_sample`` = 0.01 s; 2-core dev machine). It is the fallback when TOPPRA fails and the cross-check in the
  tests; prefer it where parameterisation time matters.

The deviation from the piecewise-linear path is zero up to rounding: positions are convex combinations of the two
segment ends with ``s`` clamped to [0, 1], and the stored samples include every profile breakpoint, so the cubic
Hermite interpolation in :meth:`Trajectory.sample` reproduces the piecewise-quadratic ``s(t)`` exactly (it never
straddles a corner or an acceleration switch). Stopping at each waypoint costs time on paths with many waypoints;
corner blending would be faster but leaves the validated corridor, so it would need a fresh collision check.

Blended: through the corners without stopping
---------------------------------------------
:func:`time_parameterize_blended` does exactly that: a clamped cubic spline through the waypoints
(``toppra.SplineInterpolator``, parameterised by chord length), timed by TOPPRA under the same limits, then
checked state by state (at most ``resolution`` apart, joint bounds included) by the caller's validity test. When
the spline leaves the free space (or the limits or TOPPRA fail) it returns None and the caller keeps the
rest-to-rest timing. Plans around another robot have several corners; in a three-robot run at full speed a
six-waypoint way round took 6.3 s stopping at each and 4.6 s blended. Under low velocity limits (scaling 0.1)
against the same acceleration, a stop costs next to nothing and the longer spline is rarely faster.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Trajectory", "time_parameterize", "time_parameterize_blended", "deviation_from_polyline", "segment_profile"]

_DUP_TOL = 1e-12  # max-norm distance under which consecutive waypoints count as duplicates
_KNOT_MERGE = 1e-9  # drop uniform sample times this close to a profile breakpoint


def _hermite(u, h, p0, p1, v0, v1):
    """Cubic Hermite position at normalised time ``u`` in an interval of length ``h`` (scalar or arrays)."""
    u2 = u * u
    u3 = u2 * u
    return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * h * v0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * h * v1


@dataclass
class Trajectory:
    """Sampled joint trajectory, interpolated by cubic Hermite splines on (positions, velocities).

    ``waypoint_times[i]`` is the time at which the i-th input waypoint is reached (at rest).
    ``segment_methods[k]`` says which method parameterised segment k ("toppra", "trapezoid", "trapezoid-fallback").
    """

    times: np.ndarray  # (M,) strictly increasing
    positions: np.ndarray  # (M, dof)
    velocities: np.ndarray  # (M, dof)
    waypoint_times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    segment_methods: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.times = np.asarray(self.times, dtype=float).reshape(-1)
        self.positions = np.atleast_2d(np.asarray(self.positions, dtype=float))
        self.velocities = np.atleast_2d(np.asarray(self.velocities, dtype=float))
        self.waypoint_times = np.asarray(self.waypoint_times, dtype=float).reshape(-1)
        m = self.times.size
        if m == 0 or self.positions.shape[0] != m or self.velocities.shape != self.positions.shape:
            raise ValueError(f"inconsistent trajectory arrays: {self.times.shape}, {self.positions.shape}, "
                             f"{self.velocities.shape}")
        if m > 1 and not np.all(np.diff(self.times) > 0):
            raise ValueError("trajectory times must be strictly increasing")

    @property
    def dof(self) -> int:
        return self.positions.shape[1]

    @property
    def start_time(self) -> float:
        return float(self.times[0])

    @property
    def end_time(self) -> float:
        return float(self.times[-1])

    @property
    def duration(self) -> float:
        return float(self.times[-1] - self.times[0])

    def sample(self, t: float) -> np.ndarray:
        """Position at time t; clamped to the first/last point outside [start_time, end_time].

        Scalar fast path (the controller samples every physics step): one Hermite interval, no masks."""
        times = self.times
        m = times.size
        if m == 1 or t <= times[0]:
            return self.positions[0].copy()
        if t >= times[-1]:
            return self.positions[-1].copy()
        i = int(np.searchsorted(times, t, side="right")) - 1
        h = times[i + 1] - times[i]
        return _hermite((t - times[i]) / h, h, self.positions[i], self.positions[i + 1],
                        self.velocities[i], self.velocities[i + 1])

    def sample_velocity(self, t: float) -> np.ndarray:
        return self.sample_many(np.array([t], dtype=float), derivative=1)[0]

    def sample_many(self, ts: np.ndarray, derivative: int = 0) -> np.ndarray:
        """Positions (derivative=0), velocities (1) or accelerations (2) at times ``ts`` -> (len(ts), dof).
        Outside the time range the trajectory holds its end points (zero velocity and acceleration there)."""
        ts = np.asarray(ts, dtype=float).reshape(-1)
        m = self.times.size
        if m == 1:
            if derivative == 0:
                return np.repeat(self.positions, ts.size, axis=0)
            return np.zeros((ts.size, self.dof))
        outside = (ts < self.times[0]) | (ts > self.times[-1])
        tc = np.clip(ts, self.times[0], self.times[-1])
        i = np.clip(np.searchsorted(self.times, tc, side="right") - 1, 0, m - 2)
        h = (self.times[i + 1] - self.times[i])[:, None]
        u = ((tc - self.times[i])[:, None]) / h
        p0, p1 = self.positions[i], self.positions[i + 1]
        v0, v1 = self.velocities[i], self.velocities[i + 1]
        u2 = u * u
        if derivative == 0:
            out = _hermite(u, h, p0, p1, v0, v1)
        elif derivative == 1:
            out = ((6 * u2 - 6 * u) * (p0 - p1) / h + (3 * u2 - 4 * u + 1) * v0 + (3 * u2 - 2 * u) * v1)
            out[outside] = 0.0
        elif derivative == 2:
            out = ((12 * u - 6) * (p0 - p1) / (h * h) + ((6 * u - 4) * v0 + (6 * u - 2) * v1) / h)
            out[outside] = 0.0
        else:
            raise ValueError("derivative must be 0, 1 or 2")
        return out

    def shifted(self, dt: float) -> "Trajectory":
        """The same motion with its time axis moved by ``dt`` (starts at ``start_time + dt``); ``sample`` before
        the new start holds the first point."""
        return Trajectory(self.times + dt, self.positions.copy(), self.velocities.copy(),
                          self.waypoint_times + dt, list(self.segment_methods))

    def delayed(self, dt: float) -> "Trajectory":
        """A trajectory that keeps ``start_time`` but holds the first point for ``dt`` seconds before moving
        (duration grows by ``dt``). Assumes the motion starts at rest, as ``time_parameterize`` output does."""
        if dt < 0:
            raise ValueError("delay must be >= 0")
        if dt == 0:
            return self.shifted(0.0)
        t0 = self.times[:1]
        return Trajectory(
            np.concatenate([t0, self.times + dt]),
            np.concatenate([self.positions[:1], self.positions]),
            np.concatenate([np.zeros((1, self.dof)), self.velocities]),
            self.waypoint_times + dt,
            list(self.segment_methods),
        )


def deviation_from_polyline(points: np.ndarray, waypoints: np.ndarray) -> np.ndarray:
    """Euclidean distance of each point (K, dof) to the piecewise-linear path through ``waypoints`` (N, dof)."""
    points = np.atleast_2d(np.asarray(points, dtype=float))
    wp = np.atleast_2d(np.asarray(waypoints, dtype=float))
    if len(wp) == 1:
        return np.linalg.norm(points - wp[0], axis=1)
    a = wp[:-1]  # (S, dof)
    d = wp[1:] - a
    dd = np.einsum("sj,sj->s", d, d)
    rel = points[:, None, :] - a[None, :, :]  # (K, S, dof)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.where(dd > 0, np.einsum("ksj,sj->ks", rel, d) / np.where(dd > 0, dd, 1.0), 0.0)
    s = np.clip(s, 0.0, 1.0)
    closest = a[None] + s[..., None] * d[None]
    return np.min(np.linalg.norm(points[:, None, :] - closest, axis=2), axis=1)


# --------------------------------------------------------------------------------------------------------------
# One segment: a piecewise-constant-acceleration profile s(t), s in [0, 1], rest to rest.
# Knots (t_k, s_k, sd_k); constant sdd between knots.


def _path_limits(d: np.ndarray, vmax: np.ndarray, amax: np.ndarray) -> tuple[float, float]:
    ad = np.abs(d)
    moving = ad > 0
    return float(np.min(vmax[moving] / ad[moving])), float(np.min(amax[moving] / ad[moving]))


def _trapezoid_profile(d: np.ndarray, vmax: np.ndarray, amax: np.ndarray) -> tuple[np.ndarray, ...]:
    sd_max, sdd_max = _path_limits(d, vmax, amax)
    if sd_max * sd_max / sdd_max >= 1.0:  # never reaches cruise speed: bang-bang
        ta = math.sqrt(1.0 / sdd_max)
        return (np.array([0.0, ta, 2 * ta]), np.array([0.0, 0.5, 1.0]), np.array([0.0, sdd_max * ta, 0.0]))
    ta = sd_max / sdd_max
    sa = 0.5 * sd_max * ta
    tc = (1.0 - 2 * sa) / sd_max
    return (np.array([0.0, ta, ta + tc, 2 * ta + tc]), np.array([0.0, sa, 1.0 - sa, 1.0]),
            np.array([0.0, sd_max, sd_max, 0.0]))


_TOPPRA = None


def _toppra():
    """Lazy import: importing toppra pulls in matplotlib (~1.5 s). toppra's plotting helpers are never called
    here, so its ``import matplotlib.pyplot`` is deferred (``bt_disasm.deferred``): about 0.4 s less."""
    global _TOPPRA
    if _TOPPRA is None:
        from bt_disasm.deferred import deferred_imports

        with deferred_imports("matplotlib", "matplotlib.pyplot"):
            import toppra
            import toppra.algorithm
            import toppra.constraint
            import toppra.interpolator
            from toppra.interpolator import AbstractGeometricPath

        class _LinearPath(AbstractGeometricPath):
            """q(s) = a + s d on [0, 1]: the exact straight segment (no spline overshoot)."""

            def __init__(self, a: np.ndarray, b: np.ndarray):
                self.a = np.asarray(a, dtype=float)
                self.d = np.asarray(b, dtype=float) - self.a

            def __call__(self, path_positions, order: int = 0):
                ss = np.asarray(path_positions, dtype=float)
                if order == 0:
                    return self.a + np.multiply.outer(ss, self.d)
                if order == 1:
                    return np.broadcast_to(self.d, ss.shape + self.d.shape).copy()
                return np.zeros(ss.shape + self.d.shape)

            @property
            def dof(self) -> int:
                return self.d.size

            @property
            def path_interval(self):
                return np.array([0.0, 1.0])

        _TOPPRA = (toppra, _LinearPath)
    return _TOPPRA


def _toppra_profile(a, b, constraints, gridpoints: np.ndarray):
    toppra, linear_path = _toppra()
    inst = toppra.algorithm.TOPPRA(constraints, linear_path(a, b), gridpoints=gridpoints, solver_wrapper="seidel")
    inst.compute_parameterization(0.0, 0.0)
    data = inst.problem_data
    if data.return_code != toppra.algorithm.ParameterizationReturnCode.Ok or data.sd_vec is None:
        raise RuntimeError(f"TOPPRA failed: {data.return_code}")
    s = np.asarray(data.gridpoints, dtype=float).reshape(-1)
    sd = np.maximum(np.asarray(data.sd_vec, dtype=float).reshape(-1), 0.0)
    sd[0] = sd[-1] = 0.0
    denom = sd[:-1] + sd[1:]
    if np.any(denom <= 0) or not np.all(np.isfinite(sd)):
        raise RuntimeError("TOPPRA returned a zero-velocity interior interval")
    dt = 2.0 * np.diff(s) / denom
    return np.concatenate([[0.0], np.cumsum(dt)]), s, sd


def segment_profile(a, b, vmax, amax, method: str = "toppra", toppra_gridpoints: int = 50, _constraints=None):
    """(t_knots, s_knots, sd_knots, method_used) of the rest-to-rest profile along a -> b."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    d = b - a
    if method == "toppra":
        try:
            if _constraints is None:
                tp = _toppra()[0]
                _constraints = [tp.constraint.JointVelocityConstraint(np.asarray(vmax, dtype=float)),
                                tp.constraint.JointAccelerationConstraint(np.asarray(amax, dtype=float))]
            return (*_toppra_profile(a, b, _constraints, np.linspace(0.0, 1.0, toppra_gridpoints + 1)), "toppra")
        except Exception:  # noqa: BLE001 - any TOPPRA failure falls back to the exact analytic profile
            return (*_trapezoid_profile(d, np.asarray(vmax, float), np.asarray(amax, float)), "trapezoid-fallback")
    if method == "trapezoid":
        return (*_trapezoid_profile(d, np.asarray(vmax, float), np.asarray(amax, float)), "trapezoid")
    raise ValueError(f"unknown method {method!r}: use 'toppra' or 'trapezoid'")


def _eval_profile(tk, sk, sdk, ts):
    """s(t), sd(t) of a piecewise-constant-acceleration profile at times ts (within [0, tk[-1]])."""
    h = np.diff(tk)
    sdd = (sdk[1:] - sdk[:-1]) / h
    i = np.clip(np.searchsorted(tk, ts, side="right") - 1, 0, len(tk) - 2)
    tau = ts - tk[i]
    s = sk[i] + sdk[i] * tau + 0.5 * sdd[i] * tau * tau
    sd = sdk[i] + sdd[i] * tau
    return np.clip(s, 0.0, 1.0), np.maximum(sd, 0.0)


def time_parameterize(
    waypoints,
    vmax,
    amax,
    method: str = "toppra",
    dt_sample: float = 0.01,
    toppra_gridpoints: int = 50,
) -> Trajectory:
    """Time-parameterise the piecewise-linear path through ``waypoints`` (N, dof), stopping at every waypoint.

    Velocities respect ``vmax`` and accelerations ``amax`` (per joint, > 0) everywhere; consecutive duplicate
    waypoints are skipped (reached at the same time). Samples are at most ``dt_sample`` apart and include every
    waypoint and acceleration switch. A single waypoint gives a one-sample, zero-duration trajectory.
    """
    wp = np.atleast_2d(np.asarray(waypoints, dtype=float))
    if wp.ndim != 2 or wp.shape[0] == 0:
        raise ValueError("waypoints must be (N, dof) with N >= 1")
    n, dof = wp.shape
    vmax = np.broadcast_to(np.asarray(vmax, dtype=float), (dof,)).copy()
    amax = np.broadcast_to(np.asarray(amax, dtype=float), (dof,)).copy()
    if not (np.all(vmax > 0) and np.all(amax > 0) and np.all(np.isfinite(vmax)) and np.all(np.isfinite(amax))):
        raise ValueError("vmax and amax must be finite and > 0")
    if not np.all(np.isfinite(wp)):
        raise ValueError("waypoints must be finite")
    if dt_sample <= 0:
        raise ValueError("dt_sample must be > 0")
    if method not in ("toppra", "trapezoid"):
        raise ValueError(f"unknown method {method!r}: use 'toppra' or 'trapezoid'")

    constraints = None
    if method == "toppra":
        tp = _toppra()[0]
        constraints = [tp.constraint.JointVelocityConstraint(vmax), tp.constraint.JointAccelerationConstraint(amax)]

    times = [np.zeros(1)]
    pos = [wp[:1].copy()]
    vel = [np.zeros((1, dof))]
    wp_times = np.zeros(n)
    methods: list[str] = []
    t_now = 0.0
    last = 0  # index of the last distinct waypoint
    for k in range(1, n):
        a, b = wp[last], wp[k]
        if np.max(np.abs(b - a)) <= _DUP_TOL:
            wp_times[k] = t_now
            continue
        tk, sk, sdk, used = segment_profile(a, b, vmax, amax, method, toppra_gridpoints, constraints)
        methods.append(used)
        T = float(tk[-1])
        m = max(1, int(math.ceil(T / dt_sample - 1e-9)))
        uni = np.linspace(0.0, T, m + 1)[1:-1]
        inner = tk[1:-1]
        if inner.size and uni.size:
            j = np.clip(np.searchsorted(inner, uni), 1, inner.size) - 1
            near = np.minimum(np.abs(uni - inner[j]), np.abs(uni - inner[np.minimum(j + 1, inner.size - 1)]))
            uni = uni[near > _KNOT_MERGE]
        ts = np.unique(np.concatenate([inner, uni]))
        s, sd = _eval_profile(tk, sk, sdk, ts)
        d = b - a
        seg_pos = (1.0 - s)[:, None] * a + s[:, None] * b
        seg_vel = sd[:, None] * d
        times += [t_now + ts, np.array([t_now + T])]
        pos += [seg_pos, b[None].copy()]
        vel += [seg_vel, np.zeros((1, dof))]
        t_now += T
        wp_times[k] = t_now
        last = k
    return Trajectory(np.concatenate(times), np.concatenate(pos), np.concatenate(vel), wp_times, methods)


def time_parameterize_blended(
    waypoints,
    vmax,
    amax,
    is_valid=None,
    lower=None,
    upper=None,
    resolution: float = 0.05,
    dt_sample: float = 0.01,
    gridpoints: int = 100,
    limit_margin: float = 0.99,
) -> Trajectory | None:
    """Time-optimal motion along a cubic spline through ``waypoints`` (N >= 3, dof), at rest only at both ends.

    The spline (zero end velocity) passes every waypoint but not the straight segments between them, so every
    state along it, at most ``resolution`` (Euclidean, rad) apart, must lie inside ``lower``..``upper`` and pass
    ``is_valid(q)``; None if one does not, or if TOPPRA fails. TOPPRA keeps the limits at its gridpoints
    (``limit_margin`` leaves room between them); where they are still passed in between, time is stretched."""
    wp = np.atleast_2d(np.asarray(waypoints, dtype=float))
    keep = np.concatenate([[True], np.max(np.abs(np.diff(wp, axis=0)), axis=1) > _DUP_TOL])
    wp = wp[keep]
    if wp.shape[0] < 3:
        return None
    dof = wp.shape[1]
    vmax = np.broadcast_to(np.asarray(vmax, dtype=float), (dof,))
    amax = np.broadcast_to(np.asarray(amax, dtype=float), (dof,))
    chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(wp, axis=0), axis=1))])
    s_wp = chord / chord[-1]
    toppra = _toppra()[0]
    path = toppra.interpolator.SplineInterpolator(s_wp, wp, bc_type="clamped")
    # the geometric check first (it needs no timing): dense enough that neighbours are within ``resolution``
    n = max(2, int(math.ceil(4 * chord[-1] / resolution)))
    ss = np.linspace(0.0, 1.0, n + 1)
    qs = path(ss)
    while np.max(np.linalg.norm(np.diff(qs, axis=0), axis=1)) > resolution:
        ss = np.linspace(0.0, 1.0, 2 * (len(ss) - 1) + 1)
        qs = path(ss)
    if lower is not None and np.any(qs < np.asarray(lower) - 1e-9):
        return None
    if upper is not None and np.any(qs > np.asarray(upper) + 1e-9):
        return None
    if is_valid is not None and not all(is_valid(q) for q in qs[1:-1]):
        return None
    grid = np.unique(np.concatenate([np.linspace(0.0, 1.0, gridpoints + 1), s_wp]))
    constraints = [
        toppra.constraint.JointVelocityConstraint(vmax * limit_margin),
        toppra.constraint.JointAccelerationConstraint(amax * limit_margin),
    ]
    inst = toppra.algorithm.TOPPRA(constraints, path, parametrizer="ParametrizeConstAccel", gridpoints=grid, solver_wrapper="seidel")
    jt = inst.compute_trajectory(0.0, 0.0)
    if jt is None or not np.isfinite(jt.duration) or jt.duration <= 0:
        return None
    T = float(jt.duration)
    m = max(2, int(math.ceil(T / dt_sample - 1e-9)))
    # the path acceleration switches at TOPPRA's gridpoints: keep them as sample times, so the Hermite
    # interpolation never straddles a switch (it would overshoot the acceleration limit there)
    t_grid = np.asarray(jt._ts, dtype=float)
    uni = np.linspace(0.0, T, m + 1)
    j = np.clip(np.searchsorted(t_grid, uni), 1, t_grid.size - 1)
    uni = uni[np.minimum(np.abs(uni - t_grid[j - 1]), np.abs(uni - t_grid[j])) > _KNOT_MERGE]
    ts = np.unique(np.concatenate([t_grid[(t_grid > 0) & (t_grid < T)], uni, [0.0, T]]))
    pos = np.asarray(jt.eval(ts), dtype=float)
    vel = np.asarray(jt.evald(ts), dtype=float)
    pos[0], pos[-1] = wp[0], wp[-1]
    vel[0] = vel[-1] = 0.0
    # between gridpoints the velocity may pass its limit a little (more so under low velocity limits, where the
    # path speed changes fast relative to the grid): stretch time until both limits hold everywhere
    fine = np.linspace(0.0, T, 4 * m + 1)
    over = max(float(np.max(np.abs(jt.evald(fine)) / vmax)), math.sqrt(float(np.max(np.abs(jt.evaldd(fine)) / amax))))
    if over > 1.1:
        return None  # far off: something is wrong with this parameterisation, keep the rest-to-rest one
    k = max(1.0, over * (1 + 1e-9))
    t_wp = t_grid[np.searchsorted(np.asarray(jt._ss, dtype=float), s_wp - 1e-12)]
    t_wp[0], t_wp[-1] = 0.0, T
    return Trajectory(ts * k, pos, vel / k, t_wp * k, ["toppra-spline"])
