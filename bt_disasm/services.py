"""What behaviours are handed in ``setup(services=...)``: the world, its sensors and the shared services.

Why one container: py_trees passes setup kwargs to every node; a single typed object keeps the signature
stable as services are added, and tests can build one with fakes. The shared object list itself is not
reached through here by the nodes but through the blackboard (``/objects``), with declared access.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from .config import CellConfig, PackConfig
from .coordination import Coordinator, CoordinationParams
from .removals import RemovalLog
from .reservations import Reservations
from .worldmodel import TrayGate, WorldModel

if TYPE_CHECKING:
    from .faults import FaultInjector
    from .planning.motion import MotionService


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
    coordinator: Coordinator
    recorder: Any = None
    removals: RemovalLog = field(default_factory=RemovalLog)
    events: list[tuple[float, str, str]] = field(default_factory=list)  # (time, level, text)
    last_frames: dict[str, Any] = field(default_factory=dict)  # robot -> (image, detections), until recorded
    last_views: dict[str, Any] = field(default_factory=dict)  # robot -> its last look (perception.view.ImageView)
    faults: "FaultInjector | None" = None  # injected faults (None: a run without any)

    def __post_init__(self) -> None:
        # the world model refuses detections where nothing in this pack's tray can lie (worldmodel.TrayGate)
        if self.model.tray is None and isinstance(self.pack, PackConfig):
            self.model.tray = TrayGate.from_pack(self.pack)

    @property
    def params(self) -> CoordinationParams:
        return self.coordinator.params

    def log(self, level: str, text: str) -> None:
        self.events.append((self.world.time, level, text))

    def give_back(self, robot: str, t: float, zones: bool = True) -> None:
        """``robot`` gives back what it claimed for an attempt that ended: its claims on objects it does not
        hold, its pick corridor, and, with free hands, the attempt's removal record and (``zones``) its zones."""
        self.reservations.release_claims(robot, t)
        self.motion.scene.release(robot)
        if self.grippers[robot].held is None:
            if zones:
                self.reservations.release_zones(robot, t)
            self.removals.aborted(robot)
