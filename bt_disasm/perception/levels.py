"""Tray levels: where a learned detection's lowest plausible top is measured from.

Why a module of its own: the executor hands the levels of the pack's tray to the learned perception, which is
built at the first look (``perception.lazy``); this must not import the network's dependencies to do so.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TrayLevels:
    """World heights of a tray's floor and rim: what the lowest plausible top of each class is measured from.

    Why: the limits are measured on training images, whose trays all stood on the table with the same walls. Taken
    as world heights, a tray 9 cm tall instead of 12 put its cover below the lowest cover ever seen, every look
    dropped it, and the run ended at t = 0 with nothing removed. A cover lies on the rim, whatever the tray's
    height (``RIM_CLASSES``); everything else lies on the floor, however high that stands."""

    floor_z: float
    rim_z: float

    @classmethod
    def of_pack(cls, pack) -> TrayLevels:
        """The levels of a :class:`bt_disasm.config.PackConfig`'s tray."""
        return cls(pack.origin[2] + pack.tray.floor, pack.tray_top_z)

    def reference(self, cls: str) -> float:
        return self.rim_z if cls in RIM_CLASSES else self.floor_z


RIM_CLASSES = frozenset({"battery_top"})
# the tray of every image the shipped constants (and any without ``calibration_tray``) were measured on: the
# shipped pack's and every generated pack's, on the table
CALIBRATION_TRAY = TrayLevels(0.01, 0.12)


def height_limits(min_top_z: dict[str, float], calibration: TrayLevels, tray: TrayLevels | None) -> dict[str, float]:
    """``min_top_z`` (world heights over the ``calibration`` tray) carried over to ``tray``: each class's limit
    keeps its height above its reference (floor or rim). Unchanged, to the bit, where the levels agree."""
    if tray is None or tray == calibration:
        return dict(min_top_z)
    return {c: z + (tray.reference(c) - calibration.reference(c)) for c, z in min_top_z.items()}
