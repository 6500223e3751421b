"""VG10-like vacuum gripper: senses an object at the suction cup, attaches it with a fixed constraint.

Why a constraint (not teleporting the object): the held object stays a dynamic body, so what it touches on
the way is visible to the contact monitor, and on release it falls into the bin under physics.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from bt_disasm.sim._pybullet import p

from .kinematics import matrix_from_quat, quat_from_matrix
from .urdf import CUP_RADIUS
from .world import World

# a vented cup lets go: the released object is moved this far down first, clear of the cup's face. Why: it was
# carried at its pose against the face when it was sealed, a fraction of a millimetre into the cup's collision
# margin; Bullet then finds contacts on both sides of the face and the object hangs under the cup after release
# (a cable over its bin, 1 s, until the arm moved off and dragged it: a 1.1 mm graze counted as a collision on
# generated:5, seed 2, with faults). 3 mm is more than that margin and less than any drop's clearance over a bin
RELEASE_CLEAR_M = 0.003
SEAL_DISTANCE_M = 0.008  # the cup seals when an object surface is this close to the suction plane
# two surfaces this close in height under the face are level: the cup seals on the one nearer its centre, not on
# whatever edge its rim also covers (two screws 3 cm apart under a 44 mm cup: both heads are level with the face)
LEVEL_M = 0.001
# where the face feels (tool frame offsets, the face's plane; the tool points down): the centre and three rings,
# the last at the rim (an 18 mm screw head beside the target can reach 1-2 mm under the rim and nowhere else)
_FACE_POINTS = np.array([[0.0, 0.0, 0.0]] + [[f * CUP_RADIUS * np.cos(a), f * CUP_RADIUS * np.sin(a), 0.0]
                                             for f, n in ((0.45, 6), (0.9, 8), (0.98, 16)) for a in np.arange(n) * 2 * np.pi / n])


@dataclass
class ContactGuard:
    """A guarded approach: the arm stops at once when the cup's face comes within ``gap_m`` of a surface that
    lies higher than ``above_z`` (world z), as a real cell's move-until-contact does. Why: a surface felt well
    above the target's perceived top is an object perception missed (a screw on a cable); going on would push
    the cup into it and seal on the wrong object."""

    robot: str
    cup: "VacuumGripper"
    above_z: float
    gap_m: float
    # move until contact: the arm also stops when the face comes this close to any surface (0: not armed). Why: the
    # descent ends a hover over the *perceived* grasp point; where that lies lower than the face the cup meets (a
    # bus bar across upright cells, seen as one cell with the cells' height), the cup went on 1.5 mm into it
    touch_m: float = 0.0
    tripped: tuple[float, float] | None = None  # (time, height of the surface felt)
    touched: bool = False  # it tripped on contact at or below ``above_z`` (the target's face, met early)

    def check(self, world: World) -> None:
        felt = self.cup.face_surface(self.gap_m)
        if felt is None:
            return
        touched = felt <= self.above_z and world.link_pose(self.robot, "tool_link")[0][2] - felt <= self.touch_m
        if felt > self.above_z or touched:
            r = world.robots[self.robot]
            r.controller.truncate(world.time, r.q)
            self.tripped = (world.time, felt)
            self.touched = touched
            world.guards.pop(self.robot, None)


class VacuumGripper:
    def __init__(self, world: World, robot: str):
        self.world, self.robot = world, robot
        r = world.robots[robot]
        self._body = r.body
        self._cup = r.links["tool_body"]
        self.faults = None  # a bt_disasm.faults.FaultInjector, asked on every grasp (None: no faults)
        self.seal_failed = False  # the last attach felt the object but the vacuum did not seal (a fault)
        self.held_fast = False  # the last attach sealed on the object but it would not come up: something holds it down

    @property
    def held(self) -> str | None:
        a = self.world.attached.get(self.robot)
        return a[0] if a else None

    def payload_kg(self) -> float | None:
        """What the wrist feels hanging from the cup (kg; None with nothing held): a UR's payload estimate,
        here the held body's mass, without the estimate's error (``payload.ClassWeights`` allows for it)."""
        name = self.held
        if name is None:
            return None
        return float(p.getDynamicsInfo(self.world.objects[name].body, -1, physicsClientId=self.world.client)[0])

    def sense(self, max_gap: float = SEAL_DISTANCE_M) -> str | None:
        """The object whose surface is nearest the suction cup within ``max_gap`` (the contact sensor); of
        surfaces level with it (within ``LEVEL_M``), the one nearest the cup's axis."""
        w = self.world
        tool_pos, tool_q = w.link_pose(self.robot, "tool_link")
        axis = matrix_from_quat(tool_q)[:, 2]
        near: list[tuple[float, float, str]] = []  # (gap, distance from the cup's axis, name)
        for name, o in w.objects.items():
            if o.removed:
                continue
            pts = p.getClosestPoints(self._body, o.body, max_gap, linkIndexA=self._cup, physicsClientId=w.client)
            if pts:
                pt = min(pts, key=lambda q: q[8])
                v = np.asarray(pt[6]) - tool_pos
                near.append((pt[8], float(np.linalg.norm(v - (v @ axis) * axis)), name))
        if not near:
            return None
        gap = min(n[0] for n in near)
        return min((n for n in near if n[0] <= gap + LEVEL_M), key=lambda n: (n[1], n[0]))[2]

    def face_surface(self, max_gap: float) -> float | None:
        """Height of the highest object surface straight under the cup's face within ``max_gap`` (None: nothing
        there), felt along rays through the face (one batch per call: this runs at every physics step of a
        guarded approach). What stands beside the cup does not count (the cup points down in a pick)."""
        w = self.world
        tool_pos, _ = w.link_pose(self.robot, "tool_link")
        starts = np.asarray(tool_pos, dtype=float) + _FACE_POINTS - np.array([0.0, 0.0, 5e-4])  # not on the cup itself
        ends = starts - np.array([0.0, 0.0, max_gap])
        best = None
        for hit in p.rayTestBatch(starts.tolist(), ends.tolist(), physicsClientId=w.client):
            name = w.body_to_object.get(hit[0])
            if name is not None and not w.objects[name].removed:
                z = hit[3][2]
                best = z if best is None else max(best, z)
        return best

    def guard(self, above_z: float, gap_m: float, touch_m: float = 0.0) -> ContactGuard:
        """Arm a guarded approach (see ContactGuard); it disarms itself when it trips."""
        g = ContactGuard(self.robot, self, above_z, gap_m, touch_m)
        self.world.guards[self.robot] = g
        return g

    def unguard(self) -> None:
        self.world.guards.pop(self.robot, None)

    def attach(self, name: str) -> bool:
        """Attach ``name`` if the cup senses it. The object's current pose relative to the tool is kept."""
        w = self.world
        self.seal_failed = self.held_fast = False
        if self.held is not None or self.sense() != name:
            return False
        if w.is_fastened(name):  # a screw still in it, or something on it: the lift would tear at it
            self.held_fast = True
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
        w.unfastened.add(name)
        if self.faults is not None:
            self.faults.grasped(self.robot, name, w.time)
        return True

    def release(self, clear_m: float = 0.0) -> str | None:
        """Let go of what is held (its name, None if nothing was). ``clear_m``: move it that far straight down
        first, out of contact with the cup (see RELEASE_CLEAR_M), with no velocity, so it falls under gravity."""
        w = self.world
        a = w.attached.pop(self.robot, None)
        w.carry_rel.pop(self.robot, None)
        if a is None:
            return None
        p.removeConstraint(a[1], physicsClientId=w.client)
        if clear_m > 0.0:
            body = w.objects[a[0]].body
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=w.client)
            p.resetBasePositionAndOrientation(body, [pos[0], pos[1], pos[2] - clear_m], orn, physicsClientId=w.client)
            p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=w.client)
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
