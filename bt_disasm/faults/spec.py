"""What faults to inject: ``grasp=P,slip=P,detect=P,noise=MM,robot_down=NAME@T`` (the ``--faults`` option) or a
cell file's ``faults:`` block, as one typed, checked value.

Why a spec apart from the injector: the command line and the cell file must mean the same thing and be refused
the same way (unknown names with a did-you-mean, probabilities outside [0, 1]) before any world is built.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, fields
from typing import Any


class FaultSpecError(ValueError):
    """A fault description that cannot be used; the message says which part and why."""


@dataclass(frozen=True)
class RobotDown:
    """``robot`` stops for good at sim time ``t_s``; ``t_max_s`` set: at a time drawn in [t_s, t_max_s]."""

    robot: str
    t_s: float
    t_max_s: float | None = None

    def __str__(self) -> str:
        return f"{self.robot}@{self.t_s:g}" + (f"-{self.t_max_s:g}" if self.t_max_s is not None else "")


@dataclass(frozen=True)
class FaultSpec:
    grasp: float = 0.0  # a grasp that would hold fails (the cup felt the object, the vacuum did not seal)
    slip: float = 0.0  # a held object slips off on its way out of the pack and lies where it fell
    detect: float = 0.0  # an object in view is missed by one look (per object, per look)
    noise_mm: float = 0.0  # standard deviation of the horizontal error of every detected grasp point
    robot_down: tuple[RobotDown, ...] = ()
    seed: int | None = None  # the faults' own random stream (None: the episode's seed)

    PROBABILITIES = ("grasp", "slip", "detect")

    def __post_init__(self) -> None:
        for name in self.PROBABILITIES:
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0.0 <= v <= 1.0:
                raise FaultSpecError(f"{name} should be a probability in [0, 1], got {v!r}")
        if isinstance(self.noise_mm, bool) or not isinstance(self.noise_mm, (int, float)) or not math.isfinite(self.noise_mm) or not 0 <= self.noise_mm <= 50:
            raise FaultSpecError(f"noise should be a standard deviation in millimetres in [0, 50], got {self.noise_mm!r}")
        names = [d.robot for d in self.robot_down]
        if len(set(names)) != len(names):
            raise FaultSpecError(f"robot_down names a robot twice ({', '.join(names)})")

    @property
    def active(self) -> bool:
        return bool(self.grasp or self.slip or self.detect or self.noise_mm or self.robot_down)

    def describe(self) -> str:
        """The spec in ``--faults`` syntax (what the report and the soak table show)."""
        parts = [f"{n}={getattr(self, n):g}" for n in self.PROBABILITIES if getattr(self, n)]
        if self.noise_mm:
            parts.append(f"noise={self.noise_mm:g}")
        parts += [f"robot_down={d}" for d in self.robot_down]
        if self.seed is not None:
            parts.append(f"seed={self.seed}")
        return ",".join(parts) or "none"

    def to_dict(self) -> dict[str, Any]:
        return {
            "grasp": self.grasp, "slip": self.slip, "detect": self.detect, "noise_mm": self.noise_mm,
            "robot_down": [str(d) for d in self.robot_down], "seed": self.seed,
        }

    # ------------------------------------------------------------------ parsing
    KEYS = ("grasp", "slip", "detect", "noise", "noise_mm", "robot_down", "seed")

    @classmethod
    def from_mapping(cls, data: dict[str, Any] | None, where: str = "faults") -> FaultSpec:
        """From a cell file's ``faults:`` block (or the parsed ``--faults`` text): unknown names are errors."""
        if not data:
            return cls()
        if not isinstance(data, dict):
            raise FaultSpecError(f"{where} should be a mapping (grasp: 0.1, detect: 0.1, ...), got {type(data).__name__}")
        kw: dict[str, Any] = {}
        for k, v in data.items():
            if k not in cls.KEYS:
                near = difflib.get_close_matches(str(k), cls.KEYS, 1)
                hint = f" (did you mean '{near[0]}'?)" if near else f" (known: {', '.join(cls.KEYS)})"
                raise FaultSpecError(f"{where}: unknown fault '{k}'{hint}")
            if k in cls.PROBABILITIES or k in ("noise", "noise_mm"):
                kw["noise_mm" if k == "noise" else k] = _number(v, f"{where}.{k}")
            elif k == "seed":
                if isinstance(v, bool) or not isinstance(v, int):
                    raise FaultSpecError(f"{where}.seed should be an integer, got {v!r}")
                kw["seed"] = v
            else:
                items = v if isinstance(v, (list, tuple)) else [v]
                kw["robot_down"] = tuple(_robot_down(str(x), f"{where}.robot_down") for x in items)
        return cls(**kw)

    @classmethod
    def parse(cls, text: str | None) -> FaultSpec:
        """``grasp=0.1,detect=0.1,noise=2,robot_down=ur10_2@60`` (``robot_down`` may repeat; ``none``: no faults)."""
        return cls.from_mapping(parse_assignments(text), "--faults")


def parse_assignments(text: str | None) -> dict[str, Any]:
    """``--faults`` text to the mapping a ``faults:`` block would give (values still text)."""
    if text is None or not text.strip() or text.strip().lower() == "none":
        return {}
    out: dict[str, Any] = {}
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        key, sep, value = part.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or not key or not value:
            raise FaultSpecError(f"--faults: '{part}' should be NAME=VALUE (e.g. grasp=0.1,detect=0.1,noise=2,robot_down=ur10_2@60)")
        if key == "robot_down":
            out.setdefault("robot_down", []).append(value)
        elif key in out:
            raise FaultSpecError(f"--faults: '{key}' is given twice")
        elif key == "seed":
            try:
                out[key] = int(value)
            except ValueError:
                raise FaultSpecError(f"--faults: seed should be an integer, got '{value}'") from None
        else:
            out[key] = value
    return out


def merged(cell: FaultSpec, override_text: str | None) -> FaultSpec:
    """The cell's ``faults:`` block with the ``--faults`` entries on top (a name given there replaces the
    cell's; ``--faults none`` turns every fault off)."""
    if override_text is not None and override_text.strip().lower() == "none":
        return FaultSpec()
    over = FaultSpec.from_mapping(parse_assignments(override_text), "--faults")
    given = parse_assignments(override_text)
    kw = {f.name: getattr(cell, f.name) for f in fields(FaultSpec)}
    for k in given:
        name = "noise_mm" if k == "noise" else k
        kw[name] = getattr(over, name)
    return FaultSpec(**kw)


def _number(v: Any, where: str) -> float:
    if isinstance(v, bool):
        raise FaultSpecError(f"{where} should be a number, got {v!r}")
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise FaultSpecError(f"{where} should be a number, got {v!r}") from None
    if not math.isfinite(x):
        raise FaultSpecError(f"{where} should be finite, got {v!r}")
    return x


def _robot_down(text: str, where: str) -> RobotDown:
    name, sep, when = text.partition("@")
    name, when = name.strip(), when.strip()
    if not sep or not name or not when:
        raise FaultSpecError(f"{where}: '{text}' should be NAME@T (sim seconds) or NAME@A-B (a time drawn between A and B)")
    cut = when.find("-", 1)  # A-B (a leading minus is a negative time, refused below)
    lo, hi = (when, None) if cut < 0 else (when[:cut], when[cut + 1 :])
    t0 = _number(lo, f"{where} time of {name}")
    t1 = _number(hi, f"{where} latest time of {name}") if hi is not None else None
    if t0 < 0 or (t1 is not None and t1 < t0):
        raise FaultSpecError(f"{where}: the time of {name} should be >= 0 (and A <= B in A-B), got '{when}'")
    return RobotDown(name, t0, t1)
