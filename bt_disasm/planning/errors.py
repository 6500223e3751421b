"""Planning errors, importable without pulling in OMPL."""

from __future__ import annotations


class MotionError(RuntimeError):
    """A motion could not be planned (no IK, no path, or no conflict-free start)."""


class ConflictError(MotionError):
    """No start time clears the other robots' commitments yet (they will move on: try again later).
    ``blockers``: the robots whose commitments or rests are in the way, where known."""

    def __init__(self, message: str, blockers: frozenset[str] = frozenset()):
        super().__init__(message)
        self.blockers = blockers


class BlockedError(MotionError):
    """No goal is free of the other robots (where they rest, what they hold, the corridors they claimed), though
    one is free of everything else: the way opens when they move on. ``blockers``: the fewest robots that
    stand in the way of one goal (the wait-for graph's edges)."""

    def __init__(self, message: str, blockers: frozenset[str] = frozenset()):
        super().__init__(message)
        self.blockers = blockers
