"""One typed parameter set for every coordination rule, overridable in a cell file's ``coordination:`` block.

Why one set: the numbers that decide who takes what and who waits (how strongly a robot leaves a target to a
nearer one, how long a blocked target is left alone, when a wait becomes a deadlock) used to sit as
constants inside behaviours, one of them silently tied to a wait written in a tree file. Here each has a name,
a unit and a reason, and a cell can change any of them without touching code.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from dataclasses import dataclass, fields
from typing import Any


@dataclass(frozen=True)
class CoordinationParams:
    # --- allocation (PhysicalCost): metres of extra cost
    yield_weight: float = 0.5  # per metre another robot with a bin for the class is nearer to the target
    crowd_radius_m: float = 0.35  # targets this close to what another robot is picking crowd it
    crowd_weight: float = 1.0  # per metre of crowding
    class_step_m: float = 0.0  # per class of priority (0: distance alone; screws first crowd every arm in the middle)
    reach_fraction: float = 0.85  # of the UR10's 1.3 m reach, from the shoulder
    # --- hold-offs: a target a robot failed on is left to others (or to later)
    blocked_hold_s: float = 0.5  # only other robots were in the way (they move on)
    unreachable_hold_s: float = 3.0  # no way to reach it at all
    down_give_up_tries: float = 3  # with a robot down, a target a robot still up failed to reach from home this often is left to the
    # downed robots (the report names it): the robot that would have taken it is gone, retrying would wait for ever
    give_up_tries: float = 3  # with every robot up, a target a robot failed to reach from home this often (no robot in the way)
    # is left until something is removed: a "screw" seen on a tray wall's rim, or an object out of every cup's way in,
    # would otherwise be retried until the watchdog ends the run
    # --- waiting on others' commitments
    conflict_retry_s: float = 0.3  # after a conflict with where another robot will rest, plan again this much later
    conflict_give_up_s: float = 20.0  # ... for at most this long
    detour_ratio: float = 1.5  # a way round another robot this much longer than the straight move ...
    detour_slack_s: float = 0.7  # ... plus this, is not taken at once:
    detour_wait_s: float = 2.0  # the robot waits up to this long for the other to move on
    # --- idling and looking
    idle_poll_s: float = 0.5  # a robot with nothing to do looks again this often (the tree's WaitSim default)
    look_slack_s: float = 0.1  # AwaitLook waits this long past another robot's arrival home for its look
    # --- deadlock resolution (the wait-for graph) and the watchdog
    yield_after_s: float = 1.5  # a robot blocked this long by robots at rest (a cycle, or idle ones) makes one yield
    park_hold_max_s: float = 30.0  # a parked robot comes back after this long at most
    stall_s: float = 60.0  # an episode with nothing removed for this long ends FAILURE with a stall report
    # --- pick geometry (bt_disasm.planning.pick)
    hover_m: float = 0.002  # the grasp stops this far above the perceived surface: the cup seals without pressing
    guard_gap_m: float = 0.005  # a guarded approach stops when the cup's face is this close to a surface ...
    unseen_margin_m: float = 0.006  # ... that lies this much above the target's perceived top (an unseen object)
    touch_m: float = 0.001  # the descent also stops when the face comes this close to any surface (move until contact);
    # under hover_m, so a face where perception put it is not met early
    payload_tolerance_kg: float = 0.1  # a held object's weight may be off by this from any of its class's in the pack
    drop_fit_m: float = 0.06  # an object this much narrower than its bin both ways may be dropped a quarter turn round
    clear_margin_m: float = 0.1  # ClearOfPack: added to the tray's footprint
    clear_height_m: float = 0.3  # ClearOfPack: above the tray's top

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ValueError(f"coordination.{f.name} should be a finite number >= 0, got {v!r}")
        if not 0 < self.reach_fraction <= 1:
            raise ValueError(f"coordination.reach_fraction should be in (0, 1], got {self.reach_fraction!r}")
        for name in ("idle_poll_s", "yield_after_s", "stall_s", "detour_ratio"):
            if getattr(self, name) <= 0:
                raise ValueError(f"coordination.{name} should be > 0, got {getattr(self, name)!r}")

    @classmethod
    def names(cls) -> list[str]:
        return [f.name for f in fields(cls)]

    @classmethod
    def from_mapping(cls, data: dict[str, Any] | None) -> CoordinationParams:
        """From a cell file's ``coordination:`` block: unknown names are errors (with the nearest known name)."""
        if not data:
            return cls()
        if not isinstance(data, dict):
            raise ValueError(f"coordination should be a mapping of names to numbers, got {type(data).__name__}")
        known = cls.names()
        for k in data:
            if k not in known:
                near = difflib.get_close_matches(str(k), known, 1)
                hint = f" (did you mean '{near[0]}'?)" if near else f" (known: {', '.join(known)})"
                raise ValueError(f"coordination: unknown parameter '{k}'{hint}")
        return cls(**{k: float(v) if isinstance(v, int) and not isinstance(v, bool) else v for k, v in data.items()})

    def replace(self, **changes: Any) -> CoordinationParams:
        return dataclasses.replace(self, **changes)
