"""Planning errors, importable without pulling in OMPL."""


class MotionError(RuntimeError):
    """A motion could not be planned (no IK, no path, or no conflict-free start)."""


class ConflictError(MotionError):
    """No start time clears the other robots' commitments yet (they will move on: try again later)."""
