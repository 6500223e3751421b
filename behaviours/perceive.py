"""Perceive: render this robot's camera, detect objects, fuse them into the shared world model."""

from __future__ import annotations

import numpy as np
import py_trees

from .base import ROBOT_PORT, DisasmBehaviour

MISSED_BELOW_M = 0.005  # a surface this far below a track's top means it is gone (a leaf cell is 9.5 mm thick)
HIDDEN_IN_FRONT_M = 0.01  # a surface this much nearer the camera than a point hides it


class Perceive(DisasmBehaviour):
    """Render this robot's camera, detect objects (oracle or learned) and fuse them into ``/objects``."""

    INPUT_PORTS = {"robot": ROBOT_PORT}
    OUTPUT_PORTS = {}
    OBJECTS_ACCESS = "write"

    def update(self) -> py_trees.common.Status:
        sv = self.sv
        robot = self.robot
        image = sv.cameras[robot].capture()
        detections = sv.perception.detect(image)
        tools = [sv.world.link_pose(r, "tool_link")[0] for r in sv.world.robots]

        T_cw = np.linalg.inv(image.T_world_cam)
        h, w = image.depth_m.shape

        def pixel(point: np.ndarray) -> tuple[int, int, float] | None:
            """Where the camera sees ``point`` (u, v, its z-depth), None if out of view or behind an arm."""
            pc = T_cw[:3, :3] @ point + T_cw[:3, 3]
            if pc[2] <= 0.05:
                return None
            u = int(image.K[0, 0] * pc[0] / pc[2] + image.K[0, 2])
            v = int(image.K[1, 1] * pc[1] / pc[2] + image.K[1, 2])
            if not (0 <= u < w and 0 <= v < h) or image.seg_body[v, u] in sv.perception.robot_bodies:
                return None
            return u, v, float(pc[2])

        def missed(track) -> bool:
            # the camera looks where the track is and sees a surface well below its top: it is gone
            px = pixel(track.grasp_point)
            if px is None:
                return False
            if track.occluded:
                return True  # only ever seen half hidden, and not found again with a clear view: a phantom
            u, v, z = px
            return bool(image.depth_m[v, u] > z + MISSED_BELOW_M)

        def sees(point: np.ndarray) -> bool:
            # nothing nearer the camera than the point hides it (a carried object over the place it came from)
            px = pixel(point)
            return px is not None and bool(image.depth_m[px[1], px[0]] > px[2] - HIDDEN_IN_FRONT_M)

        touched = self.objects.update(detections, sv.world.time, tools, missed, passing=not sv.motion.at_home(robot), sees=sees)
        self.objects_written()
        sv.last_frames[robot] = (image, detections)
        self.feedback_message = f"{len(detections)} detections, {len(touched)} tracks updated"
        return py_trees.common.Status.SUCCESS
