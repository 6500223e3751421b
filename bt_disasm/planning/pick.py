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

from .errors import ConflictError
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


def grasp_pose(track, T_above: np.ndarray, hover_m: float) -> np.ndarray:
    """The tool pose at the grasp: straight below ``T_above``, ``hover_m`` over the perceived top face."""
    T = np.array(T_above, dtype=float)
    T[2, 3] = track.grasp_point[2] + hover_m
    return T


def guard_height(track, unseen_margin_m: float) -> float:
    """The height above which a surface felt on the way down is not the target's: what perception saw of the
    target's top, plus a margin for its error (VacuumGrasp arms the gripper's guard with it)."""
    return float(track.top_z) + unseen_margin_m


def pregrasp_point(cell, track) -> np.ndarray:
    return track.grasp_point + np.array([0.0, 0.0, cell.approach_height_m])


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
    cx, cy, sx, sy, yaw = track.footprint
    rise = T_lift[2, 3] - T_grasp[2, 3]
    column = (cx, cy, sx, sy, yaw, track.top_z - HELD_DEPTH_M, track.top_z + rise)
    return [q_grasp, q_mid, q_lift], column


def drop_poses(motion, cell, robot: str, track, drop_fit_m: float) -> list[np.ndarray]:
    """Tool poses low over the robot's bin for the track's class: the object's long side along the bin's long
    side (or any quarter turn, if it fits either way)."""
    b = cell.bin_for(robot, track.object_class)
    # release low over the bin (the cell's clearance above its walls) so nothing bounces out
    point = np.array([b.center[0], b.center[1], b.size[2] + cell.drop_clearance_m])
    bin_long = 0.0 if b.size[0] >= b.size[1] else np.pi / 2
    yaw = bin_long if track.grasp_tool_yaw is None else bin_long - (track.long_axis_yaw - track.grasp_tool_yaw)
    poses = motion.tool_poses_down(robot, point, yaw)
    sx, sy = track.footprint[2:4]
    if max(sx, sy) + drop_fit_m <= min(b.size[0], b.size[1]):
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
