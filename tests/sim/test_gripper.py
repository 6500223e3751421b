"""Vacuum gripper: no attach without contact; attach carries the object; release lets it fall."""

import numpy as np
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.sim.gripper import VacuumGripper
from bt_disasm.sim.kinematics import pose_matrix, tool_down_rotation
from bt_disasm.sim.world import World


class _Hold:
    """A trajectory stand-in that holds one configuration (the controller only needs these members)."""

    def __init__(self, q):
        self.positions = np.array([q, q])
        self.duration = 1e-3

    def sample(self, t):
        return self.positions[0]

    def sample_many(self, ts):
        return np.repeat(self.positions[:1], len(ts), axis=0)


@pytest.fixture()
def world():
    w = World(load_cell("ur10_x2"), load_pack("nissan_env200"))
    yield w
    w.close()


def _move_tool(w, robot, xyz):
    r = w.robots[robot]
    T = pose_matrix(xyz, tool_down_rotation(0.0))
    sols = r.kin.ik_tool_candidates(T, r.q, np.full(6, -2 * np.pi), np.full(6, 2 * np.pi))
    r.controller.truncate(w.time, sols[0])
    w.step(1 / 30)


def test_attach_needs_contact_then_carries_and_releases(world):
    w = world
    g = VacuumGripper(w, "ur10_1")
    top = w.object_pose("Battery_Top")[0]
    _move_tool(w, "ur10_1", top + [0, 0, 0.05])
    assert g.sense() is None
    assert not g.attach("Battery_Top")
    _move_tool(w, "ur10_1", top + [0, 0, 0.005 + 0.002])
    assert g.sense() == "Battery_Top"
    assert g.attach("Battery_Top")
    assert g.held == "Battery_Top"
    # lift 15 cm: the cover comes along
    for k in range(1, 16):
        _move_tool(w, "ur10_1", top + [0, 0, 0.007 + 0.01 * k])
    for _ in range(10):
        w.step(1 / 30)
    lifted = w.object_pose("Battery_Top")[0]
    assert lifted[2] > top[2] + 0.13
    assert g.release() == "Battery_Top"
    assert g.held is None
    for _ in range(60):
        w.step(1 / 30)
    assert w.object_pose("Battery_Top")[0][2] < lifted[2] - 0.05  # it fell back onto the tray


def test_an_object_resting_on_an_arm_is_not_frozen_in_place(world):
    """Objects that come to rest are frozen (made static) to keep the physics cheap, but not one that rests
    on an arm: a cable left on the cup at release used to freeze in mid-air once the arm had moved on."""
    import pybullet as p

    w = world
    r = w.robots["ur10_1"]
    lo, hi = p.getAABB(r.body, -1, physicsClientId=w.client)  # the base
    on_arm = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] + 0.01]
    on_table = [on_arm[0], on_arm[1] - 0.25, 0.02]  # beside the base, clear of the tray and the bins
    for name, xyz in (("Screw_1", on_arm), ("Screw_2", on_table)):
        w.wake(name)
        body = w.objects[name].body
        p.resetBasePositionAndOrientation(body, xyz, [0, 0, 0, 1], physicsClientId=w.client)
    for _ in range(90):  # 3 s
        w.step(1 / 30)
    assert w.objects["Screw_2"].dynamic is False  # at rest on the table: frozen
    assert w.objects["Screw_1"].dynamic is True
    assert w.object_pose("Screw_1")[0][2] > hi[2] - 0.01  # it rests on the base, not sunk through it


class _Line:
    """A straight joint-space move from ``qa`` to ``qb`` in ``duration`` seconds (the controller's members)."""

    def __init__(self, qa, qb, duration):
        self.positions = np.array([qa, qb])
        self.duration = duration

    def sample(self, t):
        f = min(max(t / self.duration, 0.0), 1.0)
        return (1 - f) * self.positions[0] + f * self.positions[1]

    def sample_many(self, ts):
        return np.array([self.sample(t) for t in ts])


def _without_cover(w):
    import pybullet as p

    w.wake("Battery_Top")
    p.resetBasePositionAndOrientation(w.objects["Battery_Top"].body, [0, 0, -2], [0, 0, 0, 1], physicsClientId=w.client)
    w.objects["Battery_Top"].removed = True


def _top(w, name: str) -> tuple[np.ndarray, float]:
    """An object's position and the height of its top."""
    pos = w.object_pose(name)[0]
    return pos, pos[2] + w.objects[name].spec.half_height


def test_a_guarded_approach_stops_above_an_unseen_object_before_touching_it(world):
    """The cup comes down on a cable that perception thinks is bare, with a screw on it: the guard, armed for
    surfaces above the cable's top, stops the arm with the face over the screw, and nothing touches."""
    import pybullet as p

    w = world
    _without_cover(w)
    r = w.robots["ur10_1"]
    g = VacuumGripper(w, "ur10_1")
    _, cable_top = _top(w, "Cable_1")
    screw, screw_top = _top(w, "Screw_1")
    above = np.array([screw[0], screw[1], cable_top + 0.002])
    _move_tool(w, "ur10_1", above + [0, 0, 0.06])
    T = pose_matrix(above, tool_down_rotation(0.0))
    q_down = r.kin.ik_tool_candidates(T, r.q, np.full(6, -2 * np.pi), np.full(6, 2 * np.pi))[0]
    seg = r.controller.commit(w.time, _Line(r.q.copy(), q_down, 1.0), "approach")
    guard = g.guard(above_z=cable_top + 0.006, gap_m=0.005)
    for _ in range(40):
        w.step(1 / 30)
    assert guard.tripped is not None and seg.aborted
    assert guard.tripped[1] == pytest.approx(screw_top, abs=1e-3)
    face_z = w.link_pose("ur10_1", "tool_link")[0][2]
    assert screw_top < face_z <= screw_top + 0.005 + 0.002  # stopped within the gap, one physics step late at most
    assert not p.getContactPoints(r.body, w.objects["Screw_1"].body, physicsClientId=w.client)
    assert "ur10_1" not in w.guards  # it disarmed itself


def test_a_guard_lets_the_cup_come_down_on_the_surface_it_expects(world):
    w = world
    _without_cover(w)
    r = w.robots["ur10_1"]
    g = VacuumGripper(w, "ur10_1")
    screw, screw_top = _top(w, "Screw_1")
    above = np.array([screw[0], screw[1], screw_top + 0.002])
    _move_tool(w, "ur10_1", above + [0, 0, 0.06])
    q_down = r.kin.ik_tool_candidates(pose_matrix(above, tool_down_rotation(0.0)), r.q, np.full(6, -2 * np.pi), np.full(6, 2 * np.pi))[0]
    seg = r.controller.commit(w.time, _Line(r.q.copy(), q_down, 1.0), "approach")
    guard = g.guard(above_z=screw_top + 0.006, gap_m=0.005)
    for _ in range(40):
        w.step(1 / 30)
    assert guard.tripped is None and not seg.aborted
    assert g.sense() == "Screw_1"


def test_a_guard_with_touch_stops_the_cup_on_a_face_higher_than_the_descent_aims(world):
    """Move until contact: a descent aimed 3 mm into a cable (perception put its face that much low) stops with
    the face within ``touch_m`` of the cable, short of going into it, and says it touched (not an unseen object:
    the cable is below ``above_z``)."""
    import pybullet as p

    w = world
    _without_cover(w)
    r = w.robots["ur10_1"]
    g = VacuumGripper(w, "ur10_1")
    cable, cable_top = _top(w, "Cable_1")  # its screws are 7 cm either side of its centre
    aim = np.array([cable[0], cable[1], cable_top - 0.001])
    _move_tool(w, "ur10_1", aim + [0, 0, 0.06])
    q0 = r.q.copy()
    q_down = r.kin.ik_tool_candidates(pose_matrix(aim, tool_down_rotation(0.0)), r.q, np.full(6, -2 * np.pi), np.full(6, 2 * np.pi))[0]
    seg = r.controller.commit(w.time, _Line(q0, q_down, 1.0), "approach")
    guard = g.guard(above_z=cable_top - 0.003 + 0.006, gap_m=0.005, touch_m=0.001)
    for _ in range(40):
        w.step(1 / 30)
    assert guard.tripped is not None and guard.touched and seg.aborted
    face_z = w.link_pose("ur10_1", "tool_link")[0][2]
    assert cable_top - 0.0005 < face_z <= cable_top + 0.001 + 1e-4
    assert g.sense() == "Cable_1"
    assert not p.getContactPoints(r.body, w.objects["Cable_1"].body, physicsClientId=w.client)


def test_a_cup_on_an_object_still_screwed_down_says_it_is_held_fast(world):
    """The cup seals on a cable whose screws are in: attach refuses it and says why (``held_fast``), so the grasp
    does not take it for a phantom; once the screws are out, the same cable comes up."""
    w = world
    _without_cover(w)
    g = VacuumGripper(w, "ur10_1")
    pos, top = _top(w, "Cable_1")
    _move_tool(w, "ur10_1", np.array([pos[0], pos[1], top + 0.002]))
    assert w.is_fastened("Cable_1") and g.sense() == "Cable_1"
    assert not g.attach("Cable_1") and g.held_fast and g.held is None
    for holder in [o.spec.name for o in w.objects.values() if "Cable_1" in o.spec.holds]:
        w.objects[holder].removed = True  # taken out
    _move_tool(w, "ur10_1", np.array([pos[0], pos[1], top + 0.002]))
    assert g.attach("Cable_1") and not g.held_fast


def test_a_release_with_clearance_starts_the_object_clear_of_the_cup_and_at_rest(world):
    """Drop releases with RELEASE_CLEAR_M: a carried object sits within the cup's contact margin, where Bullet
    can keep contacts on both sides of the face and hold it under the cup (a cable hung on a cup over its bin
    for 1 s, then the arm moving off grazed it). Moved clear first, nothing of the arm touches it as it falls."""
    import pybullet as p

    from bt_disasm.sim.gripper import RELEASE_CLEAR_M

    w = world
    _without_cover(w)
    r = w.robots["ur10_1"]
    g = VacuumGripper(w, "ur10_1")
    screw, top = _top(w, "Screw_1")
    _move_tool(w, "ur10_1", np.array([screw[0], screw[1], top + 0.002]))
    assert g.attach("Screw_1")
    for k in range(1, 11):
        _move_tool(w, "ur10_1", np.array([screw[0], screw[1], top + 0.002 + 0.01 * k]))
    body = w.objects["Screw_1"].body
    near = p.getClosestPoints(r.body, body, 0.003, linkIndexA=g._cup, physicsClientId=w.client)
    assert near and min(pt[8] for pt in near) < 0.003  # carried against the face
    before = w.object_pose("Screw_1")[0]
    assert g.release(clear_m=RELEASE_CLEAR_M) == "Screw_1" and g.held is None
    after = w.object_pose("Screw_1")[0]
    assert after[2] == pytest.approx(before[2] - RELEASE_CLEAR_M, abs=1e-6) and after[:2] == pytest.approx(before[:2])
    assert p.getBaseVelocity(body, physicsClientId=w.client) == ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    d = min(pt[8] for pt in p.getClosestPoints(r.body, body, 0.05, linkIndexA=g._cup, physicsClientId=w.client))
    assert d >= RELEASE_CLEAR_M - 1e-4  # out of the cup's margin
    w.step(1 / 30)
    assert not p.getContactPoints(r.body, body, physicsClientId=w.client)
    assert w.object_pose("Screw_1")[0][2] < after[2] - 0.001  # falling


def test_a_screw_taken_out_frees_its_cable_even_if_it_falls_back(world):
    """A robot that goes down with a screw on its cup drops it where nobody takes it again (outside the tray):
    the cable it held is free all the same, as a screw once out stays out."""
    w = world
    _without_cover(w)
    held = next(h for o in w.objects.values() for h in o.spec.holds)
    holders = [o.spec.name for o in w.objects.values() if held in o.spec.holds]
    g = VacuumGripper(w, "ur10_1")
    for i, holder in enumerate(holders):
        assert w.is_fastened(held)
        pos, top = _top(w, holder)
        _move_tool(w, "ur10_1", np.array([pos[0], pos[1], top + 0.002]))
        assert g.attach(holder)
        assert g.release() == holder and not w.objects[holder].removed  # it falls back where it was
    assert not w.is_fastened(held)


@pytest.fixture()
def close_screws():
    """generated:145 in the three-robot cell: three 18 mm screws 3 cm apart on one cable, under a 44 mm cup."""
    w = World(load_cell("ur10_x3"), load_pack("generated:145"))
    _without_cover(w)
    yield w
    w.close()


def test_the_cup_seals_on_the_screw_under_its_centre_not_on_the_one_under_its_rim(close_screws):
    """Over Screw_5, the rim of the cup also reaches over the edge of Screw_4 beside it, at the same height:
    the sensor used to take whichever of the two level surfaces came out a hair nearer (Screw_4 here), and the
    robot carried off the screw it had not aimed at, leaving its own target's track done."""
    import pybullet as p

    w = close_screws
    g = VacuumGripper(w, "ur10_3")
    s5, top5 = _top(w, "Screw_5")
    s4, _ = _top(w, "Screw_4")
    assert 0.028 < np.linalg.norm(s5[:2] - s4[:2]) < 0.032
    _move_tool(w, "ur10_3", np.array([s5[0], s5[1], top5 + 0.004]))
    # Screw_4 half a millimetre higher (within LEVEL_M: still level), so its edge is the nearest surface
    body4 = w.objects["Screw_4"].body
    p.resetBasePositionAndOrientation(body4, (s4 + [0, 0, 0.0005]).tolist(), p.getBasePositionAndOrientation(body4, physicsClientId=w.client)[1], physicsClientId=w.client)
    assert g.sense() == "Screw_5" and g.attach("Screw_5") and g.held == "Screw_5"


def test_the_face_feels_a_screw_head_under_its_rim(close_screws):
    """A cup over the middle of a cable whose middle screw is out: the screws either side reach 1-2 mm under
    the rim and nowhere nearer the centre. The face's rays must feel them there, or a guarded approach onto
    the cable comes down on their edges (2 collisions on generated:145 in ur10_x3)."""
    import pybullet as p

    w = close_screws
    g = VacuumGripper(w, "ur10_3")
    s4, _ = _top(w, "Screw_4")
    w.wake("Screw_4")
    p.resetBasePositionAndOrientation(w.objects["Screw_4"].body, [0, 0, -2], [0, 0, 0, 1], physicsClientId=w.client)
    w.objects["Screw_4"].removed = True
    _, cable_top = _top(w, "Cable_2")
    _, screw_top = _top(w, "Screw_5")
    _move_tool(w, "ur10_3", np.array([s4[0], s4[1], screw_top + 0.003]))
    assert g.face_surface(0.01) == pytest.approx(screw_top, abs=1e-3)
    assert screw_top > cable_top + 0.01
