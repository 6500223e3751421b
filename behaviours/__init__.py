"""The reusable py_trees behaviours of bt_disasm (import path ``bt_disasm.behaviours``).

Importing this package registers every node type (py_trees.ports registers PortsMixin subclasses by class
name); ``registry()`` returns the tag -> class map the tree loader validates against.
"""

from __future__ import annotations

from .base import DisasmBehaviour
from .drop import Drop
from .faults import GraspSealFailed, RobotDown
from .perceive import Perceive
from .plan_move import PlanMove
from .rank_targets import AwaitLook, RankTargets, TargetKnown
from .reserve_zone import ReserveZone
from .utility import AwaitRelease, ClearOfPack, Holding, ReleaseReservations, SeesAwaited, WaitSim, WorkRemains, YieldRequested
from .vacuum_grasp import VacuumGrasp

BEHAVIOURS = (
    Perceive, RankTargets, ReserveZone, PlanMove, VacuumGrasp, Drop, WaitSim, ReleaseReservations, WorkRemains, Holding, TargetKnown, AwaitLook, ClearOfPack,
    YieldRequested, AwaitRelease, RobotDown, GraspSealFailed, SeesAwaited,
)


def registry() -> dict[str, type]:
    return {cls.__name__: cls for cls in BEHAVIOURS}


__all__ = ["DisasmBehaviour", "registry", *(c.__name__ for c in BEHAVIOURS)]
