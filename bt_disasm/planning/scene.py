"""Collision checking on a PyBullet client of its own that mirrors the cell as the robots know it.

Why a separate client: planning must not disturb the simulation of record, and it must see the world the
robots *believe in*: fixtures from the cell file, objects as perceived tracks (boxes from the top face down
to the tray floor: conservative where the camera cannot see), other robots where they will rest, and held
objects attached to their tool, and the pick corridors the others have claimed (ghost arms at the grasp and
at the top of the lift, and the column the lifted object rises through), so no robot parks where another is
about to descend and lift. Self-collision pairs that always touch are disabled by sampling, as MoveIt's
setup assistant does.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import pybullet as p

from bt_disasm.sim.kinematics import ArmKinematics, quat_from_matrix, rot_z
from bt_disasm.sim.world import Box, create_static_boxes, load_arm
from bt_disasm.worldmodel import Shadow, Track, WorldModel

GROUP_STATIC, GROUP_ROBOT, GROUP_HELD, GROUP_GHOST = 1, 2, 4, 8
CLEARANCE_M = 0.004  # what the arm and what it holds keep from the cell and the pack when they move
HELD_DEPTH_M = 0.03  # assumed thickness of a held object below the cup (the camera sees only its top)
HELD_TOUCHES = ("wrist_3_link", "flange", "tool_body", "tool_link")  # links that hold the object
_JOINTS = list(range(6))


@dataclass
class _Arm:
    name: str
    body: int
    links: dict[str, int]
    kin: ArmKinematics
    lower: np.ndarray
    upper: np.ndarray
    disabled: set[tuple[int, int]]
    base: tuple[list[float], list[float]]  # base position, orientation (for ghosts)


def joint_bounds(home_q) -> tuple[np.ndarray, np.ndarray]:
    """One turn around the home posture per joint (inside +-2 pi), so a plan never goes the long way round.

    The elbow is the exception: it cannot pass +-pi (the forearm would go through the upper arm), so an
    IK solution with the elbow bent the other way must stay in (-pi, pi), not be wrapped past pi where no
    path reaches it."""
    home = np.asarray(home_q, dtype=float)
    lo = np.maximum(home - math.pi, -2 * math.pi)
    hi = np.minimum(home + math.pi, 2 * math.pi)
    lo[2], hi[2] = -math.pi, math.pi
    lo[5], hi[5] = -2 * math.pi, 2 * math.pi
    return lo, hi


class _BodyBoxes:
    """A body's link AABBs as PyBullet gives them, their union (``lo``, ``hi``: plain floats, compared in
    Python: numpy costs more than the test on three numbers), and the (L, 2, 3) array, made when first needed."""

    __slots__ = ("boxes", "lo", "hi", "_links")

    def __init__(self, boxes: list) -> None:
        self.boxes = boxes
        self.lo = tuple(map(min, zip(*(b[0] for b in boxes))))
        self.hi = tuple(map(max, zip(*(b[1] for b in boxes))))
        self._links: np.ndarray | None = None

    def links(self) -> np.ndarray:
        if self._links is None:
            self._links = np.array(self.boxes)
        return self._links


class PlanningScene:
    def __init__(self, fixtures: list[Box], robots: list[tuple[str, tuple, float, tuple]], floor_z: float, clearance: float = CLEARANCE_M):
        self.client = c = p.connect(p.DIRECT)
        self.clearance = clearance
        self.floor_z = floor_z
        self.static_body = create_static_boxes(c, fixtures)
        self._filter(self.static_body, GROUP_STATIC, GROUP_ROBOT | GROUP_HELD)
        self.arms: dict[str, _Arm] = {}
        self._aabb_cache: dict[int, _BodyBoxes] = {}  # body -> its link AABBs while it stays put
        self.held: dict[str, tuple[int, np.ndarray]] = {}  # robot -> (body, T_tool_obj)
        self._held_touching: dict[str, set[int]] = {}  # robot -> its links the held object may touch
        self._q: dict[str, np.ndarray] = {}
        self._q_values: dict[str, list[float]] = {}  # self._q as lists (the same floats)
        for name, xyz, yaw, home in robots:
            body, links = load_arm(c, xyz, yaw, self_collision=True)
            self._filter(body, GROUP_ROBOT, GROUP_STATIC | GROUP_ROBOT | GROUP_HELD)
            lo, hi = joint_bounds(home)
            base = (list(map(float, xyz)), quat_from_matrix(rot_z(yaw)).tolist())
            arm = _Arm(name, body, links, ArmKinematics.at(xyz, yaw), lo, hi, set(), base)
            self.arms[name] = arm
            arm.disabled = self._always_colliding_pairs(arm)
            self.set_q(name, home)
        self.track_bodies: dict[int, int] = {}
        self._ghost_arms: dict[str, list[int]] = {}  # robot -> ghost arm bodies (loaded once, parked when unused)
        self.claims: dict[str, list[int]] = {}  # robot -> posed ghost bodies of its claimed pick corridor
        self._claim_boxes: dict[str, int] = {}
        self._claim_args: dict[str, tuple] = {}
        self._track_sig: dict[int, tuple] = {}
        self.checks = 0
        self.version = 0  # bumps whenever tracks, held objects or claims change (a plan made before may be stale)

    # ------------------------------------------------------------ set-up helpers
    def _filter(self, body: int, group: int, mask: int) -> None:
        c = self.client
        for li in range(-1, p.getNumJoints(body, physicsClientId=c)):
            p.setCollisionFilterGroupMask(body, li, group, mask, physicsClientId=c)

    def _always_colliding_pairs(self, arm: _Arm, samples: int = 300) -> set[tuple[int, int]]:
        rng = np.random.default_rng(0)
        counts: dict[tuple[int, int], int] = {}
        for _ in range(samples):
            self._set_joints(arm, rng.uniform(arm.lower, arm.upper))
            p.performCollisionDetection(physicsClientId=self.client)
            for pt in p.getContactPoints(bodyA=arm.body, bodyB=arm.body, physicsClientId=self.client):
                if pt[8] < 0:
                    key = (min(pt[3], pt[4]), max(pt[3], pt[4]))
                    counts[key] = counts.get(key, 0) + 1
        return {k for k, n in counts.items() if n > 0.5 * samples}

    def _set_joints(self, arm: _Arm, q) -> None:
        p.resetJointStatesMultiDof(arm.body, _JOINTS, [[v] for v in np.asarray(q, dtype=float).tolist()], physicsClientId=self.client)

    # ------------------------------------------------------------ world state
    def set_q(self, robot: str, q, force: bool = False) -> None:
        """Pose ``robot`` (and what it holds) at ``q``; a robot already there is left as it is (the others'
        rests are set for every check of a query: most of the time they have not moved)."""
        arm = self.arms[robot]
        q = np.asarray(q, dtype=float)
        values = q.tolist()  # compared as Python floats: np.array_equal costs 2 us, 50 000 times an episode
        if not force and self._q_values.get(robot) == values:
            return
        self._set_joints(arm, q)
        self._q[robot] = q.copy()
        self._q_values[robot] = values
        self._aabb_cache.pop(arm.body, None)
        if robot in self.held:
            self._aabb_cache.pop(self.held[robot][0], None)
        if robot in self.held:
            body, T_rel = self.held[robot]
            T = arm.kin.tool_pose(q) @ T_rel
            p.resetBasePositionAndOrientation(body, T[:3, 3].tolist(), quat_from_matrix(T[:3, :3]).tolist(), physicsClientId=self.client)

    def sync_tracks(self, model: WorldModel, exclude: set[int] = frozenset()) -> None:
        """Mirror active tracks (minus ``exclude``) as boxes from their top face down to the tray floor, and the
        shadows of lifted ones (``WorldModel.shadows``: what lay under them is unknown) from theirs (keyed by
        the negated track id)."""
        c = self.client
        want = {t.id: t for t in model.active() if t.id not in exclude}
        want.update({-tid: sh for tid, sh in model.shadows.items()})
        for tid in list(self.track_bodies):
            if tid not in want or self._track_sig[tid] != self._sig(want[tid]):
                p.removeBody(self.track_bodies.pop(tid), physicsClientId=c)
                del self._track_sig[tid]
                self._bump()
        for tid, t in want.items():
            if tid in self.track_bodies:
                continue
            self._bump()
            cx, cy, sx, sy, yaw = t.footprint
            h = max(0.004, t.top_z - self.floor_z)
            half = [sx / 2, sy / 2, h / 2]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
            body = p.createMultiBody(0, col, -1, [cx, cy, self.floor_z + h / 2], quat_from_matrix(rot_z(yaw)).tolist(), physicsClientId=c)
            self._filter(body, GROUP_STATIC, GROUP_ROBOT | GROUP_HELD)
            self.track_bodies[tid] = body
            self._track_sig[tid] = self._sig(t)

    @staticmethod
    def _sig(t: Track | Shadow) -> tuple:
        return (round(t.top_z, 4), *(round(v, 4) for v in t.footprint))

    def attach(self, robot: str, track: Track, q_now) -> None:
        """Attach a box for the held object under the cup (its perceived footprint, an assumed depth)."""
        self.detach(robot)
        c = self.client
        cx, cy, sx, sy, yaw = track.footprint
        half = [max(sx / 2 - 0.002, 0.004), max(sy / 2 - 0.002, 0.004), HELD_DEPTH_M / 2]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        body = p.createMultiBody(0, col, -1, [0, 0, -5], physicsClientId=c)
        self._filter(body, GROUP_HELD, GROUP_STATIC | GROUP_ROBOT)
        T_tool = self.arms[robot].kin.tool_pose(q_now)
        T_obj = np.eye(4)
        T_obj[:3, :3] = rot_z(yaw)
        T_obj[:3, 3] = [cx, cy, track.top_z - 0.004 - HELD_DEPTH_M / 2]
        self.held[robot] = (body, np.linalg.inv(T_tool) @ T_obj)
        self._bump()
        self.set_q(robot, q_now, force=True)
        # the held object may touch the cup and what touches it at the grasp; any other link of its own
        # arm must stay clear of it (a big cover swung through the forearm would be torn off the cup)
        arm = self.arms[robot]
        touching = {arm.links[n] for n in HELD_TOUCHES if n in arm.links}
        p.performCollisionDetection(physicsClientId=c)
        touching |= {pt[4] for pt in p.getContactPoints(bodyA=body, bodyB=arm.body, physicsClientId=c)}
        self._held_touching[robot] = touching

    def detach(self, robot: str) -> None:
        h = self.held.pop(robot, None)
        self._held_touching.pop(robot, None)
        if h is not None:
            p.removeBody(h[0], physicsClientId=self.client)
            self._bump()

    def _bodies(self, robot: str) -> list[int]:
        """The robot's arm and what it holds."""
        return [self.arms[robot].body] + ([self.held[robot][0]] if robot in self.held else [])

    # ------------------------------------------------------------ pick corridors
    def _ghost(self, robot: str, k: int) -> int:
        pool = self._ghost_arms.setdefault(robot, [])
        while len(pool) <= k:
            arm = self.arms[robot]
            body, _ = load_arm(self.client, arm.base[0], 0.0)
            p.resetBasePositionAndOrientation(body, arm.base[0], arm.base[1], physicsClientId=self.client)
            self._filter(body, GROUP_GHOST, 0)  # found only by explicit distance queries
            pool.append(body)
        return pool[k]

    def claim(self, robot: str, qs: list[np.ndarray], column: tuple | None = None) -> None:
        """Mark ``robot``'s coming vertical moves as taken: a ghost arm at each of ``qs`` and, if given, the
        ``column`` (cx, cy, sx, sy, yaw, z_lo, z_hi) its held object rises through. Other robots' plans and
        rests must keep clear of it until ``release``."""
        self.release(robot)
        c = self.client
        bodies = []
        for k, q in enumerate(qs):
            g = self._ghost(robot, k)
            p.resetBasePositionAndOrientation(g, *self.arms[robot].base, physicsClientId=c)
            p.resetJointStatesMultiDof(g, _JOINTS, [[float(v)] for v in q], physicsClientId=c)
            bodies.append(g)
        if column is not None:
            cx, cy, sx, sy, yaw, z_lo, z_hi = column
            half = [sx / 2, sy / 2, max(0.002, (z_hi - z_lo) / 2)]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
            box = p.createMultiBody(0, col, -1, [cx, cy, (z_lo + z_hi) / 2], quat_from_matrix(rot_z(yaw)).tolist(), physicsClientId=c)
            self._filter(box, GROUP_GHOST, 0)
            self._claim_boxes[robot] = box
            bodies.append(box)
        self.claims[robot] = bodies
        self._claim_args[robot] = (qs, column)
        for b in bodies:
            self._aabb_cache.pop(b, None)
        self._bump()

    def release(self, robot: str) -> None:
        """Give the corridor back (the ghosts are parked out of the way)."""
        for b in self.claims.get(robot, []):
            self._aabb_cache.pop(b, None)
        for g in self._ghost_arms.get(robot, []):
            p.resetBasePositionAndOrientation(g, [0.0, 0.0, -50.0], [0, 0, 0, 1], physicsClientId=self.client)
        box = self._claim_boxes.pop(robot, None)
        if box is not None:
            p.removeBody(box, physicsClientId=self.client)
        if self.claims.pop(robot, None) is not None:
            self._bump()
        self._claim_args.pop(robot, None)

    def claim_blocked(self, robot: str, qs: list[np.ndarray], column: tuple | None, others: dict[str, np.ndarray], margin: float) -> bool:
        """Would this corridor come within ``margin`` of where the others (and what they hold) will rest, or of
        corridors they have claimed?"""
        return bool(self.claim_blockers(robot, qs, column, others, margin, first_only=True))

    def claim_blockers(
        self, robot: str, qs: list[np.ndarray], column: tuple | None, others: dict[str, np.ndarray], margin: float, first_only: bool = False
    ) -> frozenset[str]:
        """The others whose rest (and what they hold) or claimed corridor this corridor would come within
        ``margin`` of (``first_only``: stop at the first)."""
        mine = self._claim_args.get(robot)
        version = self.version  # a trial claim, given back: nothing changed
        self.claim(robot, qs, column)
        out: set[str] = set()
        try:
            for n, oq in others.items():
                self.set_q(n, oq)
                theirs = self._bodies(n) + self.claims.get(n, [])
                if any(self._near(g, b, margin) for g in self.claims[robot] for b in theirs):
                    out.add(n)
                    if first_only:
                        break
            return frozenset(out)
        finally:
            self.release(robot)
            if mine is not None:
                self.claim(robot, *mine)
            self.version = version

    # ------------------------------------------------------------ queries
    def state_valid(
        self,
        robot: str,
        q,
        others: dict[str, np.ndarray] | None = None,
        ignore_bodies: frozenset[int] = frozenset(),
        robot_margin: float = 0.0,
        check_held: bool = True,
        robots: bool = True,
        claims: bool = True,
    ) -> bool:
        """``robot`` at ``q`` is free of self, fixture, track and other-robot collisions (and so is what it
        holds, unless ``check_held`` is off: a vertical lift out of a resting place cannot hit what is below).
        ``robots=False`` ignores the other robots altogether (is the pose blocked by them or by the cell?);
        ``claims=False`` ignores their claimed pick corridors (a pose passed through, not rested at)."""
        self.checks += 1
        c = self.client
        arm = self.arms[robot]
        self.set_q(robot, q)
        if others:
            for n, oq in others.items():
                self.set_q(n, oq)
        p.performCollisionDetection(physicsClientId=c)
        bodies = [arm.body] + ([self.held[robot][0]] if robot in self.held and check_held else [])
        held_body = self.held[robot][0] if robot in self.held else None
        ghosts = {g for gs in self.claims.values() for g in gs}
        if not robots:
            others = None
            ghosts |= {a.body for n, a in self.arms.items() if n != robot} | {h[0] for n, h in self.held.items() if n != robot}
        for body in bodies:
            for pt in p.getContactPoints(bodyA=body, physicsClientId=c):
                other, la, lb, dist = pt[2], pt[3], pt[4], pt[8]
                if other in ignore_bodies or other in ghosts:
                    continue
                if body == arm.body and other == arm.body:
                    if (min(la, lb), max(la, lb)) in arm.disabled:
                        continue
                    limit = 0.0
                elif other == held_body and la in self._held_touching[robot]:
                    continue  # the held object and the cup holding it
                elif body == held_body and other == arm.body:
                    continue  # seen from the arm's side above
                elif body == arm.body and other == self.static_body and la == -1:
                    continue  # the base sits on the table
                else:
                    limit = self.clearance
                if dist < limit and self._confirm(body, other, la, lb, limit):
                    return False
        if others and robot_margin > 0:
            # the same margin as the time-sampled check (min_robot_distance): arms and what they hold
            for n in others:
                theirs = self._bodies(n)
                if any(self._near(b, ob, robot_margin) for b in bodies for ob in theirs):
                    return False
        if others and claims:
            gap = max(robot_margin, self.clearance)
            for n in others:
                for g in self.claims.get(n, []):
                    if any(self._near(b, g, gap) for b in bodies):
                        return False
        return True

    def link_points(self, robot: str, q) -> np.ndarray:
        """World positions of ``robot``'s link frames at ``q`` (N, 3)."""
        arm = self.arms[robot]
        self.set_q(robot, q)
        n = p.getNumJoints(arm.body, physicsClientId=self.client)
        states = p.getLinkStates(arm.body, list(range(n)), computeForwardKinematics=True, physicsClientId=self.client)
        return np.array([s[4] for s in states])

    def blockers(self, robot: str, q, others: dict[str, np.ndarray], robot_margin: float, check_held: bool = True) -> frozenset[str]:
        """The other robots (where they rest, what they hold, the corridors they claimed) within the margin of
        ``robot`` at ``q``: whom it waits on when only robots block ``q``."""
        c = self.client
        self.set_q(robot, q)
        mine = [self.arms[robot].body] + ([self.held[robot][0]] if robot in self.held and check_held else [])
        gap = max(robot_margin, self.clearance)
        out = set()
        for n, oq in others.items():
            self.set_q(n, oq)
            theirs = self._bodies(n) + self.claims.get(n, [])
            if any(self._near(b, ob, gap) for b in mine for ob in theirs):
                out.add(n)
        return frozenset(out)

    def _bump(self) -> None:
        """Tracks, held objects or claims changed: plans made before may be stale, and body ids may be reused."""
        self.version += 1
        self._aabb_cache.clear()

    def _link_aabbs(self, body: int) -> _BodyBoxes:
        """World AABBs of every link of ``body``, base included, and their union; kept until the body moves
        (set_q, claim, release drop it)."""
        hit = self._aabb_cache.get(body)
        if hit is not None:
            return hit
        c = self.client
        n = p.getNumJoints(body, physicsClientId=c)
        boxes = _BodyBoxes([p.getAABB(body, li, physicsClientId=c) for li in range(-1, n)])
        self._aabb_cache[body] = boxes
        return boxes

    def _close_link_pairs(self, a: int, b: int, dist: float) -> list[tuple[int, int]]:
        """The pairs of links (of ``a``, of ``b``; -1 the base) whose AABBs grown by ``dist`` overlap: the only
        pairs that can come within ``dist`` (AABBs hold the shapes); [] when none can."""
        ba, bb = self._link_aabbs(a), self._link_aabbs(b)
        alo, ahi, blo, bhi = ba.lo, ba.hi, bb.lo, bb.hi
        if (alo[0] - dist > bhi[0] or alo[1] - dist > bhi[1] or alo[2] - dist > bhi[2]
                or blo[0] - dist > ahi[0] or blo[1] - dist > ahi[1] or blo[2] - dist > ahi[2]):
            return []  # the unions are apart (two in three calls): no link arrays needed
        A, B = ba.links(), bb.links()
        lo_ok = A[:, None, 0, :] - dist <= B[None, :, 1, :]
        hi_ok = B[None, :, 0, :] - dist <= A[:, None, 1, :]
        ia, ib = np.nonzero(np.all(lo_ok & hi_ok, axis=-1))
        return list(zip((ia - 1).tolist(), (ib - 1).tolist()))

    def _aabbs_within(self, a: int, b: int, dist: float) -> bool:
        """Could any link of ``a`` come within ``dist`` of any link of ``b``? (AABBs grown by ``dist``: a cheap
        test that lets most far-apart pairs skip the exact query.)"""
        return bool(self._close_link_pairs(a, b, dist))

    def _closest_points(self, a: int, b: int, dist: float, pairs: list[tuple[int, int]]) -> Iterator[tuple]:
        """``getClosestPoints(a, b, dist)``'s points, asked pair by pair over ``pairs`` only (lazily).

        Why: on two arms the body query asks every pair of links (~0.1 ms); the pairs left out cannot come
        within ``dist``, and each pair's query is the one the body query makes, so the points are the same."""
        c = self.client
        for la, lb in pairs:
            yield from p.getClosestPoints(a, b, dist, linkIndexA=la, linkIndexB=lb, physicsClientId=c)

    def _near(self, a: int, b: int, dist: float) -> bool:
        """Do bodies ``a`` and ``b`` come within ``dist`` of each other?"""
        pairs = self._close_link_pairs(a, b, dist)
        return bool(pairs) and any(True for _ in self._closest_points(a, b, dist, pairs))

    def _confirm(self, a: int, b: int, la: int, lb: int, limit: float) -> bool:
        # PyBullet keeps stale contact points between detections: ask the pair once more.
        return bool(p.getClosestPoints(a, b, limit, linkIndexA=la, linkIndexB=lb, physicsClientId=self.client))

    def min_robot_distance(self, qs: dict[str, np.ndarray], margin: float, focus: str | None = None) -> float:
        """Smallest distance between any two robots (with held objects) at ``qs``, capped at ``margin``
        (``focus``: only the pairs that include that robot)."""
        for n, q in qs.items():
            self.set_q(n, q)
        names = list(qs)
        best = margin
        for i, a in enumerate(names):
            ba = self._bodies(a)
            for bname in names[i + 1 :]:
                if focus is not None and focus not in (a, bname):
                    continue
                bb = self._bodies(bname)
                for x in ba:
                    for y in bb:
                        pairs = self._close_link_pairs(x, y, best)
                        for pt in self._closest_points(x, y, best, pairs):  # ``best`` as of now for every pair
                            best = min(best, pt[8])
        return best

    def close(self) -> None:
        if p.isConnected(self.client):
            p.disconnect(self.client)
