"""Episode recording to Rerun: one .rrd per episode, batched for speed, with a ready-made blueprint."""

from .blueprint import STATUS_COLORS, make_blueprint
from .recorder import CameraFrame, Detection2D, Geometry, Recorder, label_color

__all__ = ["STATUS_COLORS", "CameraFrame", "Detection2D", "Geometry", "Recorder", "label_color", "make_blueprint"]
