"""Tests for bt_disasm.planning.ompl_planner on toy joint spaces with box obstacles."""
import numpy as np
import pytest

from bt_disasm.planning.ompl_planner import (
    PlannerOptions,
    available_planners,
    path_is_valid,
    plan_joint_path,
    segment_is_valid,
)

# --- 2-D toy: a box in the middle of [-1, 1]^2 ----------------------------------------------------------------
LO2, HI2 = -np.ones(2), np.ones(2)
BOX_HALF = np.array([0.3, 0.6])
MARGIN = 0.05  # the planner sees the box inflated by the planning resolution


def in_box(q, half=BOX_HALF):
    return bool(np.all(np.abs(q) < half))


def valid2(q):
    return not in_box(q, BOX_HALF + MARGIN)


START2, GOAL2 = np.array([-0.8, 0.0]), np.array([0.8, 0.0])

# --- 6-D toy: a slab blocking joints 0/1 near the origin, other joints free -----------------------------------
LO6, HI6 = -np.pi * np.ones(6), np.pi * np.ones(6)
SLAB_HALF = np.array([0.6, 0.6, 10, 10, 10, 10])


def valid6(q):
    return not in_box(q, SLAB_HALF + MARGIN)


START6 = np.array([-1.5, 0.0, 0.3, -0.2, 0.1, 0.0])
GOAL6 = np.array([1.5, 0.0, -0.3, 0.2, 0.0, 0.4])


def fine_check(path, half, step=1e-3):
    """Independent check against the *uninflated* obstacle: a path verified every 0.05 rad against the box
    inflated by 0.05 cannot touch the real box anywhere."""
    for a, b in zip(path[:-1], path[1:]):
        n = max(2, int(np.ceil(np.linalg.norm(b - a) / step)))
        for s in np.linspace(0.0, 1.0, n + 1):
            if in_box(a + s * (b - a), half):
                return False
    return True


def test_available_planners_lists_the_usual_ones():
    names = available_planners()
    for n in ("RRT", "RRTConnect", "RRTstar", "PRM", "BITstar", "KPIECE1"):
        assert n in names
    assert names == sorted(names)


@pytest.mark.parametrize("planner", ["RRT", "RRTConnect", "RRTstar", "PRM", "BITstar", "KPIECE1"])
def test_planners_go_around_the_box_2d(planner):
    opts = PlannerOptions(planner=planner, time_limit_s=0.2, resolution_rad=0.05)
    res = plan_joint_path(START2, GOAL2, LO2, HI2, valid2, opts, seed=1)
    assert res.ok, res.message
    assert not res.direct and res.attempts_used >= 1 and res.segments_verified
    assert res.planner == planner
    assert res.path.shape[1] == 2 and len(res.path) >= 3  # it must bend around the box
    np.testing.assert_array_equal(res.path[0], START2)
    np.testing.assert_array_equal(res.path[-1], GOAL2)
    assert all(valid2(q) for q in res.path)
    assert path_is_valid(res.path, valid2, 0.05)
    assert fine_check(res.path, BOX_HALF)
    assert np.all(res.path >= LO2) and np.all(res.path <= HI2)
    assert res.validity_checks > 0 and res.planning_time_s > 0


@pytest.mark.parametrize("planner", ["RRT", "RRTConnect", "RRTstar"])
def test_planners_6d(planner):
    opts = PlannerOptions(planner=planner, time_limit_s=0.3)
    res = plan_joint_path(START6, GOAL6, LO6, HI6, valid6, opts, seed=7)
    assert res.ok, res.message
    assert all(valid6(q) for q in res.path)
    assert path_is_valid(res.path, valid6, opts.resolution_rad)
    assert fine_check(res.path, SLAB_HALF, step=5e-3)
    np.testing.assert_array_equal(res.path[[0, -1]], np.stack([START6, GOAL6]))
    # no consecutive duplicates
    assert np.all(np.max(np.abs(np.diff(res.path, axis=0)), axis=1) > 0)


def test_unknown_planner_name_suggests_and_lists():
    with pytest.raises(ValueError) as err:
        plan_joint_path(START2, GOAL2, LO2, HI2, valid2, PlannerOptions(planner="RRTconect"), seed=0)
    msg = str(err.value)
    assert "Did you mean 'RRTConnect'" in msg
    assert "RRTstar" in msg and "BITstar" in msg  # the available ones are listed
    with pytest.raises(ValueError, match="Did you mean 'RRTstar'"):
        plan_joint_path(START2, GOAL2, LO2, HI2, valid2, PlannerOptions(planner="rrtstar"), seed=0)


def test_same_seed_same_path_in_process_and_no_seed_error_printed(capfd):
    opts = PlannerOptions(planner="RRTConnect")
    r1 = plan_joint_path(START6, GOAL6, LO6, HI6, valid6, opts, seed=3)
    r_other = plan_joint_path(START6, GOAL6, LO6, HI6, valid6, opts, seed=4)
    r2 = plan_joint_path(START6, GOAL6, LO6, HI6, valid6, opts, seed=3)
    assert r1.ok and r2.ok and r_other.ok
    np.testing.assert_array_equal(r1.path, r2.path)
    assert r1.validity_checks == r2.validity_checks
    assert not np.array_equal(r1.path, r_other.path)
    out, err = capfd.readouterr()
    assert "Random number generation" not in out + err
    assert "Info:" not in out + err  # OMPL's console chatter is silenced


def test_same_seed_same_path_for_rrt_2d():
    opts = PlannerOptions(planner="RRT", simplify=False)
    paths = [plan_joint_path(START2, GOAL2, LO2, HI2, valid2, opts, seed=11).path for _ in range(3)]
    for p in paths[1:]:
        np.testing.assert_array_equal(paths[0], p)


def test_check_budget_makes_asymptotically_optimal_planner_deterministic():
    opts = PlannerOptions(planner="RRTstar", time_limit_s=5.0, max_validity_checks=3000)
    r1 = plan_joint_path(START2, GOAL2, LO2, HI2, valid2, opts, seed=5)
    r2 = plan_joint_path(START2, GOAL2, LO2, HI2, valid2, opts, seed=5)
    assert r1.ok and r2.ok
    assert r1.planning_time_s < 2.0  # stopped by the budget, not the time limit
    np.testing.assert_array_equal(r1.path, r2.path)
    with pytest.raises(ValueError, match="not supported for PRM"):
        plan_joint_path(START2, GOAL2, LO2, HI2, valid2,
                        PlannerOptions(planner="PRM", max_validity_checks=100), seed=5)


def test_direct_shortcut_when_free():
    res = plan_joint_path(START2, np.array([-0.8, 0.9]), LO2, HI2, valid2, PlannerOptions(), seed=0)
    assert res.ok and res.direct and res.attempts_used == 0
    assert res.path.shape == (2, 2)
    assert res.message == "direct segment is valid"
    # ~0.9 / 0.05 interior checks plus start and goal
    assert 2 < res.validity_checks <= 2 + int(np.ceil(0.9 / 0.05))
    # without the shortcut the planner runs
    res2 = plan_joint_path(START2, np.array([-0.8, 0.9]), LO2, HI2, valid2,
                           PlannerOptions(try_direct=False), seed=0)
    assert res2.ok and not res2.direct and res2.attempts_used == 1
    assert path_is_valid(res2.path, valid2, 0.05)


def test_direct_segment_through_obstacle_is_not_taken():
    res = plan_joint_path(START2, GOAL2, LO2, HI2, valid2, PlannerOptions(), seed=0)
    assert res.ok and not res.direct
    assert not segment_is_valid(START2, GOAL2, valid2, 0.05)


def test_start_equals_goal():
    res = plan_joint_path(START2, START2 + 1e-12, LO2, HI2, valid2, PlannerOptions(), seed=0)
    assert res.ok and res.path.shape == (2, 2) and res.message == "start equals goal"


def test_invalid_start_goal_and_bounds():
    res = plan_joint_path(np.zeros(2), GOAL2, LO2, HI2, valid2, PlannerOptions(), seed=0)
    assert not res.ok and "start state is invalid" in res.message and res.path.shape == (0, 2)
    res = plan_joint_path(START2, np.zeros(2), LO2, HI2, valid2, PlannerOptions(), seed=0)
    assert not res.ok and "goal state is invalid" in res.message
    res = plan_joint_path(np.array([-1.5, 0.0]), GOAL2, LO2, HI2, valid2, PlannerOptions(), seed=0)
    assert not res.ok and "outside the joint bounds" in res.message
    with pytest.raises(ValueError):
        plan_joint_path(START2, GOAL6, LO2, HI2, valid2, PlannerOptions(), seed=0)


def test_infeasible_query_fails_cleanly():
    def walled(q):  # a wall across the whole space at x = 0
        return abs(q[0]) > 0.1

    opts = PlannerOptions(time_limit_s=0.05, attempts=2)
    res = plan_joint_path(START2, GOAL2, LO2, HI2, walled, opts, seed=0)
    assert not res.ok and res.attempts_used == 2
    assert "no exact solution" in res.message
    assert res.path.shape == (0, 2)


def test_validity_checks_are_counted_exactly():
    calls = []

    def counting(q):
        assert isinstance(q, np.ndarray) and q.shape == (6,) and q.dtype == float
        calls.append(1)
        return valid6(q)

    res = plan_joint_path(START6, GOAL6, LO6, HI6, counting, PlannerOptions(), seed=2)
    assert res.ok
    assert res.validity_checks == len(calls)


def test_exception_in_checker_propagates():
    class Boom(RuntimeError):
        pass

    n = [0]

    def exploding(q):
        n[0] += 1
        if n[0] > 50:
            raise Boom("collision checker failed")
        return valid2(q)

    with pytest.raises(Boom):
        plan_joint_path(START2, GOAL2, LO2, HI2, exploding, PlannerOptions(), seed=0)
    # the module still works afterwards
    assert plan_joint_path(START2, GOAL2, LO2, HI2, valid2, PlannerOptions(), seed=0).ok


def test_planner_params():
    res = plan_joint_path(START2, GOAL2, LO2, HI2, valid2,
                          PlannerOptions(planner="RRTConnect", planner_params={"range": 0.1}), seed=0)
    assert res.ok
    with pytest.raises(ValueError, match="no parameter 'nonsense'"):
        plan_joint_path(START2, GOAL2, LO2, HI2, valid2,
                        PlannerOptions(planner_params={"nonsense": 1}), seed=0)
