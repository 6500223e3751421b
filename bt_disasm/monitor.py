"""Runtime safety monitor: robot-robot separation and contacts, checked at every physics step.

Speed and separation monitoring in the spirit of ISO/TS 15066: when two arms come closer than the cell's
safety distance, the lower-priority one (the one whose motion started later) makes a protective stop: its
committed motion is dropped and it holds where it is; the behaviour that commanded it sees the abort and
fails, so the tree can recover. Stops are counted and logged.

Why at every physics step (not every tick): a collision that begins and ends between two ticks is still a
collision. Why what each arm carries counts: the payload is part of the robot for speed and separation
monitoring (ISO/TS 15066 measures from the tool and its load), and the planner knows a payload only as
perception saw it: an object picked where a smaller one was thought to lie swings wider than its model.
Contacts count as collisions when bodies interpenetrate: robot-robot, robot-fixture (except the mounted base),
and robot-object unless the object is the one the robot holds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from bt_disasm.sim._pybullet import p

PENETRATION_M = 0.001
SEPARATION_CAP_M = 0.3  # separations above this are reported as this (closest-point queries are bounded)
# inside the safety distance a pair may come this much nearer than its closest since it came in (a way out after a
# stop keeps the gap it starts with, less the planner's slack: planning.motion.ESCAPE_SLACK_M)
SEPARATING_M = 0.001


@dataclass
class CollisionEvent:
    time: float
    a: str
    b: str
    depth_m: float


@dataclass
class SafetyMonitor:
    world: object
    safety_distance_m: float
    min_separation_m: float = SEPARATION_CAP_M
    min_separation_time: float = 0.0
    last_separation_m: float = SEPARATION_CAP_M
    collisions: list[CollisionEvent] = field(default_factory=list)
    below_safety_steps: int = 0
    protective_stops: list[tuple[float, str, str, float]] = field(default_factory=list)  # time, stopped, other, distance
    _active: set[tuple[str, str]] = field(default_factory=set)
    _link_cache: dict[int, list[int]] = field(default_factory=dict)
    _inside: dict[tuple[str, str], float] = field(default_factory=dict)  # pairs inside the safety distance: closest since

    def _protective_stop(self, world, ra, rb, d: float) -> None:
        t = world.time
        moving = [r for r in (ra, rb) if r.controller.moving_at(t)]
        if not moving:
            return
        # lower priority: the motion that started later
        victim = max(moving, key=lambda r: next(s.start for s in r.controller.segments if s.start <= t < s.end))
        other = rb if victim is ra else ra
        victim.controller.truncate(t, victim.q)
        self.protective_stops.append((t, victim.name, other.name, d))

    def _links(self, world, robot) -> list[int]:
        links = self._link_cache.get(robot.body)
        if links is None:
            links = [li for li in robot.links.values() if p.getCollisionShapeData(robot.body, li, physicsClientId=world.client)]
            self._link_cache[robot.body] = links
        return links

    def _carried(self, world, robot) -> list[int]:
        """The arm and what its cup holds."""
        held = world.attached.get(robot.name, (None, None))[0]
        return [robot.body] if held is None else [robot.body, world.objects[held].body]

    def __call__(self, world) -> None:
        c = world.client
        robots = list(world.robots.values())
        carried = {r.name: self._carried(world, r) for r in robots}
        sep = SEPARATION_CAP_M
        for i, ra in enumerate(robots):
            for rb in robots[i + 1 :]:
                key = (ra.name, rb.name)
                pts = [pt for a in carried[ra.name] for b in carried[rb.name]
                       for pt in p.getClosestPoints(a, b, SEPARATION_CAP_M, physicsClientId=c)]
                if not pts:
                    self._inside.pop(key, None)
                else:
                    d = min(pt[8] for pt in pts)
                    sep = min(sep, d)
                    if d < self.min_separation_m:
                        self.min_separation_m, self.min_separation_time = d, world.time
                    if d < self.safety_distance_m:
                        self.below_safety_steps += 1
                        # speed and separation: closer than the safety distance, only a motion that brings the
                        # two nearer is stopped (coming inside, or more than SEPARATING_M nearer than their
                        # closest since); one that takes them apart (a way out) goes on
                        closest = self._inside.get(key)
                        if closest is None or d < closest - SEPARATING_M:
                            self._protective_stop(world, ra, rb, d)
                        self._inside[key] = d if closest is None else min(closest, d)
                    else:
                        self._inside.pop(key, None)
        self.last_separation_m = sep
        now: set[tuple[str, str]] = set()
        for r in robots:
            held_body = carried[r.name][1] if len(carried[r.name]) == 2 else None
            # arms and resting objects are static bodies, between which Bullet makes no contacts: ask for
            # closest points on every pair whose bounding boxes overlap
            for link in self._links(world, r):
                lo, hi = p.getAABB(r.body, link, physicsClientId=c)
                for other, olink in p.getOverlappingObjects(lo, hi, physicsClientId=c) or ():
                    if other == r.body or other == held_body:
                        continue
                    if other == world.static_body and link == -1:
                        continue  # the base is bolted to the table
                    # the broadphase pads its boxes (~2 cm): most pairs it returns are apart by their exact
                    # AABBs, which hold the shapes, so they cannot interpenetrate (2/3 of the queries, skipped)
                    olo, ohi = p.getAABB(other, olink, physicsClientId=c)
                    if (lo[0] > ohi[0] or olo[0] > hi[0] or lo[1] > ohi[1] or olo[1] > hi[1]
                            or lo[2] > ohi[2] or olo[2] > hi[2]):
                        continue
                    pts = p.getClosestPoints(r.body, other, 0.0, linkIndexA=link, linkIndexB=olink, physicsClientId=c)
                    depth = -min((pt[8] for pt in pts), default=0.0)
                    if depth < PENETRATION_M:
                        continue
                    if other == world.static_body:
                        name = "fixture"
                    elif other in world.body_to_robot:
                        name = world.body_to_robot[other]
                    elif other in world.body_to_object:
                        name = world.body_to_object[other]
                    else:
                        name = f"body{other}"
                    key = tuple(sorted((r.name, name)))
                    now.add(key)
                    if key not in self._active:
                        self.collisions.append(CollisionEvent(world.time, key[0], key[1], depth))
        self._active = now
