"""The seeded injector: decisions are reproducible per seed, each kind of fault has its own random stream (so a
run without faults draws nothing, and turning one kind on does not move the others), and every fault is logged
(no PyBullet)."""

import numpy as np

from bt_disasm.faults import FaultInjector, FaultSpec


def _grasps(inj: FaultInjector, n: int = 200) -> list[bool]:
    return [inj.grasp_fails("r", f"o{i}", float(i)) for i in range(n)]


def test_same_seed_same_faults_other_seed_other_faults():
    spec = FaultSpec(grasp=0.3)
    assert _grasps(FaultInjector(spec, 4)) == _grasps(FaultInjector(spec, 4))
    assert _grasps(FaultInjector(spec, 4)) != _grasps(FaultInjector(spec, 5))
    assert _grasps(FaultInjector(FaultSpec(grasp=0.3, seed=9), 4)) == _grasps(FaultInjector(FaultSpec(grasp=0.3), 9))


def test_the_rate_matches_the_probability_and_each_failure_is_logged():
    inj = FaultInjector(FaultSpec(grasp=0.1), 0)
    fails = _grasps(inj, 5000)
    assert 0.085 < sum(fails) / len(fails) < 0.115
    assert len(inj.injected) == sum(fails)
    first = inj.injected[0]
    assert first.kind == "grasp" and first.robot == "r" and first.object == f"o{fails.index(True)}" and first.outcome is None
    assert inj.summary()["grasp"] == {"injected": sum(fails), "recovered": 0}


def test_no_faults_draw_nothing():
    inj = FaultInjector(FaultSpec(), 0)
    assert not any(_grasps(inj)) and not any(inj.drops_detection() for _ in range(100))
    inj.grasped("r", "o", 0.0)
    assert inj.pending_slips == {} and inj.injected == [] and inj.due_down(1e9) == []


def test_streams_are_independent():
    alone = _grasps(FaultInjector(FaultSpec(grasp=0.3), 1))
    inj = FaultInjector(FaultSpec(grasp=0.3, detect=0.5, slip=0.5, noise_mm=2.0), 1)
    mixed = []
    for i in range(200):  # other kinds drawn in between do not move the grasp stream
        inj.drops_detection()
        inj.noise_xy_m()
        mixed.append(inj.grasp_fails("r", f"o{i}", float(i)))
        inj.grasped("r", f"o{i}", float(i))
    assert mixed == alone


def test_noise_is_horizontal_bounded_and_scaled():
    inj = FaultInjector(FaultSpec(noise_mm=2.0), 0)
    e = np.array([inj.noise_xy_m() for _ in range(4000)])
    assert e.shape == (4000, 2) and np.all(np.abs(e) <= 0.006 + 1e-12)
    assert 0.0018 < e.std() < 0.0022
    assert inj.noisy_detections == 4000


def test_a_slip_is_scheduled_on_a_grasp_and_logged_when_it_happens():
    inj = FaultInjector(FaultSpec(slip=1.0), 0)
    inj.grasped("ur10_1", "Leaf_1", 10.0)
    s = inj.pending_slips["ur10_1"]
    assert s.object == "Leaf_1" and 10.3 <= s.not_before <= 11.5
    f = inj.slipped("ur10_1", 11.0, "over the tray")
    assert f.kind == "slip" and f.object == "Leaf_1" and "ur10_1" not in inj.pending_slips
    assert inj.slipped("ur10_1", 12.0, "") is None


def test_robot_down_at_a_fixed_or_a_drawn_time_once():
    inj = FaultInjector(FaultSpec.parse("robot_down=a@5,robot_down=b@10-20"), 3)
    assert inj.down_at["a"] == 5.0 and 10.0 <= inj.down_at["b"] <= 20.0
    assert inj.down_at == FaultInjector(FaultSpec.parse("robot_down=a@5,robot_down=b@10-20"), 3).down_at
    assert inj.due_down(4.9) == [] and inj.due_down(5.0) == ["a"] and inj.due_down(6.0) == []
    assert inj.is_down("a") and not inj.is_down("b")
    assert inj.due_down(20.0) == ["b"] and inj.down == {"a": 5.0, "b": 20.0}
