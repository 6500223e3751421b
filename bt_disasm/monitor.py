"""Runtime safety monitor: robot-robot separation and contacts, checked at every physics step.

Why at every physics step (not every tick): a collision that begins and ends between two ticks is still a
collision. Contacts count as collisions when bodies interpenetrate: robot-robot, robot-fixture (except the
mounted base), and robot-object unless the object is the one the robot holds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pybullet as p

PENETRATION_M = 0.001
SEPARATION_CAP_M = 0.5  # separations above this are reported as this (closest-point queries are bounded)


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
    _active: set[tuple[str, str]] = field(default_factory=set)

    def __call__(self, world) -> None:
        c = world.client
        robots = list(world.robots.values())
        sep = SEPARATION_CAP_M
        for i, ra in enumerate(robots):
            for rb in robots[i + 1 :]:
                pts = p.getClosestPoints(ra.body, rb.body, SEPARATION_CAP_M, physicsClientId=c)
                if pts:
                    d = min(pt[8] for pt in pts)
                    sep = min(sep, d)
                    if d < self.min_separation_m:
                        self.min_separation_m, self.min_separation_time = d, world.time
                    if d < self.safety_distance_m:
                        self.below_safety_steps += 1
        self.last_separation_m = sep
        now: set[tuple[str, str]] = set()
        for r in robots:
            held = world.attached.get(r.name, (None, None))[0]
            for pt in p.getContactPoints(bodyA=r.body, physicsClientId=c):
                if pt[8] > -PENETRATION_M:
                    continue
                other = pt[2]
                if other == world.static_body:
                    if pt[3] == -1:
                        continue  # the base is bolted to the table
                    name = "fixture"
                elif other in world.body_to_robot:
                    name = world.body_to_robot[other]
                elif other in world.body_to_object:
                    name = world.body_to_object[other]
                    if name == held:
                        continue
                else:
                    name = f"body{other}"
                if other == r.body:
                    continue
                key = tuple(sorted((r.name, name)))
                now.add(key)
                if key not in self._active:
                    self.collisions.append(CollisionEvent(world.time, key[0], key[1], -pt[8]))
        self._active = now
