"""Planning errors, importable without pulling in OMPL."""


class MotionError(RuntimeError):
    """A motion could not be planned (no IK, no path, or no conflict-free start)."""


class ConflictError(MotionError):
    """No start time clears the other robots' commitments yet (they will move on: try again later)."""


class BlockedError(MotionError):
    """No goal is free of the other robots (where they rest, what they hold, the corridors they claimed), though
    one is free of everything else: the way opens when they move on."""
