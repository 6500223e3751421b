"""Is another run recording to this path right now? The recorder holds an advisory lock on its ``.part`` file
for as long as it writes it.

Why: two runs given the same ``--rrd`` (two terminals, both on the default ``runs/latest.rrd``) shared one
``.part`` file. The second deleted the first's while it was being written, and the first run ended with "the
recording could not be closed". Now the second run is refused before it starts, and the first keeps its file.
A ``.part`` that nobody holds is an interrupted run's, and a new run replaces it as before.
"""

from __future__ import annotations

from pathlib import Path
from typing import IO

try:
    import fcntl
except ImportError:  # not POSIX: no check, as before
    fcntl = None  # type: ignore[assignment]


def partial_path(path: Path) -> Path:
    """Where a recording to ``path`` is written until it is closed."""
    return path.with_name(path.name + ".part")


def hold(partial: Path) -> IO[bytes] | None:
    """Take the lock on ``partial`` (an existing file) for this writer; closing the returned file releases it."""
    if fcntl is None:
        return None
    f = open(partial, "rb")
    fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    return f


def in_use(path: Path) -> bool:
    """Does a live recorder hold the ``.part`` of a recording to ``path``?"""
    partial = partial_path(path)
    if fcntl is None or not partial.exists():
        return False
    try:
        hold(partial).close()  # taken and released at once: nobody holds it
    except BlockingIOError:
        return True
    except OSError:
        return False
    return False
