"""What behaviours are handed in ``setup(services=...)``: the world, its sensors and the shared models.

Why one container: py_trees passes setup kwargs to every node; a single typed object keeps the signature
stable as services are added, and tests can build one with fakes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from .config import CellConfig, PackConfig
from .reservations import Reservations
from .worldmodel import WorldModel

if TYPE_CHECKING:
    from .planning.motion import MotionService


@dataclass
class ObjectRecord:
    """One removal, for the paper-style per-object table."""

    track_id: int
    object_class: str
    robot: str
    t_start: float
    name: str | None = None
    t_grasp: float | None = None
    t_drop: float | None = None
    t_end: float | None = None
    path_length_m: float = 0.0


@dataclass
class Services:
    world: Any  # bt_disasm.sim.world.World
    cell: CellConfig
    pack: PackConfig
    model: WorldModel
    motion: "MotionService"
    reservations: Reservations
    cameras: dict[str, Any]
    grippers: dict[str, Any]
    perception: Any
    recorder: Any = None
    records: list[ObjectRecord] = field(default_factory=list)
    current: dict[str, ObjectRecord] = field(default_factory=dict)  # robot -> record being worked on
    events: list[tuple[float, str, str]] = field(default_factory=list)  # (time, level, text)
    last_frames: dict[str, Any] = field(default_factory=dict)  # robot -> (image, detections)
    # (robot, track id) -> sim time until which that robot does not try that target again: ``unreachable``
    # when it found no way to reach it, ``blocked`` when only other robots were in the way (they move on, so
    # it is still work in sight: the robot waits where it is instead of going home to look for more)
    unreachable: dict[tuple[str, int], float] = field(default_factory=dict)
    blocked: dict[tuple[str, int], float] = field(default_factory=dict)

    def hold_off(self, robot: str, track_id: int, seconds: float, blocked: bool) -> None:
        """Leave ``track_id`` to others (or to later) for ``seconds``; expired entries are dropped."""
        now = self.world.time
        for table in (self.unreachable, self.blocked):
            for key in [k for k, until in table.items() if until <= now]:
                del table[key]
        (self.blocked if blocked else self.unreachable)[(robot, track_id)] = now + seconds

    def log(self, level: str, text: str) -> None:
        self.events.append((self.world.time, level, text))
