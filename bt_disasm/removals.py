"""The removal log: one record per object a robot took, from its claim to its return, for the paper-style
per-object tables.

Why a service: five behaviours used to edit the same records dict; now they report what happened
(``started``, ``grasped``, ``dropped``, ``home``, ``aborted``) and the log keeps the bookkeeping in one place.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class ObjectRecord:
    """One removal, for the paper-style per-object table."""

    track_id: int
    object_class: str
    robot: str
    t_start: float
    name: str | None = None
    t_grasp: float | None = None
    t_lifted: float | None = None  # when the lift (and twist) out of the pack end: what lay under it may be picked from then
    t_drop: float | None = None
    t_end: float | None = None
    path_length_m: float = 0.0
    drop_xy: tuple[float, float] | None = None  # where the tool released it (world x, y)
    drop_height_m: float | None = None  # how tall the object is (WorldModel's estimate when it was lifted)


@dataclass
class RemovalLog:
    records: list[ObjectRecord] = field(default_factory=list)
    _current: dict[str, ObjectRecord] = field(default_factory=dict)  # robot -> record being worked on

    def current(self, robot: str) -> ObjectRecord | None:
        return self._current.get(robot)

    def started(self, robot: str, track_id: int, object_class: str, t: float) -> None:
        """``robot`` claimed ``track_id``; a second claim of the same target goes on with the same record."""
        cur = self._current.get(robot)
        if cur is not None and cur.track_id == track_id:
            return
        rec = ObjectRecord(track_id=track_id, object_class=object_class, robot=robot, t_start=t)
        self._current[robot] = rec
        self.records.append(rec)

    def approached(self, robot: str, track_id: int, object_class: str, t: float) -> None:
        """``robot`` sets out for ``track_id`` (its move above it, or its grasp): a removal starts here unless one
        is under way (claimed, not yet dropped). Why: a tree without ReserveZone claims nothing, and its runs
        reported every object removed by nobody, with a makespan of 0 s."""
        cur = self._current.get(robot)
        if cur is None or cur.t_drop is not None:
            self.started(robot, track_id, object_class, t)

    def grasped(self, robot: str, name: str, t: float, object_class: str | None = None) -> None:
        """``robot`` holds ``name``; ``object_class``: the class it holds it as (its weight may have changed
        the class it was claimed as)."""
        rec = self._current.get(robot)
        if rec is not None:
            rec.name, rec.t_grasp = name, t
            rec.object_class = object_class or rec.object_class

    def lifted(self, robot: str, t: float) -> None:
        """``robot``'s lift (and twist) out of the pack, committed after its grasp, ends at ``t``."""
        rec = self._current.get(robot)
        if rec is not None and rec.t_grasp is not None:
            rec.t_lifted = t

    def dropped(self, robot: str, t: float, xy: tuple[float, float] | None = None, height_m: float | None = None) -> None:
        rec = self._current.get(robot)
        if rec is not None:
            rec.t_drop, rec.drop_xy, rec.drop_height_m = t, xy, height_m

    def drop_points(self) -> list[tuple[float, float, float]]:
        """Where every object so far was released (world x, y) and how tall it is (0 if unknown): the bins'
        fill, for the next drop's spot."""
        return [(*r.drop_xy, r.drop_height_m or 0.0) for r in self.records if r.drop_xy is not None]

    def home(self, robot: str, t: float) -> None:
        """Back home: a removal dropped and not ended yet ends here."""
        rec = self._current.get(robot)
        if rec is not None and rec.t_drop is not None and rec.t_end is None:
            rec.t_end = t

    def aborted(self, robot: str) -> None:
        """An attempt given up before anything was dropped is not a removal."""
        rec = self._current.get(robot)
        if rec is not None and rec.t_drop is None:
            self.records.remove(rec)
            del self._current[robot]

    def travelled(self, robot: str, metres: float) -> None:
        rec = self._current.get(robot)
        if rec is not None:
            rec.path_length_m += metres

    def by_name(self) -> dict[str, ObjectRecord]:
        return {r.name: r for r in self.records if r.name}
