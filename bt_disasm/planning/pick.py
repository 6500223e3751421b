"""Pick geometry: where a pick goes (pregrasp over the target, the grasp, the lift), the corridor it sweeps,
the escape out of a resting place, and the drop pose over a bin.

Why here and not in the behaviours: PlanMove and VacuumGrasp both need the same lift height, the same
corridor and the same bodies to ignore; they ask this module, and it can be checked without a tree.
"""

from __future__ import annotations

import math

import numpy as np

from bt_disasm.sim.urdf import CUP_RADIUS
from bt_disasm.worldmodel import footprint_overlap

from .errors import BlockedError, ConflictError, MotionError
from .parking import dist_to_polygon
from .scene import HELD_DEPTH_M


def stack_bodies(motion, model, track, hover_m: float = 0.0) -> frozenset[int]:
    """Planning-scene bodies the vertical moves of a pick may come close to: the target, what lies under it
    and, with ``hover_m``, what the cup passes over (:func:`passed_over`)."""
    motion.sync()
    scene = motion.scene
    ids = [t.id for t in model.active() if t.id == track.id or footprint_overlap(t, track) > 0.2]
    if hover_m > 0:
        ids += passed_over(model, track, hover_m)
    return frozenset(scene.track_bodies[i] for i in ids if i in scene.track_bodies)


def passed_over(model, track, hover_m: float, reach_m: float = CUP_RADIUS + 0.01) -> list[int]:
    """Tracks beside the target, within ``reach_m`` of its grasp point, whose tops lie no higher than the
    target's plus half the hover: the cup stops ``hover_m`` over the target's top, so it passes over them.
    Why: a cup wider than a cable overhangs the cables beside it by a few millimetres at the grasp; the
    planning clearance, meant for moves, would rule out every pick of side-by-side cables although nothing
    touches."""
    g = np.asarray(track.grasp_point[:2], dtype=float)
    out = []
    for t in model.active():
        if t.id == track.id or t.top_z > track.top_z + hover_m / 2:
            continue
        if dist_to_polygon(g, t.corners()) <= reach_m:
            out.append(t.id)
    return out



def lift_top_z(cell, pack, grasp_tool_z: float) -> float:
    """Tool height after the lift: high enough that the held object (assumed HELD_DEPTH_M deep) clears the
    tray walls when it turns."""
    return max(grasp_tool_z + cell.lift_height_m, pack.tray_top_z + HELD_DEPTH_M + 0.05)


def lift_pose(cell, pack, T: np.ndarray) -> np.ndarray:
    """``T`` raised straight up to the lift height (``lift_top_z``): where a pick, or an escape from one, goes."""
    up = np.array(T, dtype=float)
    up[2, 3] = lift_top_z(cell, pack, up[2, 3])
    return up


def lift(motion, cell, pack, model, robot: str, track, hover_m: float):
    """The lift after a grasp: straight up from where the cup is to the lift height (``lift_pose``), as a
    Cartesian trajectory. What the robot holds is not checked (it cannot hit what it rested on), and the arm may
    pass what its descent was let pass (``stack_bodies``: it goes back up the way it came down).
    Why: a look took part of a cable for a plate above it, overlapping the cable; the descent went through that
    phantom as through what lies under a target, but the lift was checked against it, was "in collision" at its
    first step, and the cable stayed on the cup in the pack: every later plan started in collision until the
    watchdog (the simple tree, x2, generated:183)."""
    T = motion.scene.arms[robot].kin.tool_pose(motion.start_q(robot))
    ignore = stack_bodies(motion, model, track, hover_m)
    return motion.cartesian(robot, [lift_pose(cell, pack, T)], ignore, "lift", check_held=False)


def grasp_pose(track, T_above: np.ndarray, hover_m: float) -> np.ndarray:
    """The tool pose at the grasp, ``hover_m`` over the perceived top face: straight below ``T_above`` when
    that is over one of ``pregrasp_points`` (the centre, or a point off it), else over the face's centre."""
    T = np.array(T_above, dtype=float)
    if math.dist(T[:2, 3], track.grasp_point[:2]) > math.sqrt(2) * CUP_RADIUS + 1e-3:
        T[:2, 3] = track.grasp_point[:2]
    T[2, 3] = track.grasp_point[2] + hover_m
    return T


def guard_height(track, unseen_margin_m: float) -> float:
    """The height above which a surface felt on the way down is not the target's: what perception saw of the
    target's top, plus a margin for its error (VacuumGrasp arms the gripper's guard with it)."""
    return float(track.top_z) + unseen_margin_m


def pregrasp_point(cell, track) -> np.ndarray:
    return track.grasp_point + np.array([0.0, 0.0, cell.approach_height_m])


CUP_EDGE_M = 0.003  # an off-centre grasp keeps the cup's rim this far inside the top face's edges


def pregrasp_points(cell, track) -> list[np.ndarray]:
    """Where a pick may go, best first: over the top face's centre, then over points shifted along the face's
    axes (and diagonally) as far as the cup still seals wholly on the face, but no farther than the cup's
    radius, so that the object's centre stays under the cup's face (it hangs level). Why: the arm comes down
    beside the cup, and next to a tray wall a narrow cell's centre left no room for the wrist (a 7 cm cell 5 mm
    from the wall: no collision-free IK over its centre; over a point 11 mm off it, the pick goes)."""
    first = pregrasp_point(cell, track)
    _, _, sx, sy, yaw = track.footprint
    ax, ay = (min(CUP_RADIUS, max(0.0, e / 2 - CUP_RADIUS - CUP_EDGE_M)) for e in (sx, sy))
    c, s = math.cos(yaw), math.sin(yaw)
    out = [first]
    for dx, dy in ((ax, 0), (-ax, 0), (0, ay), (0, -ay), (ax, ay), (-ax, ay), (ax, -ay), (-ax, -ay)):
        if math.hypot(dx, dy) > 1e-3:
            out.append(first + np.array([c * dx - s * dy, s * dx + c * dy, 0.0]))
    return out


def pregrasp_goal(motion, cell, robot: str, track, q_ref, accept) -> np.ndarray:
    """The pregrasp configuration (``motion.ik_goal`` with ``accept`` vetoing candidates whose descent or lift
    is not free) over the face's centre; only when no way goes there at all, over the points off it
    (``pregrasp_points``). Other robots in the way of the centre are waited for (``BlockedError``), not gone
    round; if only robots are in the way of the points off it too, the wait is on the fewest of them."""
    centre, *shifted = pregrasp_points(cell, track)
    yaw = track.footprint[4]
    try:
        return motion.ik_goal(robot, motion.tool_poses_down(robot, centre, yaw), q_ref, accept=accept)
    except BlockedError:
        raise
    except MotionError as none_over_centre:
        blocked: list[BlockedError] = []
        for point in shifted:
            try:
                return motion.ik_goal(robot, motion.tool_poses_down(robot, point, yaw), q_ref, accept=accept)
            except BlockedError as e:
                blocked.append(e)
            except MotionError:
                continue
        if blocked:
            raise min(blocked, key=lambda e: (len(e.blockers), sorted(e.blockers))) from none_over_centre
        raise


def pick_corridor(motion, cell, pack, robot: str, track, q_pre, T_pre: np.ndarray, ignore: frozenset[int], hover_m: float):
    """The vertical moves a pick from the pregrasp ``q_pre`` will make, as configurations at the grasp, halfway
    up and at the top of the lift (the arm sweeps between them: two ends alone leave a gap at the elbow) plus
    the column the object rises through; None if any is unreachable or in collision (``ignore``: the target
    and what it rests on)."""
    T_grasp = grasp_pose(track, T_pre, hover_m)
    q_grasp = motion.near_ik(robot, T_grasp, q_pre, ignore)
    if q_grasp is None:
        return None
    T_lift = lift_pose(cell, pack, T_grasp)
    q_lift = motion.near_ik(robot, T_lift, q_grasp, ignore)
    if q_lift is None:
        return None
    T_mid = T_grasp.copy()
    T_mid[2, 3] = (T_grasp[2, 3] + T_lift[2, 3]) / 2
    q_mid = motion.near_ik(robot, T_mid, q_grasp, ignore)
    if q_mid is None:
        return None
    cx, cy, sx, sy, yaw = motion.world_model.extent(track)  # with the pieces it may be one object with
    rise = T_lift[2, 3] - T_grasp[2, 3]
    column = (cx, cy, sx, sy, yaw, track.top_z - HELD_DEPTH_M, track.top_z + rise)
    return [q_grasp, q_mid, q_lift], column


BIN_MARGIN_M = 0.01  # an object dropped at a spot keeps this far inside the bin's walls
SPOTS_PER_SIDE = 2


def drop_spots(b, long_m: float, short_m: float, per_side: int = SPOTS_PER_SIDE) -> list[np.ndarray]:
    """The places side by side on bin ``b``'s floor (world x, y) where an object ``long_m`` x ``short_m`` fits
    with its long side along the bin's: a grid over the bin's inside (up to ``per_side`` each way), one spot
    if only one fits."""
    along_x = b.size[0] >= b.size[1]
    L, C = (b.size[0], b.size[1]) if along_x else (b.size[1], b.size[0])
    Li, Ci = L - 2 * BIN_MARGIN_M, C - 2 * BIN_MARGIN_M
    # at most two spots each way by default: halving a pile each way is all a bin of flat objects needs, and spots
    # by the walls put an object grasped off its centre over a wall (a plate of generated:113 fell outside its bin)
    nl, nc = (max(1, min(per_side, int(inner // max(size, 1e-6)))) for inner, size in ((Li, long_m), (Ci, short_m)))
    out = []
    for i in range(nl):
        for j in range(nc):
            dl, dc = -Li / 2 + (i + 0.5) * Li / nl, -Ci / 2 + (j + 0.5) * Ci / nc
            dx, dy = (dl, dc) if along_x else (dc, dl)
            out.append(np.array([b.center[0] + dx, b.center[1] + dy]))
    return out


def drop_spot(b, long_m: float, short_m: float, earlier: list[tuple[float, ...]], near=None,
              height_m: float = 0.0) -> tuple[np.ndarray, bool]:
    """Where over bin ``b`` the next object goes, and whether the bin has other spots for it: of ``drop_spots``,
    the one with the fewest ``earlier`` drops (x, y of the tool at release, and the object's height) under it, on
    a tie the one nearest ``near`` (the robot's base: the shortest way; the bin's centre if None). Why: dropped at
    the centre every time, a bin filled by one robot (16 leaf cells on the shipped pack) grows a pile above its
    walls, and the last cells slide off it onto the floor. If the pile at that spot and this object (``height_m``
    tall) would stand above the bin's walls, a finer grid is tried, up to as many spots as fit side by side:
    cylindrical cells standing 65 mm tall, four spots for 14 of them, were piled two high, over the walls."""
    pts = np.array([e[:2] for e in earlier], dtype=float).reshape(-1, 2)
    heights = np.array([e[2] if len(e) > 2 else 0.0 for e in earlier], dtype=float)
    along_x = b.size[0] >= b.size[1]
    half = np.array([long_m, short_m] if along_x else [short_m, long_m]) / 2
    centre = np.asarray(b.center[:2] if near is None else near[:2], dtype=float)
    per_side = SPOTS_PER_SIDE
    spots = drop_spots(b, long_m, short_m, per_side)
    if len(spots) == 1:
        return spots[0], False
    while True:
        under = [np.all(np.abs(pts - s) <= half, axis=1) if len(pts) else np.zeros(0, bool) for s in spots]
        best = min(range(len(spots)), key=lambda k: (int(np.count_nonzero(under[k])), round(float(np.linalg.norm(spots[k] - centre)), 6), k))
        if float(heights[under[best]].sum()) + height_m <= b.size[2]:
            return spots[best], True
        per_side += 1
        finer = drop_spots(b, long_m, short_m, per_side)
        if len(finer) == len(spots):  # no finer grid fits: the lowest pile it is
            return spots[best], True
        spots = finer


def diagonal_turn(long_m: float, short_m: float, bin_long_m: float, bin_short_m: float, margin_m: float = BIN_MARGIN_M) -> float | None:
    """The turn (radians from the bin's long side) at which an object ``long_m`` x ``short_m`` lies flat in a bin
    ``bin_long_m`` x ``bin_short_m`` with ``margin_m`` to its walls, leaving the most room; None if no turn does.
    Why: a bus bar 36 cm long does not go into a 30 cm bin square on, but along its diagonal (42 cm) it does."""
    turns = np.radians(np.arange(0.0, 90.01, 0.25))
    c, s = np.cos(turns), np.sin(turns)
    room = np.minimum(bin_long_m - 2 * margin_m - (long_m * c + short_m * s), bin_short_m - 2 * margin_m - (long_m * s + short_m * c))
    k = int(np.argmax(room))
    return float(turns[k]) if room[k] >= 0 else None


def drop_poses(motion, cell, robot: str, track, drop_fit_m: float, earlier: list[tuple[float, ...]] = ()) -> list[np.ndarray]:
    """Tool poses low over the robot's bin for the track's class, at the bin's ``drop_spot`` (``earlier``: where
    objects were dropped before): the object's long side along the bin's long side (or any quarter turn, if it
    fits either way and the bin has one spot for it); an object longer than the bin along a diagonal
    (``diagonal_turn``), over the bin's centre."""
    b = cell.bin_for(robot, track.object_class)
    sx, sy = track.footprint[2:4]
    bin_long = 0.0 if b.size[0] >= b.size[1] else np.pi / 2
    yaw = bin_long if track.grasp_tool_yaw is None else bin_long - (track.long_axis_yaw - track.grasp_tool_yaw)
    turn = diagonal_turn(max(sx, sy), min(sx, sy), max(b.size[:2]), min(b.size[:2])) if max(sx, sy) > max(b.size[:2]) else None
    if turn is not None:  # longer than the bin: along its diagonal, over its centre (either diagonal, either way round)
        point = np.array([b.center[0], b.center[1], b.size[2] + cell.drop_clearance_m])
        return [motion.tool_poses_down(robot, point, yaw + side * turn)[k] for side in (1, -1) for k in (0, 2)]
    if track.weighed:  # where it lies under the cup is not known: the bin's centre leaves the most room round it
        spot, several = np.asarray(b.center[:2], dtype=float), False
    else:
        spot, several = drop_spot(b, max(sx, sy), min(sx, sy), list(earlier), cell.robot(robot).base_xyz, track.height_m or 0.0)
    # release low over the bin (the cell's clearance above its walls) so nothing bounces out
    point = np.array([spot[0], spot[1], b.size[2] + cell.drop_clearance_m])
    poses = motion.tool_poses_down(robot, point, yaw)
    if not several and max(sx, sy) + drop_fit_m <= min(b.size[0], b.size[1]):
        return poses  # it fits either way round: any quarter turn
    return [poses[0], poses[2]]  # aligned, or turned half a turn


def check_detour(motion, robot: str, goal: str, goal_q: np.ndarray, duration: float, ratio: float, slack_s: float) -> None:
    """ConflictError (wait and plan again) if the others force a long way round, or a far-off goal, where
    the cell alone allows a straight move much shorter (more than ``ratio`` x + ``slack_s``)."""
    if goal in ("home", "park"):
        free_q = goal_q
    else:
        T = motion.scene.arms[robot].kin.tool_pose(goal_q)
        poses = motion.tool_poses_down(robot, T[:3, 3], math.atan2(T[1, 0], T[0, 0]))
        free_q = motion.unobstructed_goal(robot, poses, motion.start_q(robot))
    if free_q is None:
        return
    direct = motion.direct_duration(robot, free_q)
    if direct is not None and duration > ratio * direct + slack_s:
        # no wait-for edge: this wait is bounded (the caller stops checking after its detour wait) and any of
        # the others may be the one in the way
        raise ConflictError(f"{robot}: {goal}: the way round another robot takes {duration:.1f} s, the straight move {direct:.1f} s")
