"""Perceive: render this robot's camera, detect objects, fuse them into the shared world model."""

from __future__ import annotations

import py_trees

from bt_disasm.perception.view import ImageView

from .base import ROBOT_PORT, DisasmBehaviour

MISSED_BELOW_M = 0.005  # a surface this far below a track's top means it is gone (a leaf cell is 9.5 mm thick)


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

        view = ImageView(image, sv.perception.robot_bodies)

        def missed(track) -> bool:
            # the camera looks where the track is and sees a surface well below its top: it is gone
            if track.occluded:  # only ever seen half hidden, and not found again with a clear view: a phantom
                return view.pixel(track.grasp_point) is not None
            return view.sees_below(track.grasp_point, MISSED_BELOW_M)

        def seen_empty(point) -> bool:
            return view.sees_below(point, MISSED_BELOW_M)

        touched = self.objects.update(detections, sv.world.time, tools, missed, passing=not sv.motion.at_home(robot), sees=view.sees,
                                      seen_empty=seen_empty)
        self.objects_written()
        sv.last_frames[robot] = (image, detections)
        sv.last_views[robot] = view
        self.feedback_message = f"{len(detections)} detections, {len(touched)} tracks updated"
        return py_trees.common.Status.SUCCESS
