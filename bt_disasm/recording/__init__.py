"""Episode recording to Rerun: one .rrd per episode, batched for speed, with a ready-made blueprint.

The names below are loaded on first use: the episode loop (``episode``) sends its data to a recorder process
(``process``) and never imports Rerun itself.
"""

from __future__ import annotations

import importlib
from typing import Any

_WHERE = {
    "STATUS_COLORS": ".blueprint", "make_blueprint": ".blueprint",
    "CameraFrame": ".frames", "Detection2D": ".frames", "Geometry": ".frames",
    "Recorder": ".recorder", "label_color": ".recorder",
    "RecorderProcess": ".process",
}

__all__ = sorted(_WHERE)


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(_WHERE[name], __name__), name)
