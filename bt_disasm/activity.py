"""What each robot did when, in sim time: perceive, plan, move, grasp, drop, wait, idle, with object names.

Why sampled per tick: a robot's state is already fully determined by its committed motion (the controller's
segments, labelled by the node that committed them) and by where its tree stands (the deepest running
node); sampling both once per tick and merging equal neighbours gives the spans without any behaviour
reporting anything. Looks and plans take no sim time (unless ``--charge-compute``); they are kept as
instants with their measured wall time, and drawn with a minimum width.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

KINDS = ("perceive", "plan", "move", "grasp", "drop", "wait", "idle")
#: one colour per kind (RGBA), in the Rerun activity view and the --gantt picture alike
ACTIVITY_COLORS: dict[str, int] = {
    "perceive": 0x9B59B6FF,
    "plan": 0xF39C12FF,
    "move": 0x3D8BFFFF,
    "grasp": 0x2ECC71FF,
    "drop": 0xE74C3CFF,
    "wait": 0xF1C40FFF,
    "idle": 0xBDC3C7FF,
}
#: segment labels committed by VacuumGrasp: the arm moves, but to take the object, not to travel
GRASP_LABELS = frozenset({"approach", "lift", "twist", "retreat"})
#: the deepest running node's type -> what a robot at rest is doing
AT_REST = {"Drop": "drop", "VacuumGrasp": "grasp", "Perceive": "perceive"}


@dataclass
class Span:
    robot: str
    kind: str  # one of KINDS
    t0: float  # sim time
    t1: float
    object: str | None = None
    wall_s: float | None = None  # compute instants: their measured wall time


class ActivityLog:
    """Collects spans for one episode. ``sample`` once per tick (before the physics step), ``instant`` for
    each look and plan; ``spans()`` at the end."""

    def __init__(self, robots: list[str]):
        self.robots = list(robots)
        self._open: dict[str, list] = {}  # robot -> [kind, t0, record, t1]
        self._spans: list[tuple[str, str, float, float, Any]] = []
        self._instants: list[tuple[str, str, float, float, Any]] = []

    def sample(self, t: float, dt: float, robot: str, segment_label: str | None, running: bool, tip_type: str | None, record: Any) -> None:
        """Robot ``robot`` during [t, t + dt]: moving along a segment labelled ``segment_label`` (None: at
        rest), its worker running or not, its deepest running node's type, the removal it works on."""
        if segment_label is not None:
            kind = "grasp" if segment_label in GRASP_LABELS else "move"
        elif not running:
            kind = "idle"
        else:
            kind = AT_REST.get(tip_type or "", "wait")
        cur = self._open.get(robot)
        if cur is not None and cur[0] == kind and cur[2] is record and abs(cur[3] - t) < 1e-6:
            cur[3] = t + dt
            return
        if cur is not None:
            self._spans.append((robot, cur[0], cur[1], cur[3], cur[2]))
        self._open[robot] = [kind, t, record, t + dt]

    def instant(self, robot: str, kind: str, t: float, wall_s: float, record: Any, sim_s: float = 0.0) -> None:
        """A look or a plan at sim time ``t`` that took ``wall_s`` of compute (``sim_s`` of sim time when the
        compute is charged to the clock)."""
        last = self._instants[-1] if self._instants else None
        if last is not None and last[0] == robot and last[1] == kind and abs(last[2] - t) < 1e-9 and last[4] is record:
            # several queries in one tick (IK, then the plan, then its timing): one instant
            self._instants[-1] = (robot, kind, last[2], last[3] + sim_s, record, last[5] + wall_s)
            return
        self._instants.append((robot, kind, t, t + sim_s, record, wall_s))

    def spans(self, kept: list | None = None) -> list[Span]:
        """The spans so far. ``kept``: the removal records that count (the removal log's); an attempt given up
        before its drop is named ``class#track (given up)``."""
        for robot, cur in self._open.items():
            self._spans.append((robot, cur[0], cur[1], cur[3], cur[2]))
        self._open = {}
        ids = None if kept is None else {id(r) for r in kept}
        out = [Span(r, k, round(t0, 3), round(t1, 3), _name(rec, ids)) for r, k, t0, t1, rec in self._spans]
        out += [Span(r, k, round(t0, 3), round(t1, 3), _name(rec, ids), round(w, 4)) for r, k, t0, t1, rec, w in self._instants]
        out.sort(key=lambda s: (self.robots.index(s.robot) if s.robot in self.robots else 99, s.t0, KINDS.index(s.kind)))
        return out

    def report(self, kept: list | None = None) -> list[dict]:
        return [asdict(s) for s in self.spans(kept)]


def _name(record: Any, kept: set[int] | None = None) -> str | None:
    """The object a removal record is about: its name once grasped (records are filled in as the removal
    goes on, so early spans get it too), else the class and track it was claimed as."""
    if record is None:
        return None
    if kept is not None and id(record) not in kept:
        return f"{record.object_class}#{record.track_id} (given up)"
    if getattr(record, "name", None):
        return record.name
    return f"{record.object_class}#{record.track_id}"


def active_label(controller: Any, t: float) -> str | None:
    """The label of the segment ``controller`` executes at ``t`` (None when at rest)."""
    for seg in controller.segments:
        if seg.start <= t < seg.end:
            return seg.label or "move"
    return None


def summarize(spans: list[dict]) -> dict[str, dict[str, float]]:
    """Seconds of sim time per robot and kind (instants count their sim duration, usually 0)."""
    out: dict[str, dict[str, float]] = {}
    for s in spans:
        d = out.setdefault(s["robot"], dict.fromkeys(KINDS, 0.0))
        d[s["kind"]] = round(d[s["kind"]] + s["t1"] - s["t0"], 3)
    return out
