"""Allocation: which of the known objects a robot may take now, best first.

Why policies as objects: the paper's rule (strict class precedence, then distance) and ours (a physical cost:
distance, leaving a target to a robot much nearer to it, keeping out of what the others are picking) are two
answers to one question; a tree names one (``precedence``), a cell file tunes its weights, and both are
tested here on plain tracks without a simulator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Iterable, Protocol

import numpy as np

from bt_disasm.worldmodel import Track, TrackState

from .holdoffs import HoldOffs
from .params import CoordinationParams

SHOULDER_Z_M = 0.1273  # the UR10's shoulder above its base (config.reach_report measures from there too)


@dataclass(frozen=True)
class RobotSite:
    """What allocation knows of a robot: where it stands and which classes it has a bin for."""

    name: str
    base_xyz: tuple[float, float, float]
    bin_classes: frozenset[str]

    @property
    def shoulder(self) -> np.ndarray:
        x, y, z = self.base_xyz
        return np.array([x, y, z + SHOULDER_Z_M])


@dataclass(frozen=True)
class Candidate:
    track: Track
    cost: float


class AllocationPolicy(Protocol):
    name: str

    def admits(self, track: Track, active: list[Track], priority: dict[str, int]) -> bool:
        """May ``track`` be taken at all while ``active`` are in the pack?"""

    def cost(self, track: Track, me: RobotSite, others: list[RobotSite], busy_at: list[np.ndarray], priority: dict[str, int]) -> float:
        """Lower is better."""


@dataclass(frozen=True)
class ClassPrecedence:
    """The paper's rule: nothing of a lower class while a higher one remains; then nearest first."""

    name: str = "class"

    def admits(self, track: Track, active: list[Track], priority: dict[str, int]) -> bool:
        top = min(priority.get(t.object_class, len(priority)) for t in active)
        return priority.get(track.object_class, len(priority)) == top

    def cost(self, track, me, others, busy_at, priority) -> float:
        return math.dist(track.grasp_point, me.base_xyz)


@dataclass(frozen=True)
class PhysicalCost:
    """Any uncovered object, by distance from the base, plus ``class_step_m`` per class of priority, plus
    ``yield_weight`` per metre another robot (with a bin for the class) is nearer (so robots keep to their side
    and none idles while reachable work remains), plus ``crowd_weight`` per metre a target lies inside
    ``crowd_radius_m`` of what another robot is picking (arms side by side over neighbouring stacks block each
    other)."""

    yield_weight: float = 0.5
    crowd_radius_m: float = 0.35
    crowd_weight: float = 1.0
    class_step_m: float = 0.0
    name: str = "physical"

    @classmethod
    def from_params(cls, p: CoordinationParams, class_step_m: float | None = None) -> PhysicalCost:
        step = p.class_step_m if class_step_m is None else class_step_m
        return cls(p.yield_weight, p.crowd_radius_m, p.crowd_weight, step)

    def admits(self, track, active, priority) -> bool:
        return True

    def cost(self, track, me, others, busy_at, priority) -> float:
        mine = math.dist(track.grasp_point, me.base_xyz)
        nearest_other = min(
            (math.dist(track.grasp_point, o.base_xyz) for o in others if track.object_class in o.bin_classes), default=math.inf
        )
        crowd = sum(max(0.0, self.crowd_radius_m - math.dist(track.grasp_point[:2], p)) for p in busy_at)
        prio = priority.get(track.object_class, len(priority))
        return prio * self.class_step_m + mine + self.yield_weight * max(0.0, mine - nearest_other) + self.crowd_weight * crowd


POLICIES = ("class", "physical")


def policy_named(name: str, params: CoordinationParams, class_step_m: float | None = None) -> AllocationPolicy:
    if name == "class":
        return ClassPrecedence()
    if name == "physical":
        return PhysicalCost.from_params(params, class_step_m)
    raise ValueError(f"precedence '{name}' should be one of {', '.join(POLICIES)}")


def rank_candidates(
    me: RobotSite,
    others: Iterable[RobotSite],
    active: list[Track],
    classes: Iterable[str],
    policy: AllocationPolicy,
    holdoffs: HoldOffs,
    now: float,
    covered: Callable[[Track], bool],
    reach_m: float,
    include_blocked: bool = False,
) -> list[Candidate]:
    """The targets ``me`` may take now, best first (``include_blocked``: also those only other robots are in
    the way of); last, those the others were in the way of when last tried and still are (``HoldOffs.is_stuck``).
    Never one another robot has claimed or holds (or perhaps a view of it), one seen only in part or before what
    lay on it was lifted, one under another, one out of reach, or one of a class ``me`` has no bin for."""
    if not active:
        return []
    others = list(others)
    priority = {c: i for i, c in enumerate(classes)}
    busy_at = [t.grasp_point[:2] for t in active if t.state in (TrackState.CLAIMED, TrackState.GRASPED) and t.owner != me.name]
    theirs = {t.id for t in active if t.state == TrackState.CLAIMED and t.owner != me.name}
    shoulder = me.shoulder
    # what gates the policy (the paper's "nothing of a lower class while a higher one remains"): not what no
    # robot can take (out of every reach, no bin for it, or every robot with a bin just failed to reach it: a
    # "screw" seen where none can be would hold the whole line for ever)
    sites = [me, *others]

    def someone_may_take(t: Track) -> bool:
        return any(
            t.object_class in r.bin_classes
            and np.linalg.norm(t.grasp_point - r.shoulder) <= reach_m
            and not holdoffs.is_unreachable(r.name, t.id, now)
            and not holdoffs.is_given_up(r.name, t.id)
            for r in sites
        )

    gate = [t for t in active if someone_may_take(t)] or active
    out = []
    for t in active:
        if t.state != TrackState.DETECTED or not policy.admits(t, gate, priority):
            continue
        if t.maybe_same & theirs:
            continue  # perhaps the object another robot has claimed, seen in part by another view
        if holdoffs.is_unreachable(me.name, t.id, now):
            continue  # this robot just failed to reach it: try the next best one
        if holdoffs.is_held_by_down(me.name, t.id):
            continue  # only robots that went down stand in its way
        if holdoffs.is_given_up(me.name, t.id):
            continue  # failed from home again and again: not before something is removed
        if not include_blocked and holdoffs.is_blocked(me.name, t.id, now):
            continue  # other robots are in the way: try another one meanwhile
        if t.occluded or t.stale or t.provisional:
            continue  # seen in part behind an arm or once from a passing pose, or before what lay on it was lifted away: look again first
        if t.object_class not in me.bin_classes:
            continue  # nowhere to put it: a robot with a bin for that class will take it
        if np.linalg.norm(t.grasp_point - shoulder) > reach_m or covered(t):
            continue
        out.append(Candidate(t, round(policy.cost(t, me, others, busy_at, priority), 9)))
    # a target the others stood in the way of, none of whom has moved since, after every other one
    out.sort(key=lambda c: (holdoffs.is_stuck(me.name, c.track.id), c.cost, c.track.id))
    return out
