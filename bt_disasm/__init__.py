"""bt_disasm: multi-robot disassembly with behaviour trees (py_trees, PyBullet, OMPL, Rerun)."""

from __future__ import annotations

import os
import sys

__version__ = "0.1.0"


def _import_pybullet_quietly() -> None:
    """PyBullet prints its build time to the C-level stdout on import; keep users' output (reports, tables)
    clean by importing it once with fd 1 pointed at /dev/null (on a terminal; when stdout is a pipe the
    extension's own stdio buffer still flushes the line at exit)."""
    if "pybullet" in sys.modules:
        return
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):
        import pybullet  # noqa: F401
        return
    sys.stdout.flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        import pybullet  # noqa: F401
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)


_import_pybullet_quietly()
