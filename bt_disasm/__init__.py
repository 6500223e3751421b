"""bt_disasm: multi-robot disassembly with behaviour trees (py_trees, PyBullet, OMPL, Rerun)."""

from __future__ import annotations

__version__ = "0.1.0"

from . import walltime as _walltime  # noqa: E402,F401  (first: its clock marks the start of start-up)


# PyBullet prints a banner to stderr when first imported; import it once, quietly, before anything else
# does (see bt_disasm.sim._pybullet).
from .sim import _pybullet as _quiet_pybullet  # noqa: E402,F401
