"""detection_from_mask: a top face gives a detection; the top edges of two side faces seen round a corner (an
object under another, its own top hidden) do not, although their bounding rectangle is as large as a face."""

import numpy as np

from bt_disasm.perception.detection import detection_from_mask, median, percentile


def _camera():
    K = np.array([[200.0, 0, 40], [0, 200.0, 30], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # looking straight down from 1 m: a pixel is 5 mm at the face
    T[2, 3] = 1.0
    return K, T


def test_a_top_face_is_detected_and_one_with_a_corner_hidden_too():
    K, T = _camera()
    depth = np.full((60, 80), 0.95, np.float32)
    mask = np.zeros((60, 80), bool)
    mask[20:40, 20:50] = True
    det = detection_from_mask(mask, depth, K, T, "leaf_cell", 1.0, "r")
    assert det is not None and abs(det.top_z - 0.05) < 1e-3
    assert abs(max(det.footprint[2:4]) - 0.145) < 0.01
    mask[20:30, 35:50] = False  # an arm hides a quarter of it: still a face to grip
    assert detection_from_mask(mask, depth, K, T, "leaf_cell", 1.0, "r") is not None


def test_two_side_edges_round_a_corner_are_no_top_face():
    K, T = _camera()
    depth = np.full((60, 80), 0.95, np.float32)
    mask = np.zeros((60, 80), bool)
    mask[39:41, 20:50] = True  # the top edge of one side face, 15 cm long ...
    mask[20:41, 48:50] = True  # ... and of the other, 10 cm: an L
    assert detection_from_mask(mask, depth, K, T, "leaf_cell", 1.0, "r") is None


def test_the_fast_percentile_and_median_are_numpys_to_the_last_bit():
    rng = np.random.default_rng(0)
    for i in range(2000):
        n = int(rng.integers(1, 300))
        v = rng.normal(0.05, 0.01, n) if i % 2 else np.round(rng.normal(0.05, 0.01, n), 3)  # ties too
        col = np.column_stack([v, v])[:, 1]  # a strided column, as the detection passes it
        for q in (0.0, 1.0, 37.3, 50.0, 98.0, 100.0):
            assert percentile(col, q) == float(np.percentile(col, q))
        assert median(col) == float(np.median(col))
    with_nan = np.array([0.1, np.nan, 0.2])
    assert np.isnan(percentile(with_nan, 98.0)) and np.isnan(median(with_nan))
