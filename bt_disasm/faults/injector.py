"""The seeded fault injector: decides, at the points where the simulator asks, whether a fault happens, and
keeps the log of every fault injected (time, robot, object, and at the end whether it was recovered).

Why its own random streams (one per kind of fault, from the episode seed): a run without faults draws nothing
and is bit-identical to one made before faults existed, and turning one kind of fault on does not change
when the others strike. Nothing here touches PyBullet: the simulator side (``bt_disasm.faults.runtime``) acts.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .spec import FaultSpec

KINDS = ("grasp", "slip", "detect", "robot_down")
_STREAM = {"grasp": 1, "slip": 2, "detect": 3, "noise": 4, "robot_down": 5}


@dataclass
class InjectedFault:
    kind: str  # grasp | slip | detect | robot_down
    t: float
    robot: str
    object: str | None  # the simulator's object (ground truth, for the report only)
    detail: str = ""
    outcome: str | None = None  # recovered | not recovered (filled in at the end of the run)

    def to_dict(self) -> dict:
        return {"kind": self.kind, "t": round(self.t, 3), "robot": self.robot, "object": self.object, "detail": self.detail, "outcome": self.outcome}

    def __str__(self) -> str:
        what = f" {self.object}" if self.object else ""
        return f"fault: {self.kind} {self.robot}{what}" + (f" ({self.detail})" if self.detail else "")


@dataclass
class PendingSlip:
    robot: str
    object: str
    not_before: float  # sim time from which it may slip (drawn when it was grasped)


@dataclass
class FaultInjector:
    spec: FaultSpec
    seed: int = 0
    injected: list[InjectedFault] = field(default_factory=list)
    down: dict[str, float] = field(default_factory=dict)  # robot -> when it went down
    noisy_detections: int = 0
    pending_slips: dict[str, PendingSlip] = field(default_factory=dict)  # robot -> its held object's slip

    def __post_init__(self) -> None:
        base = self.spec.seed if self.spec.seed is not None else self.seed
        self._rng = {k: np.random.default_rng([int(base), 0xFA17, v]) for k, v in _STREAM.items()}
        # when each robot goes down is drawn once, up front
        self.down_at: dict[str, float] = {}
        for d in self.spec.robot_down:
            t = d.t_s if d.t_max_s is None else float(self._rng["robot_down"].uniform(d.t_s, d.t_max_s))
            self.down_at[d.robot] = t

    @property
    def active(self) -> bool:
        return self.spec.active

    def is_down(self, robot: str) -> bool:
        return robot in self.down

    # ------------------------------------------------------------------ decisions (the simulator asks)
    def grasp_fails(self, robot: str, obj: str, t: float) -> bool:
        """A grasp that would hold: does the vacuum fail to seal this time?"""
        if not self.spec.grasp or self._rng["grasp"].random() >= self.spec.grasp:
            return False
        self.injected.append(InjectedFault("grasp", t, robot, obj, "the vacuum did not seal"))
        return True

    def grasped(self, robot: str, obj: str, t: float) -> None:
        """``robot`` holds ``obj`` now: draw whether (and from when) it slips off on the way out."""
        self.pending_slips.pop(robot, None)
        if not self.spec.slip or self._rng["slip"].random() >= self.spec.slip:
            return
        self.pending_slips[robot] = PendingSlip(robot, obj, t + float(self._rng["slip"].uniform(0.3, 1.5)))

    def slipped(self, robot: str, t: float, where: str) -> InjectedFault | None:
        s = self.pending_slips.pop(robot, None)
        if s is None:
            return None
        f = InjectedFault("slip", t, robot, s.object, f"fell off the cup {where}")
        self.injected.append(f)
        return f

    def drops_detection(self) -> bool:
        return bool(self.spec.detect) and self._rng["detect"].random() < self.spec.detect

    def noise_xy_m(self) -> np.ndarray:
        """A horizontal grasp-point error (metres), clipped at three standard deviations."""
        s = self.spec.noise_mm / 1000.0
        self.noisy_detections += 1
        return np.clip(self._rng["noise"].normal(0.0, s, 2), -3 * s, 3 * s)

    def due_down(self, t: float) -> list[str]:
        """Robots whose time to go down has come (each once)."""
        due = [r for r, when in self.down_at.items() if r not in self.down and t >= when]
        for r in due:
            self.down[r] = t
        return due

    def record(self, kind: str, t: float, robot: str, obj: str | None, detail: str = "") -> InjectedFault:
        f = InjectedFault(kind, t, robot, obj, detail)
        self.injected.append(f)
        return f

    # ------------------------------------------------------------------ the end of the run
    def summary(self) -> dict:
        """Per kind: how many were injected and how many recovered (outcomes must be filled in)."""
        out = {}
        for k in KINDS:
            fs = [f for f in self.injected if f.kind == k]
            out[k] = {"injected": len(fs), "recovered": sum(1 for f in fs if f.outcome == "recovered")}
        return out
