"""Parking poses: where a robot goes to get out of the others' way when the coordinator says it must yield.

Why computed: a cell file may declare ``park_q`` per robot, but a user's cell rarely will. The home posture
turned about the base, away from the tray and from the other robots, is free of the pack by construction;
of those turns, the one whose arm stays farthest from the tray (then from the other bases) is taken.
"""

from __future__ import annotations

import math

import numpy as np

TURNS_DEG = (170, -170, 150, -150, 120, -120, 90, -90, 60, -60)


def dist_to_polygon(pt: np.ndarray, poly: np.ndarray) -> float:
    """Distance from a 2-D point to a convex polygon (0 inside)."""
    inside = True
    best = math.inf
    px, py = float(pt[0]), float(pt[1])
    corners = poly.tolist()  # plain floats: the pack generator's checks ask this thousands of times a pack
    n = len(corners)
    for i in range(n):
        (ax, ay), (bx, by) = corners[i], corners[(i + 1) % n]
        abx, aby, apx, apy = bx - ax, by - ay, px - ax, py - ay
        if abx * apy - aby * apx < 0:
            inside = False
        t = min(max((apx * abx + apy * aby) / max(abx * abx + aby * aby, 1e-12), 0.0), 1.0)
        dx, dy = ax + t * abx - px, ay + t * aby - py
        best = min(best, math.sqrt(dx * dx + dy * dy))
    # corners are listed counter-clockwise: a point left of every edge is inside
    return 0.0 if inside else best


def parking_pose(motion, cell, pack, robot: str) -> np.ndarray | None:
    """The robot's parking configuration (the cell's ``park_q`` if it declares one), or None if no turn of its
    home posture is free where the others will rest."""
    rc = cell.robot(robot)
    if rc.park_q is not None:
        return np.asarray(rc.park_q, dtype=float)
    arm = motion.scene.arms[robot]
    home = np.asarray(rc.home_q, dtype=float)
    tray = np.array(pack.tray_corners())
    bases = [np.array(o.base_xyz[:2]) for o in cell.robots if o.name != robot]
    others = motion.others_rest(robot)
    best, best_score = None, None
    for deg in TURNS_DEG:
        q = home.copy()
        q[0] += math.radians(deg)
        if not (arm.lower[0] <= q[0] <= arm.upper[0]):
            continue
        if not motion.scene.state_valid(robot, q, others, frozenset(), motion.opts.robot_margin, claims=False):
            continue
        pts = motion.scene.link_points(robot, q)[:, :2]
        from_tray = min(dist_to_polygon(pt, tray) for pt in pts)
        from_bases = min((float(np.linalg.norm(pt - b)) for pt in pts for b in bases), default=math.inf)
        score = (round(from_tray, 3), round(min(from_bases, 2.0), 3))
        if best_score is None or score > best_score:
            best, best_score = q, score
    return best
