"""Detections per camera frame: a reused frame is not detected again, and what a caller does to a detection does
not reach the next look."""

from types import SimpleNamespace

import numpy as np

from bt_disasm.perception.detection import Detection
from bt_disasm.perception.frames import FrameDetections


class _Counting:
    robot_bodies = {7}

    def __init__(self):
        self.calls = 0

    def detect(self, image):
        self.calls += 1
        return [Detection("plate", 0.9, image.robot, (0.0, 0.0), (0, 0, 1, 1), np.array([0.1, 0.0, 0.02]), (0.1, 0.0, 0.05, 0.04, 0.0), 0.02, 100, False)]


def test_a_reused_frame_gets_copies_of_its_first_detections():
    inner = _Counting()
    perc = FrameDetections(inner)
    a = SimpleNamespace(robot="r1", frame=3)
    first = perc.detect(a)
    first[0].grasp_point = first[0].grasp_point + 0.01  # fault injection adds pose noise to what it is given
    again = perc.detect(SimpleNamespace(robot="r1", frame=3))
    assert inner.calls == 1 and perc.reused == 1
    assert np.allclose(again[0].grasp_point, [0.1, 0.0, 0.02])
    again[0].footprint = (0.0,) * 5
    assert perc.detect(a)[0].footprint == (0.1, 0.0, 0.05, 0.04, 0.0)
    perc.detect(SimpleNamespace(robot="r2", frame=3))  # another camera's frame 3
    perc.detect(SimpleNamespace(robot="r1", frame=4))  # a new frame
    perc.detect(SimpleNamespace(robot="r1", frame=0))  # an unnumbered image (not from a camera): always detected
    perc.detect(SimpleNamespace(robot="r1", frame=0))
    assert inner.calls == 5
    assert perc.robot_bodies == {7}  # the rest of the interface passes through
