"""The simulated cell: a PyBullet world with UR10 arms, a parametric pack, a tray and bins.

Why kinematic arms: industrial arms are position controlled; setting joint positions each physics step
from the committed trajectories keeps execution exact and deterministic. Objects at rest are frozen
(static) and become dynamic bodies while they are carried by a fixed constraint and while they fall into a
bin, then freeze again once settled: a resting pack costs nothing to simulate and cannot drift. Fasteners
(screws holding cables) keep an object from being picked until every holder is gone. Ground truth
(``object_pose``) is for metrics and the explicit oracle perception mode only.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from bt_disasm.sim._pybullet import p

from bt_disasm.config import CellConfig, ObjectSpec, PackConfig
from bt_disasm.resources import asset_path

from .controller import MotionController
from .kinematics import ArmKinematics, matrix_from_quat, quat_from_matrix, rot_z
from .urdf import JOINT_NAMES

URDF = "urdf/ur10_vg10.urdf"
_JOINTS = list(range(6))
TABLE_COLOR = (0.55, 0.5, 0.45, 1.0)
FIXTURE_COLOR = (0.35, 0.38, 0.42, 1.0)
BIN_COLOR = (0.3, 0.6, 0.35, 1.0)


@dataclass(frozen=True)
class Box:
    """A static box (table, tray wall, bin wall) in world coordinates; kept so the planner and the
    recorder can rebuild the same fixtures without PyBullet."""

    name: str
    center: tuple[float, float, float]
    size: tuple[float, float, float]
    color: tuple[float, float, float, float] = FIXTURE_COLOR
    yaw: float = 0.0  # about the vertical (a turned pack's tray)

    @property
    def quaternion_xyzw(self) -> tuple[float, float, float, float]:
        return yaw_quaternion(self.yaw)


def yaw_quaternion(yaw: float) -> tuple[float, float, float, float]:
    """xyzw quaternion of a turn about the vertical."""
    return (0.0, 0.0, float(np.sin(yaw / 2)), float(np.cos(yaw / 2)))


def fixture_boxes(cell: CellConfig, pack: PackConfig) -> list[Box]:
    """Table, tray (floor + four walls) and bins (floor + four walls) as boxes."""
    boxes: list[Box] = []
    tx, ty, tz = cell.table_size
    boxes.append(Box("table", (0.0, 0.0, -tz / 2), (tx, ty, tz), TABLE_COLOR))
    sx, sy, sz = pack.tray.outer
    w, f = pack.tray.wall, pack.tray.floor
    tray = [Box("tray_floor", (0.0, 0.0, f / 2), (sx, sy, f))] + _walls("tray", (0.0, 0.0), (sx - 2 * w, sy - 2 * w), 0.0, sz, w, FIXTURE_COLOR)
    for b in tray:  # built in the pack frame, placed (and turned) with the pack
        boxes.append(Box(b.name, pack.to_world(*b.center), b.size, b.color, pack.yaw))
    for b in cell.bins:
        bx, by = b.center
        ix, iy, h = b.size
        boxes.append(Box(f"{b.name}_floor", (bx, by, 0.005), (ix + 0.02, iy + 0.02, 0.01), BIN_COLOR))
        boxes += _walls(b.name, (bx, by), (ix, iy), 0.0, h, 0.01, BIN_COLOR)
    return boxes


def _walls(name, center, inner, z0, height, w, color) -> list[Box]:
    cx, cy = center
    ix, iy = inner
    zc = z0 + height / 2
    return [
        Box(f"{name}_wall_xp", (cx + ix / 2 + w / 2, cy, zc), (w, iy + 2 * w, height), color),
        Box(f"{name}_wall_xn", (cx - ix / 2 - w / 2, cy, zc), (w, iy + 2 * w, height), color),
        Box(f"{name}_wall_yp", (cx, cy + iy / 2 + w / 2, zc), (ix, w, height), color),
        Box(f"{name}_wall_yn", (cx, cy - iy / 2 - w / 2, zc), (ix, w, height), color),
    ]


def create_static_boxes(client: int, boxes: list[Box]) -> int:
    """One static multi-link body holding all boxes (one body keeps collision queries cheap)."""
    col, vis, pos = [], [], []
    for b in boxes:
        half = [s / 2 for s in b.size]
        col.append(p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client))
        vis.append(p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=b.color, physicsClientId=client))
        pos.append(b.center)
    n = len(boxes)
    # links are placed in the base's frame: undo the base's own turn
    c0, s0 = np.cos(boxes[0].yaw), np.sin(boxes[0].yaw)
    rel = [np.subtract(x, pos[0]) for x in pos[1:]]
    return p.createMultiBody(
        baseMass=0,
        baseCollisionShapeIndex=col[0],
        baseVisualShapeIndex=vis[0],
        basePosition=pos[0],
        baseOrientation=list(boxes[0].quaternion_xyzw),
        linkMasses=[0] * (n - 1),
        linkCollisionShapeIndices=col[1:],
        linkVisualShapeIndices=vis[1:],
        linkPositions=[[c0 * d[0] + s0 * d[1], -s0 * d[0] + c0 * d[1], d[2]] for d in rel],
        linkOrientations=[list(yaw_quaternion(b.yaw - boxes[0].yaw)) for b in boxes[1:]],
        linkInertialFramePositions=[[0, 0, 0]] * (n - 1),
        linkInertialFrameOrientations=[[0, 0, 0, 1]] * (n - 1),
        linkParentIndices=[0] * (n - 1),
        linkJointTypes=[p.JOINT_FIXED] * (n - 1),
        linkJointAxis=[[0, 0, 1]] * (n - 1),
        physicsClientId=client,
    )


def create_object_body(client: int, spec: ObjectSpec, xyz, mass: float | None = None, yaw: float | None = None) -> int:
    if spec.shape == "box":
        half = [s / 2 for s in spec.size]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=spec.color, physicsClientId=client)
    else:
        r, h = spec.size
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=r, height=h, physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_CYLINDER, radius=r, length=h, rgbaColor=spec.color, physicsClientId=client)
    q = quat_from_matrix(rot_z(spec.yaw if yaw is None else yaw))
    return p.createMultiBody(
        baseMass=spec.mass if mass is None else mass,
        baseCollisionShapeIndex=col,
        baseVisualShapeIndex=vis,
        basePosition=list(xyz),
        baseOrientation=q.tolist(),
        physicsClientId=client,
    )


def load_arm(client: int, xyz, yaw: float, self_collision: bool = False) -> tuple[int, dict[str, int]]:
    """Load the UR10 URDF; returns the body and a link-name -> link-index map (base_link = -1)."""
    flags = p.URDF_USE_SELF_COLLISION if self_collision else 0
    body = p.loadURDF(
        str(asset_path(URDF)),
        basePosition=list(xyz),
        baseOrientation=quat_from_matrix(rot_z(yaw)).tolist(),
        useFixedBase=True,
        flags=flags,
        physicsClientId=client,
    )
    links = {"base_link": -1}
    for j in range(p.getNumJoints(body, physicsClientId=client)):
        info = p.getJointInfo(body, j, physicsClientId=client)
        links[info[12].decode()] = j
    for j, name in enumerate(JOINT_NAMES):
        assert p.getJointInfo(body, j, physicsClientId=client)[1].decode() == name
    return body, links


@dataclass
class SimRobot:
    """One arm in the simulated world."""

    name: str
    body: int
    links: dict[str, int]
    kin: ArmKinematics
    controller: MotionController
    home_q: np.ndarray
    q: np.ndarray = field(default_factory=lambda: np.zeros(6))

    @property
    def link_names(self) -> list[str]:
        return list(self.links)


@dataclass
class SimObject:
    spec: ObjectSpec
    body: int
    removed: bool = False
    dynamic: bool = False
    still_steps: int = 0  # consecutive physics steps at rest while dynamic and free
    speed: float = 0.0  # m/s at the end of the last physics step, while dynamic and free (sets the sub-steps)
    fallen: bool = False  # fell through the table (the simulator let it tunnel): out of the world, frozen


class World:
    """The PyBullet world of record. ``step`` advances sim time; robots follow their controllers."""

    def __init__(self, cell: CellConfig, pack: PackConfig, gui: bool = False):
        self.cell, self.pack = cell, pack
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        c = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setPhysicsEngineParameter(fixedTimeStep=1.0 / cell.physics_hz, numSolverIterations=50, physicsClientId=c)
        self.physics_dt = 1.0 / cell.physics_hz
        self.time = 0.0
        self.steps = 0
        self.fixtures = fixture_boxes(cell, pack)
        self.static_body = create_static_boxes(c, self.fixtures)
        self.robots: dict[str, SimRobot] = {}
        for rc in cell.robots:
            body, links = load_arm(c, rc.base_xyz, rc.base_yaw)
            for li in links.values():  # kinematic: position-controlled arms are not pushed by objects
                p.changeDynamics(body, li, mass=0.0, physicsClientId=c)
            home = np.asarray(rc.home_q, dtype=float)
            robot = SimRobot(rc.name, body, links, ArmKinematics.at(rc.base_xyz, rc.base_yaw), MotionController(home), home)
            self._set_q(robot, home)
            self.robots[rc.name] = robot
        self.objects: dict[str, SimObject] = {}
        self.n_dynamic = 0  # objects that are dynamic bodies now (held, falling, settling)
        for spec in pack.objects:
            body = create_object_body(c, spec, pack.world_xyz(spec), mass=0.0, yaw=pack.world_yaw(spec))
            p.changeDynamics(body, -1, lateralFriction=0.9, physicsClientId=c)
            self.objects[spec.name] = SimObject(spec, body)
        self.body_to_object = {o.body: n for n, o in self.objects.items()}
        self.body_to_robot = {r.body: n for n, r in self.robots.items()}
        # fasteners: an object held by others is fixed to the world until every holder is picked up
        self._holders: dict[str, list[str]] = {}
        for spec in pack.objects:
            for held in spec.holds:
                self._holders.setdefault(held, []).append(spec.name)
        self.attached: dict[str, tuple[str, int]] = {}  # robot -> (object, constraint)
        # fasteners picked up at least once: a screw taken out stays out, even if it falls again (a robot going
        # down with it on its cup drops it outside the tray, where nobody takes it; its cable is free)
        self.unfastened: set[str] = set()
        # robot -> held object's pose in the tool frame: carried objects follow the cup rigidly every physics
        # step (a constraint against a teleported kinematic arm lags and lets a big cover swing loose)
        self.carry_rel: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        # robot -> a guard checked at every physics step while armed (the gripper's guarded approach)
        self.guards: dict[str, object] = {}

    # ------------------------------------------------------------------ robots
    def _set_q(self, robot: SimRobot, q) -> None:
        p.resetJointStatesMultiDof(robot.body, _JOINTS, [[float(v)] for v in q], physicsClientId=self.client)
        robot.q = np.array(q, dtype=float)

    def link_poses(self, robot: str) -> tuple[np.ndarray, np.ndarray]:
        """World positions (L,3) and quaternions xyzw (L,4) of every link, in ``links`` order."""
        r = self.robots[robot]
        c = self.client
        pos = np.zeros((len(r.links), 3))
        quat = np.zeros((len(r.links), 4))
        bp, bq = p.getBasePositionAndOrientation(r.body, physicsClientId=c)
        pos[0], quat[0] = bp, bq
        states = p.getLinkStates(r.body, list(range(len(r.links) - 1)), computeForwardKinematics=True, physicsClientId=c)
        for i, s in enumerate(states, start=1):
            pos[i], quat[i] = s[4], s[5]
        return pos, quat

    def link_pose(self, robot: str, link: str) -> tuple[np.ndarray, np.ndarray]:
        r = self.robots[robot]
        s = p.getLinkState(r.body, r.links[link], computeForwardKinematics=True, physicsClientId=self.client)
        return np.array(s[4]), np.array(s[5])

    # ------------------------------------------------------------------ objects (ground truth)
    def object_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        pos, orn = p.getBasePositionAndOrientation(self.objects[name].body, physicsClientId=self.client)
        return np.array(pos), np.array(orn)

    def object_poses(self, names: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """``object_pose`` of each of ``names``, as (N, 3) positions and (N, 4) quaternions xyzw (one array each:
        the recording asks for every object at every tick)."""
        c = self.client
        poses = [p.getBasePositionAndOrientation(self.objects[n].body, physicsClientId=c) for n in names]
        return np.array([q[0] for q in poses], dtype=float).reshape(-1, 3), np.array([q[1] for q in poses], dtype=float).reshape(-1, 4)

    def is_fastened(self, name: str) -> bool:
        """Still held down by a fastener that has not been picked up."""
        return any(h not in self.unfastened and not self.is_grasped_or_removed(h) for h in self._holders.get(name, ()))

    def is_grasped_or_removed(self, name: str) -> bool:
        return self.objects[name].removed or any(obj == name for obj, _ in self.attached.values())

    def wake(self, name: str) -> None:
        """Make an object a dynamic body (it is being picked up)."""
        o = self.objects[name]
        if not o.dynamic:
            p.changeDynamics(
                o.body, -1, mass=o.spec.mass, restitution=0.0, rollingFriction=0.002, spinningFriction=0.002,
                linearDamping=0.2, angularDamping=0.2, physicsClientId=self.client,
            )
            o.dynamic, o.still_steps, o.speed = True, 0, 0.0
            self.n_dynamic += 1

    def freeze(self, name: str) -> None:
        o = self.objects[name]
        if o.dynamic:
            p.changeDynamics(o.body, -1, mass=0.0, physicsClientId=self.client)
            p.resetBaseVelocity(o.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
            o.dynamic = False
            self.n_dynamic -= 1

    def _settle(self) -> None:
        held = {obj for obj, _ in self.attached.values()}
        for name, o in self.objects.items():
            if not o.dynamic or name in held:
                continue
            v, w = p.getBaseVelocity(o.body, physicsClientId=self.client)
            o.speed = float(np.linalg.norm(v))
            if p.getBasePositionAndOrientation(o.body, physicsClientId=self.client)[0][2] < -self.cell.table_size[2]:
                o.fallen = True  # below the table: nothing will stop it, and it is in no bin
                self.freeze(name)
                continue
            o.still_steps = o.still_steps + 1 if max(map(abs, v + w)) < 0.01 else 0
            if o.still_steps and self._on_a_robot(o.body):
                o.still_steps = 0  # resting on an arm (a cable left on the cup at release): it falls once the arm moves
            if o.still_steps >= int(0.25 * self.cell.physics_hz):
                self.freeze(name)

    def _on_a_robot(self, body: int) -> bool:
        return any(c[2] in self.body_to_robot for c in p.getContactPoints(bodyA=body, physicsClientId=self.client))

    def _carry(self) -> None:
        for robot, (name, _) in self.attached.items():
            rel = self.carry_rel.get(robot)
            if rel is None:
                continue
            tool_pos, tool_q = self.link_pose(robot, "tool_link")
            Rt = matrix_from_quat(tool_q)
            pos, R = np.asarray(tool_pos) + Rt @ rel[0], Rt @ rel[1]
            body = self.objects[name].body
            p.resetBasePositionAndOrientation(body, pos.tolist(), quat_from_matrix(R).tolist(), physicsClientId=self.client)
            p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)

    # ------------------------------------------------------------------ time
    def step(self, dt: float) -> None:
        """Advance sim time by ``dt`` (a whole number of physics steps): robots follow their trajectories."""
        n = max(1, int(round(dt / self.physics_dt)))
        c = self.client
        for _ in range(n):
            t = self.time + self.physics_dt
            for r in self.robots.values():
                q = r.controller.q_at(t)
                if not np.array_equal(q, r.q):
                    self._set_q(r, q)
            self._carry()
            k = self._substeps()
            if not self.n_dynamic:
                # nothing to integrate: every object is a static body and the arms are kinematic (mass 0, set
                # each step), so PyBullet has no pair to collide and no body to move. Skipping the step changes
                # nothing (reports identical); 9 % of the default episode's steps
                pass
            elif k == 1:
                p.stepSimulation(physicsClientId=c)
            else:
                p.setPhysicsEngineParameter(fixedTimeStep=self.physics_dt / k, physicsClientId=c)
                for _ in range(k):
                    p.stepSimulation(physicsClientId=c)
                p.setPhysicsEngineParameter(fixedTimeStep=self.physics_dt, physicsClientId=c)
            self.time = t
            self.steps += 1
            self._settle()
            if self.guards:  # a guarded approach is under way (checked at every physics step)
                for g in list(self.guards.values()):
                    g.check(self)
            if self.on_physics_step is not None:
                self.on_physics_step(self)

    on_physics_step = None  # set by the executor's safety monitor

    MAX_SUBSTEPS = 32
    SUBSTEP_MAX_M = 0.002  # with half the thinnest size alone, an upright screw's face went 5 mm into a bin floor

    def _substeps(self) -> int:
        """Physics sub-steps for the next step: enough that no free object moves more than half its thinnest
        size, nor more than ``SUBSTEP_MAX_M``, in one. Why: PyBullet's bodies get no continuous collision
        detection, and an object dropped into a bin reaches 2-3 m/s, 4-5 cm a step at 60 Hz: it went through the
        1 cm bin floor into the table, or through the table and out of the world. Only falls pay for the
        sub-steps; a resting pack steps once."""
        held = {obj for obj, _ in self.attached.values()}
        k = 1
        for name, o in self.objects.items():
            if o.dynamic and name not in held:
                thin = min(o.spec.size) if o.spec.shape == "box" else min(2 * o.spec.size[0], o.spec.size[1])
                reach = (o.speed + 9.81 * self.physics_dt) * self.physics_dt  # as far as it can go this step
                k = max(k, int(np.ceil(reach / min(thin / 2, self.SUBSTEP_MAX_M))))
        return min(k, self.MAX_SUBSTEPS)

    def close(self) -> None:
        if p.isConnected(self.client):
            p.disconnect(self.client)
