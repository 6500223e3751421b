"""Per-robot motion controller: the queue of committed trajectories, sampled in sim time.

Why explicit commitments: the coordination layer checks a new trajectory against what every other robot
has *committed* to do (time-aware conflict check), so a robot's future must be a queryable function of time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Segment:
    start: float  # sim time at which the trajectory starts
    traj: object  # bt_disasm.planning.trajectory.Trajectory (duration, sample, sample_many)
    label: str = ""
    aborted: bool = False  # cut short by a protective stop

    @property
    def end(self) -> float:
        return self.start + float(self.traj.duration)


class MotionController:
    """Holds committed segments; between and after segments the arm holds its last position."""

    def __init__(self, q0):
        self.q_rest = np.asarray(q0, dtype=float).copy()
        self.segments: list[Segment] = []
        self.rest_since = 0.0

    def commit(self, start: float, traj, label: str = "") -> Segment:
        if self.segments and start < self.segments[-1].end - 1e-9:
            raise ValueError("a new segment must start after the last committed one ends")
        seg = Segment(start, traj, label)
        self.segments.append(seg)
        return seg

    @property
    def busy_until(self) -> float:
        return self.segments[-1].end if self.segments else self.rest_since

    @property
    def final_q(self) -> np.ndarray:
        """Where the arm will rest once everything committed has run."""
        return np.asarray(self.segments[-1].traj.positions[-1], dtype=float) if self.segments else self.q_rest

    def q_at(self, t: float) -> np.ndarray:
        self._retire(t)
        for seg in self.segments:
            if t < seg.start:
                return self.q_rest
            if t <= seg.end:
                return np.asarray(seg.traj.sample(t - seg.start), dtype=float)
        return self.q_rest

    def q_many(self, ts: np.ndarray) -> np.ndarray:
        """Positions at many (future) times, for conflict checks; does not retire anything."""
        out = np.repeat(self.q_rest[None, :], len(ts), axis=0)
        prev_end_q = self.q_rest
        last_end = -np.inf
        for seg in self.segments:
            m_hold = (ts >= last_end) & (ts < seg.start)
            out[m_hold] = prev_end_q
            m = (ts >= seg.start) & (ts <= seg.end)
            if m.any():
                out[m] = seg.traj.sample_many(ts[m] - seg.start)
            prev_end_q = np.asarray(seg.traj.positions[-1], dtype=float)
            last_end = seg.end
        out[ts > last_end] = prev_end_q
        return out

    def _retire(self, t: float) -> None:
        while self.segments and t > self.segments[0].end:
            seg = self.segments.pop(0)
            self.q_rest = np.asarray(seg.traj.positions[-1], dtype=float)
            self.rest_since = seg.end

    def moving_at(self, t: float) -> bool:
        return any(seg.start <= t < seg.end for seg in self.segments)

    def truncate(self, t: float, q: np.ndarray) -> None:
        """Stop now (contact, protective stop): drop the rest of the commitments and hold ``q``."""
        for seg in self.segments:
            if seg.end > t:
                seg.aborted = True
        self.segments = []
        self.q_rest = np.asarray(q, dtype=float).copy()
        self.rest_since = t
