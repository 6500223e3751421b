"""Planning errors, importable without pulling in OMPL."""


class MotionError(RuntimeError):
    """A motion could not be planned (no IK, no path, or no conflict-free start)."""
