"""VacuumGrasp: Cartesian approach to the grasp point, contact, attach, Cartesian lift, then the paper's twist."""

from __future__ import annotations

import math

import numpy as np
import py_trees
from py_trees.ports import PortInformation

from bt_disasm.planning.errors import MotionError
from bt_disasm.sim.kinematics import pose_matrix
from bt_disasm.worldmodel import TrackState, footprint_overlap

from .base import ROBOT_PORT, TARGET_IN, DisasmBehaviour

HOVER_M = 0.002  # stop this far above the perceived surface: the cup seals without pressing


class VacuumGrasp(DisasmBehaviour):
    INPUT_PORTS = {
        "robot": ROBOT_PORT,
        "target": TARGET_IN,
        "twist_deg": PortInformation(data_type=float, required=False, default_value=30.0, description="twist about the tool axis after the lift"),
    }
    OUTPUT_PORTS = {}

    def initialise(self) -> None:
        self._phase = "descend"
        self._segment = None
        self._error = None
        sv, robot = self.sv, self.robot
        self._track = sv.model.tracks.get(self.get_input("target"))
        if self._track is None:
            self._error = "unknown target"
            return
        # the target and what lies under it may be touched by the cup / held object on the vertical moves
        under = [t.id for t in sv.model.active() if t.id == self._track.id or footprint_overlap(t, self._track) > 0.2]
        sv.motion.sync()
        self._ignore = frozenset(sv.motion.scene.track_bodies[i] for i in under if i in sv.motion.scene.track_bodies)
        T = sv.motion.scene.arms[robot].kin.tool_pose(sv.motion.start_q(robot))
        goal = pose_matrix(self._track.grasp_point + np.array([0, 0, HOVER_M]), T[:3, :3])
        self._start(lambda: sv.motion.cartesian(robot, [goal], self._ignore, "approach"), "approach")

    def _start(self, make, label: str) -> None:
        try:
            self._segment = self.sv.motion.commit(self.robot, make(), label)
        except MotionError as e:
            self._error = str(e)

    def update(self) -> py_trees.common.Status:
        if self._error is not None:
            return self.fail(self._error)
        sv, robot = self.sv, self.robot
        if self._segment is not None and self.now < self._segment.end:
            return py_trees.common.Status.RUNNING
        if self._phase == "descend":
            gripper = sv.grippers[robot]
            touched = gripper.sense()
            if touched is None or not gripper.attach(touched):
                return self.fail("no contact at the suction cup")
            tr = self._track
            tr.object_name = touched
            sv.model.set_state(tr.id, TrackState.GRASPED, robot)
            rec = sv.current.get(robot)
            if rec is not None:
                rec.name, rec.t_grasp = touched, self.now
            q = sv.motion.start_q(robot)
            sv.motion.scene.attach(robot, tr, q)
            sv.motion.sync()
            kin = sv.motion.scene.arms[robot].kin
            T = kin.tool_pose(q)
            up = T.copy()
            up[2, 3] += sv.cell.lift_height_m
            twist = up.copy()
            a = math.radians(self.get_input("twist_deg"))
            Rz = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
            twist[:3, :3] = up[:3, :3] @ Rz
            ignore = frozenset(sv.motion.scene.track_bodies.values()) & self._ignore_under(tr)
            self._phase = "lift"
            self._start(lambda: sv.motion.cartesian(robot, [up, twist], ignore, "lift+twist"), "lift")
            return py_trees.common.Status.RUNNING if self._error is None else self.fail(self._error)
        return py_trees.common.Status.SUCCESS

    def _ignore_under(self, tr) -> frozenset[int]:
        scene = self.sv.motion.scene
        return frozenset(scene.track_bodies[t.id] for t in self.sv.model.active() if t.id in scene.track_bodies and footprint_overlap(t, tr) > 0.2)
