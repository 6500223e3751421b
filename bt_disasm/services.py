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
    # (robot, track id) -> sim time until which that robot does not try that target again (it found no way
    # to reach it: another arm rests over it, or its neighbours block every approach)
    unreachable: dict[tuple[str, int], float] = field(default_factory=dict)

    def log(self, level: str, text: str) -> None:
        self.events.append((self.world.time, level, text))
