"""Coordination: who takes what, who waits for whom, and who gets out of the way.

Why a package of its own: these are the decisions a multi-robot cell lives or dies by, and they must hold on
any pack, cell and tree. Behaviours only request, poll and cancel; the rules live here as plain objects
(allocation policies, hold-offs, the wait-for graph, the stall watchdog) with one typed parameter set
(``CoordinationParams``), unit-tested without PyBullet.
"""

from .allocation import AllocationPolicy, Candidate, ClassPrecedence, PhysicalCost, RobotSite, policy_named
from .holdoffs import HoldOffs
from .params import CoordinationParams
from .service import Coordinator, YieldOrder
from .waitfor import WaitEdge, WaitForGraph
from .watchdog import StallWatchdog

__all__ = [
    "AllocationPolicy",
    "Candidate",
    "ClassPrecedence",
    "Coordinator",
    "CoordinationParams",
    "HoldOffs",
    "PhysicalCost",
    "RobotSite",
    "StallWatchdog",
    "WaitEdge",
    "WaitForGraph",
    "YieldOrder",
    "policy_named",
]
