"""The camera reuses a frame only when a rendering would give the same pixels: it has not moved, and nothing
that moved since can show in its view."""

import numpy as np
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.sim._pybullet import p
from bt_disasm.sim.camera import RGBDCamera
from bt_disasm.sim.world import World


@pytest.fixture()
def world():
    w = World(load_cell("ur10_x2"), load_pack("nissan_env200"))
    yield w
    w.close()


def _same(a, b) -> bool:
    return all(np.array_equal(getattr(a, f), getattr(b, f)) for f in ("rgb", "depth_m", "seg_body", "seg_link"))


def test_a_frame_is_reused_only_while_nothing_in_view_moves(world):
    cam = RGBDCamera(world, "ur10_1", world.cell.camera, reuse_frames=True, verify_reuse=True)
    first = cam.capture()
    again = cam.capture()
    assert (cam.frames, cam.reused) == (1, 1) and again.frame == first.frame and _same(first, again)
    # an object the camera sees moves a centimetre: rendered again, and the pixels differ
    seen = next(o for o in world.objects.values() if int(o.body) in set(np.unique(first.seg_body).tolist()))
    pos, orn = p.getBasePositionAndOrientation(seen.body, physicsClientId=world.client)
    p.resetBasePositionAndOrientation(seen.body, [pos[0] + 0.01, pos[1], pos[2]], orn, physicsClientId=world.client)
    moved = cam.capture()
    assert cam.frames == 2 and moved.frame != first.frame and not _same(first, moved)
    # the other robot turns its wrist, out of view: reused (verify_reuse rendered it: the same pixels)
    other = world.robots["ur10_2"]
    assert other.body not in set(np.unique(moved.seg_body).tolist())
    world._set_q(other, other.q + np.array([0, 0, 0, 0, 0, 0.5]))
    assert cam.capture().frame == moved.frame and cam.reused == 2
    # the camera itself moves: rendered
    world._set_q(world.robots["ur10_1"], world.robots["ur10_1"].q + np.array([0.05, 0, 0, 0, 0, 0]))
    assert cam.capture().frame != moved.frame


def test_without_reuse_every_capture_renders(world):
    cam = RGBDCamera(world, "ur10_1", world.cell.camera)
    a, b = cam.capture(), cam.capture()
    assert (cam.frames, cam.reused) == (2, 0) and a.frame != b.frame and _same(a, b)


def test_the_view_test_finds_what_the_image_shows(world):
    # every body in the image is in view by the bounding-box test (the test may say "in view" of more, never less)
    cam = RGBDCamera(world, "ur10_1", world.cell.camera, reuse_frames=True)
    img = cam.capture()
    T = cam.pose()
    for body in set(np.unique(img.seg_body).tolist()) - {-1}:
        links = range(-1, p.getNumJoints(body, physicsClientId=world.client))
        assert cam._in_view(T, [cam._aabb((body, li)) for li in links]), body
    assert not cam._in_view(T, [((5.0, 5.0, 5.0), (5.1, 5.1, 5.1))])  # far away, outside the view
