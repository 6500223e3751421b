"""Tests for bt_disasm.planning.trajectory: limits, rest at waypoints, corridor, sampling, fallbacks."""
import time

import numpy as np
import pytest

import bt_disasm.planning.trajectory as trajmod
from bt_disasm.planning.trajectory import Trajectory, deviation_from_polyline, time_parameterize, time_parameterize_blended

VMAX = np.array([2.09, 2.09, 3.14, 3.14, 3.14, 3.14])  # UR10-like
AMAX = np.full(6, 2.5)
METHODS = ["toppra", "trapezoid"]


def random_path(seed, n=6, dof=6):
    rng = np.random.default_rng(seed)
    wp = rng.uniform(-2.0, 2.0, (n, dof))
    if n > 2:
        wp[2, 3:] = wp[1, 3:]  # some joints idle on one segment
    return wp


def dense(tr, n=20001, pad=0.0):
    return np.linspace(tr.start_time - pad, tr.end_time + pad, n)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_limits_rest_waypoints_and_corridor(method, seed):
    wp = random_path(seed)
    tr = time_parameterize(wp, VMAX, AMAX, method=method)
    assert tr.segment_methods == [method] * (len(wp) - 1)
    ts = dense(tr)
    q = tr.sample_many(ts)
    v = tr.sample_many(ts, derivative=1)
    a = tr.sample_many(ts, derivative=2)
    # analytic derivatives of the interpolant respect the limits
    assert np.max(np.abs(v) / VMAX) <= 1 + 1e-6
    assert np.max(np.abs(a) / AMAX) <= 1 + 1e-6
    # and so do finite differences of the sampled positions / velocities (within 1 %)
    dt = np.diff(ts)[:, None]
    assert np.max(np.abs(np.diff(q, axis=0) / dt) / VMAX) <= 1.01
    assert np.max(np.abs(np.diff(v, axis=0) / dt) / AMAX) <= 1.01
    # the limiting joint reaches its limit on each segment (time-optimal per segment, not just feasible)
    assert np.max(np.abs(a) / AMAX) > 0.99
    # starts and ends at rest, stops at and passes exactly through every waypoint
    np.testing.assert_array_equal(tr.sample_velocity(0.0), np.zeros(6))
    np.testing.assert_array_equal(tr.sample_velocity(tr.duration), np.zeros(6))
    np.testing.assert_allclose(tr.sample_many(tr.waypoint_times), wp, atol=1e-12)
    np.testing.assert_allclose(tr.sample_many(tr.waypoint_times, derivative=1), 0.0, atol=1e-12)
    assert tr.waypoint_times[0] == 0.0 and tr.waypoint_times[-1] == pytest.approx(tr.duration)
    # never leaves the piecewise-linear corridor
    dev = deviation_from_polyline(q, wp)
    assert dev.max() < 1e-9, dev.max()
    # sampling grid: at most dt_sample apart
    assert np.max(np.diff(tr.times)) <= 0.01 + 1e-12


@pytest.mark.parametrize("seed", range(5))
def test_toppra_not_longer_than_trapezoid(seed):
    wp = random_path(seed)
    vmax = VMAX * np.random.default_rng(seed).uniform(0.2, 1.0, 6)  # mix triangular and trapezoidal profiles
    t_top = time_parameterize(wp, vmax, AMAX, method="toppra").duration
    t_trap = time_parameterize(wp, vmax, AMAX, method="trapezoid").duration
    # the analytic profile is time-optimal on a straight segment; TOPPRA matches it up to discretisation
    assert t_top <= t_trap * 1.002 + 1e-6
    assert t_top >= t_trap * (1 - 1e-6)


def test_trapezoid_duration_closed_form():
    # 1 rad on joint 0 with vmax 1, amax 2: accelerate 0.5 s (0.25 rad), cruise 0.5 rad (0.5 s), brake 0.5 s
    tr = time_parameterize(np.array([[0.0, 0.0], [1.0, 0.0]]), [1.0, 1.0], [2.0, 2.0], method="trapezoid")
    assert tr.duration == pytest.approx(1.5)
    # triangle: 0.2 rad, amax 2 -> 2 * sqrt(0.2 / 2)
    tr = time_parameterize(np.array([[0.0, 0.0], [0.2, 0.0]]), [1.0, 1.0], [2.0, 2.0], method="trapezoid")
    assert tr.duration == pytest.approx(2 * np.sqrt(0.1))
    # synchronised: the slower joint is the limiting one, the other moves proportionally
    tr = time_parameterize(np.array([[0.0, 0.0], [1.0, 0.5]]), [1.0, 1.0], [2.0, 2.0], method="trapezoid")
    assert tr.duration == pytest.approx(1.5)
    q = tr.sample_many(np.linspace(0, tr.duration, 101))
    np.testing.assert_allclose(q[:, 1], 0.5 * q[:, 0], atol=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_two_points_duplicates_and_single_point(method):
    a, b = np.zeros(6), np.full(6, 0.5)
    tr2 = time_parameterize(np.stack([a, b]), VMAX, AMAX, method=method)
    assert tr2.duration > 0 and len(tr2.segment_methods) == 1
    trd = time_parameterize(np.stack([a, a, b, b, b]), VMAX, AMAX, method=method)
    assert trd.duration == pytest.approx(tr2.duration)
    assert len(trd.segment_methods) == 1
    np.testing.assert_allclose(trd.waypoint_times, [0, 0, tr2.duration, tr2.duration, tr2.duration])
    tr1 = time_parameterize(a[None], VMAX, AMAX, method=method)
    assert tr1.duration == 0.0
    np.testing.assert_array_equal(tr1.sample(3.0), a)
    np.testing.assert_array_equal(tr1.sample_many(np.array([0.0, 1.0]), derivative=1), np.zeros((2, 6)))
    trs = time_parameterize(np.stack([a, a, a]), VMAX, AMAX, method=method)
    assert trs.duration == 0.0 and trs.times.size == 1


@pytest.mark.parametrize("method", METHODS)
def test_sample_is_continuous_and_clamps(method):
    wp = random_path(3)
    tr = time_parameterize(wp, VMAX, AMAX, method=method, dt_sample=0.05)
    # left/right limits at every stored sample time agree (C1 Hermite interpolation)
    eps = 1e-7
    inner = tr.times[1:-1]
    for der, bound in ((0, VMAX), (1, AMAX)):
        left = tr.sample_many(inner - eps, der)
        right = tr.sample_many(inner + eps, der)
        assert np.max(np.abs(right - left) / bound) <= 3 * eps
    # Lipschitz along a dense grid: |dq| <= vmax dt
    ts = np.linspace(0, tr.duration, 50001)
    q = tr.sample_many(ts)
    assert np.max(np.abs(np.diff(q, axis=0)) / (VMAX * (ts[1] - ts[0]))) <= 1 + 1e-6
    # clamping outside [0, duration]
    np.testing.assert_array_equal(tr.sample(-1.0), wp[0])
    np.testing.assert_allclose(tr.sample(tr.duration + 5.0), wp[-1], atol=1e-12)
    np.testing.assert_array_equal(tr.sample_many(np.array([-1.0, tr.duration + 1]), derivative=1), 0.0)
    # the stored samples themselves are reproduced
    np.testing.assert_allclose(tr.sample_many(tr.times), tr.positions, atol=1e-12)


def test_shifted_and_delayed():
    wp = random_path(4, n=3)
    tr = time_parameterize(wp, VMAX, AMAX, method="trapezoid")
    sh = tr.shifted(2.0)
    assert sh.start_time == 2.0 and sh.duration == pytest.approx(tr.duration)
    np.testing.assert_array_equal(sh.sample(1.0), wp[0])  # holds the first point before it starts
    np.testing.assert_allclose(sh.sample(2.0 + 0.3), tr.sample(0.3), atol=1e-12)
    np.testing.assert_allclose(sh.waypoint_times, tr.waypoint_times + 2.0)
    de = tr.delayed(1.5)
    assert de.start_time == 0.0 and de.duration == pytest.approx(tr.duration + 1.5)
    ts = np.linspace(0, 1.5, 50)
    np.testing.assert_allclose(de.sample_many(ts), np.repeat(wp[:1], 50, axis=0), atol=1e-12)
    np.testing.assert_allclose(de.sample(1.5 + 0.7), tr.sample(0.7), atol=1e-12)
    np.testing.assert_allclose(de.sample_many(de.waypoint_times), wp, atol=1e-12)
    assert tr.delayed(0.0).duration == tr.duration
    with pytest.raises(ValueError):
        tr.delayed(-1.0)


def test_toppra_failure_falls_back_to_trapezoid(monkeypatch):
    def broken(*_args, **_kw):
        raise RuntimeError("TOPPRA failed")

    monkeypatch.setattr(trajmod, "_toppra_profile", broken)
    wp = random_path(5, n=3)
    tr = time_parameterize(wp, VMAX, AMAX, method="toppra")
    assert tr.segment_methods == ["trapezoid-fallback"] * 2
    ref = time_parameterize(wp, VMAX, AMAX, method="trapezoid")
    assert tr.duration == pytest.approx(ref.duration)


def test_bad_arguments():
    wp = random_path(0, n=2)
    with pytest.raises(ValueError):
        time_parameterize(wp, VMAX, AMAX, method="spline")
    with pytest.raises(ValueError):
        time_parameterize(wp, -VMAX, AMAX)
    with pytest.raises(ValueError):
        time_parameterize(wp, VMAX, np.zeros(6))
    with pytest.raises(ValueError):
        Trajectory(np.array([0.0, 0.0]), np.zeros((2, 1)), np.zeros((2, 1)))


def test_planned_path_stays_valid_when_executed():
    from bt_disasm.planning.ompl_planner import PlannerOptions, plan_joint_path

    half = np.array([0.6, 0.6, 10, 10, 10, 10])

    def valid(q):
        return not np.all(np.abs(q) < half + 0.05)

    start = np.array([-1.5, 0.0, 0.3, -0.2, 0.1, 0.0])
    goal = np.array([1.5, 0.0, -0.3, 0.2, 0.0, 0.4])
    res = plan_joint_path(start, goal, -np.pi * np.ones(6), np.pi * np.ones(6), valid, PlannerOptions(), seed=0)
    assert res.ok
    tr = time_parameterize(res.path, VMAX, AMAX)
    q = tr.sample_many(np.linspace(0, tr.duration, 5000))
    assert not np.any(np.all(np.abs(q) < half, axis=1))
    assert deviation_from_polyline(q, res.path).max() < 1e-9


@pytest.mark.parametrize("seed", [0, 1, 3])
def test_blended_passes_the_corners_moving_within_the_limits(seed):
    wp = random_path(seed, n=5)
    tr = time_parameterize_blended(wp, VMAX, AMAX)
    stop = time_parameterize(wp, VMAX, AMAX, method="trapezoid")
    assert tr.segment_methods == ["toppra-spline"]
    assert tr.duration < stop.duration  # no stop at the three corners
    ts = dense(tr)
    v, a = tr.sample_many(ts, derivative=1), tr.sample_many(ts, derivative=2)
    assert np.max(np.abs(v) / VMAX) <= 1 + 1e-6
    assert np.max(np.abs(a) / AMAX) <= 1 + 1e-6  # also where TOPPRA switches acceleration (kept as sample times)
    np.testing.assert_allclose(tr.sample_many(tr.waypoint_times), wp, atol=1e-9)  # through every waypoint
    inner = tr.sample_many(tr.waypoint_times[1:-1], derivative=1)
    assert np.all(np.linalg.norm(inner, axis=1) > 0.1)  # ... without stopping there
    np.testing.assert_array_equal(tr.sample_velocity(0.0), np.zeros(6))
    np.testing.assert_array_equal(tr.sample_velocity(tr.duration), np.zeros(6))
    assert np.max(np.diff(tr.times)) <= 0.01 + 1e-12


def test_blended_checks_the_spline_itself():
    """The spline cuts the corners the planner checked: a state it reaches off the polyline must be tested."""
    wp = np.array([[0.0, 0, 0, 0, 0, 0], [1.0, 0, 0, 0, 0, 0], [1.0, 1.0, 0, 0, 0, 0]])
    seen = []

    def valid(q):
        seen.append(q.copy())
        return True

    tr = time_parameterize_blended(wp, VMAX, AMAX, is_valid=valid, resolution=0.05)
    assert tr is not None
    steps = np.linalg.norm(np.diff(np.array(seen), axis=0), axis=1)
    assert steps.max() <= 0.05 + 1e-9  # checked at the planner's resolution
    assert deviation_from_polyline(np.array(seen), wp).max() > 0.01  # off the checked corridor: hence the test
    # only the checked corridor is free: no blended timing (the caller keeps the rest-to-rest one)
    assert time_parameterize_blended(wp, VMAX, AMAX, is_valid=lambda q: deviation_from_polyline(q[None], wp)[0] < 0.01) is None
    assert time_parameterize_blended(wp, VMAX, AMAX, upper=np.full(6, 1.0 - 1e-3)) is None  # overshoot past bounds
    assert time_parameterize_blended(wp[:2], VMAX, AMAX) is None  # no corner to blend


@pytest.mark.parametrize("method,budget_ms", [("trapezoid", 5.0), ("toppra", 50.0)])
def test_per_segment_cost(method, budget_ms):
    wp = np.random.default_rng(9).uniform(-2, 2, (41, 6))
    time_parameterize(wp[:2], VMAX, AMAX, method=method)  # warm up (lazy toppra import)
    t0 = time.perf_counter()
    time_parameterize(wp, VMAX, AMAX, method=method)
    per_segment_ms = (time.perf_counter() - t0) / 40 * 1e3
    print(f"{method}: {per_segment_ms:.3f} ms per segment")
    assert per_segment_ms < budget_ms  # generous: catches pathological slow-downs only
