"""The planning scene's pruned distance queries give what PyBullet's body-to-body queries give.

Why: ``_near`` and ``min_robot_distance`` ask only the link pairs whose AABBs (grown by the distance) overlap,
and skip the exact query when the bodies' AABB unions are apart; results must not change by it."""

import numpy as np
import pybullet as p
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.planning.scene import PlanningScene
from bt_disasm.sim.world import fixture_boxes


@pytest.fixture(scope="module")
def scene():
    cell = load_cell("ur10_x2")
    s = PlanningScene(fixture_boxes(cell, load_pack("nissan_env200")), [(r.name, r.base_xyz, r.base_yaw, r.home_q) for r in cell.robots], floor_z=0.01)
    yield s
    s.close()


def _reference_min(scene, qs, margin):
    for n, q in qs.items():
        scene.set_q(n, q)
    best = margin
    a, b = qs
    for x in scene._bodies(a):
        for y in scene._bodies(b):
            for pt in p.getClosestPoints(x, y, best, physicsClientId=scene.client):
                best = min(best, pt[8])
    return best


def test_pruned_queries_match_body_queries(scene):
    rng = np.random.default_rng(7)
    a, b = scene.arms
    arm_a, arm_b = scene.arms[a], scene.arms[b]
    box = p.createMultiBody(0, p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.05, 0.05, 0.05], physicsClientId=scene.client),
                            -1, [0.0, 0.0, 0.3], physicsClientId=scene.client)  # a one-link body too
    near_seen = dist_seen = 0
    try:
        for _ in range(300):
            qa = rng.uniform(arm_a.lower, arm_a.upper) * 0.5
            qb = rng.uniform(arm_b.lower, arm_b.upper) * 0.5
            for margin in (0.02, 0.1, 0.3):
                got = scene.min_robot_distance({a: qa, b: qb}, margin)
                assert got == _reference_min(scene, {a: qa, b: qb}, margin)
                dist_seen += got < margin
                for x, y in ((arm_a.body, arm_b.body), (arm_a.body, box), (box, arm_b.body)):
                    ref = bool(p.getClosestPoints(x, y, margin, physicsClientId=scene.client))
                    assert scene._near(x, y, margin) == ref
                    near_seen += ref
    finally:
        p.removeBody(box, physicsClientId=scene.client)
        scene._bump()
    assert near_seen > 20 and dist_seen > 20  # the samples reach the cases where the exact query decides


def test_the_shadow_of_a_lifted_object_is_an_obstacle_until_it_ends(scene):
    from bt_disasm.perception.detection import Detection
    from bt_disasm.worldmodel import TrackState, WorldModel

    m = WorldModel((-0.4, -0.3, 0.0), (0.4, 0.3, 0.2))
    d = Detection("leaf_cell", 0.9, "r", (0.0, 0.0), (0, 0, 1, 1), np.array([0.0, 0.0, 0.08]), (0.0, 0.0, 0.1, 0.13, 0.0), 0.08, 200, False)
    (t,) = m.update([d], 1.0, tools=[])
    scene.sync_tracks(m)
    assert set(scene.track_bodies) == {t.id}
    m.set_state(t.id, TrackState.GRASPED, "ur10_1")
    scene.sync_tracks(m)
    assert set(scene.track_bodies) == {-t.id}  # the object is gone from the scene, its shadow stands in for it
    lo, hi = p.getAABB(scene.track_bodies[-t.id], physicsClientId=scene.client)
    assert lo[2] < 0.011 and 0.07 < hi[2] < 0.08
    m.update([], 2.0, tools=[], sees=lambda point: True)
    scene.sync_tracks(m)
    assert not scene.track_bodies
