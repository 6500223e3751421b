"""PyBullet, imported without its banner.

Why: the C extension prints ``pybullet build time: ...`` to file descriptor 2 when it is first imported,
so every ``bt-disasm`` command (and every program using bt_disasm) would start with a line of noise on
stderr. Python-level redirection cannot catch a C ``fprintf``; pointing fd 2 at /dev/null for the
duration of the import can. Import ``p`` from here instead of ``import pybullet``; ``bt_disasm`` imports
this module first, so any later plain ``import pybullet`` finds it loaded and stays quiet too.
"""

from __future__ import annotations

import os
import sys
from types import ModuleType


def _import_quietly() -> ModuleType:
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (AttributeError, OSError, ValueError):  # no usable fd 2 (embedded interpreters): just import
        import pybullet

        return pybullet
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return pybullet


p = pybullet = _import_quietly()

__all__ = ["p", "pybullet"]
