"""ImageView: where a camera image shows a world point, and whether it is in sight (not out of view, not behind
an arm, not under something nearer the camera)."""

from types import SimpleNamespace

import numpy as np

from bt_disasm.perception.view import ImageView


def _looking_down(depth: np.ndarray, seg: np.ndarray) -> SimpleNamespace:
    # a camera 1 m over the origin looking straight down: optical z is world -z, optical y is world -y
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[2, 3] = 1.0
    h, w = depth.shape
    K = np.array([[100.0, 0, w / 2], [0, 100.0, h / 2], [0, 0, 1]])
    return SimpleNamespace(depth_m=depth, seg_body=seg, K=K, T_world_cam=T)


def test_a_point_is_seen_unless_out_of_view_behind_an_arm_or_under_something_nearer():
    depth = np.full((40, 60), 1.0, dtype=np.float32)  # the floor, z = 0
    seg = np.full((40, 60), 3, dtype=np.int32)
    view = ImageView(_looking_down(depth, seg), robot_bodies={7})
    floor = np.array([0.0, 0.0, 0.0])
    assert view.pixel(floor) == (30, 20, 1.0) and view.sees(floor)
    assert not view.sees(np.array([2.0, 0.0, 0.0]))  # out of view
    assert view.sees(np.array([0.0, 0.0, 0.005]))  # just above the surface the camera sees: in sight
    depth[20, 30] = 0.8  # something 20 cm above the floor there (a carried cell over the place it came from)
    assert not view.sees(floor)
    seg[10, 40] = 7  # an arm there
    assert view.pixel(np.array([0.1, 0.1, 0.0])) is None and not view.sees(np.array([0.1, 0.1, 0.0]))
