"""VG10-like vacuum gripper: senses an object at the suction cup, attaches it with a fixed constraint.

Why a constraint (not teleporting the object): the held object stays a dynamic body, so what it touches on
the way is visible to the contact monitor, and on release it falls into the bin under physics.
"""

from __future__ import annotations

import numpy as np
from bt_disasm.sim._pybullet import p

from .kinematics import matrix_from_quat, quat_from_matrix
from .world import World

SEAL_DISTANCE_M = 0.008  # the cup seals when an object surface is this close to the suction plane


class VacuumGripper:
    def __init__(self, world: World, robot: str):
        self.world, self.robot = world, robot
        r = world.robots[robot]
        self._body = r.body
        self._cup = r.links["tool_body"]
        self.faults = None  # a bt_disasm.faults.FaultInjector, asked on every grasp (None: no faults)
        self.seal_failed = False  # the last attach felt the object but the vacuum did not seal (a fault)

    @property
    def held(self) -> str | None:
        a = self.world.attached.get(self.robot)
        return a[0] if a else None

    def sense(self, max_gap: float = SEAL_DISTANCE_M) -> str | None:
        """The object whose surface is nearest the suction cup within ``max_gap`` (the contact sensor)."""
        w = self.world
        best, best_d = None, max_gap
        for name, o in w.objects.items():
            if o.removed:
                continue
            pts = p.getClosestPoints(self._body, o.body, max_gap, linkIndexA=self._cup, physicsClientId=w.client)
            for pt in pts:
                if pt[8] <= best_d:
                    best, best_d = name, pt[8]
        return best

    def attach(self, name: str) -> bool:
        """Attach ``name`` if the cup senses it. The object's current pose relative to the tool is kept."""
        w = self.world
        self.seal_failed = False
        if self.held is not None or self.sense() != name or w.is_fastened(name):
            return False
        if self.faults is not None and self.faults.grasp_fails(self.robot, name, w.time):
            self.seal_failed = True
            return False
        w.wake(name)
        tool_pos, tool_q = w.link_pose(self.robot, "tool_link")
        obj_pos, obj_q = w.object_pose(name)
        Rt = matrix_from_quat(tool_q)
        rel_pos = Rt.T @ (obj_pos - tool_pos)
        rel_R = Rt.T @ matrix_from_quat(obj_q)
        cid = p.createConstraint(
            self._body,
            w.robots[self.robot].links["tool_link"],
            w.objects[name].body,
            -1,
            p.JOINT_FIXED,
            [0, 0, 0],
            parentFramePosition=rel_pos.tolist(),
            childFramePosition=[0, 0, 0],
            parentFrameOrientation=quat_from_matrix(rel_R).tolist(),
            physicsClientId=w.client,
        )
        p.changeConstraint(cid, maxForce=2000, physicsClientId=w.client)
        w.attached[self.robot] = (name, cid)
        w.carry_rel[self.robot] = (rel_pos, rel_R)
        if self.faults is not None:
            self.faults.grasped(self.robot, name, w.time)
        return True

    def release(self) -> str | None:
        w = self.world
        a = w.attached.pop(self.robot, None)
        w.carry_rel.pop(self.robot, None)
        if a is None:
            return None
        p.removeConstraint(a[1], physicsClientId=w.client)
        return a[0]

    def held_relative_pose(self) -> tuple[np.ndarray, np.ndarray] | None:
        """Pose of the held object in the tool frame (for the planning scene)."""
        if self.held is None:
            return None
        w = self.world
        tool_pos, tool_q = w.link_pose(self.robot, "tool_link")
        obj_pos, obj_q = w.object_pose(self.held)
        Rt = matrix_from_quat(tool_q)
        return Rt.T @ (obj_pos - tool_pos), Rt.T @ matrix_from_quat(obj_q)
