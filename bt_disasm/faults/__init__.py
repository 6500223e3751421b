"""Fault injection: grasp failures, objects slipping off in transport, detection dropouts, pose noise and robots
that stop for good, seeded and logged, so that the trees' recovery can be shown and measured.

``FaultSpec`` (``spec``) is what to inject (``--faults`` or a cell's ``faults:`` block); ``FaultInjector``
(``injector``) decides when, with its own random streams, and logs each fault; ``runtime`` (imported on its
own: it needs the simulator's config) is where the simulator and the perception consult it and what each
fault does to the world. ``robots_down(report)`` gives the robots a report says went down.
"""

from .injector import FaultInjector, InjectedFault
from .spec import FaultSpec, FaultSpecError, RobotDown, merged


def robots_down(report: dict) -> set[str]:
    """The robots that went down during the run a report describes (empty without faults)."""
    return set(((report.get("faults") or {}).get("robots_down") or {}).keys())


__all__ = ["FaultInjector", "FaultSpec", "FaultSpecError", "InjectedFault", "RobotDown", "merged", "robots_down"]
