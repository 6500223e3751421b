"""Hold-offs: a target a robot just failed on is left alone for a while, to the others or to later.

Why two kinds: ``blocked`` (only other robots were in the way) is still work in sight, so the robot waits where it
is; ``unreachable`` (no way at all from here) is not. Expired entries are dropped as new ones come in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class HoldOffs:
    blocked: dict[tuple[str, int], float] = field(default_factory=dict)  # (robot, track id) -> until (sim time)
    unreachable: dict[tuple[str, int], float] = field(default_factory=dict)

    def hold_off(self, robot: str, track_id: int, until: float, now: float, blocked: bool) -> None:
        for table in (self.unreachable, self.blocked):
            for key in [k for k, t in table.items() if t <= now]:
                del table[key]
        (self.blocked if blocked else self.unreachable)[(robot, track_id)] = until

    def is_blocked(self, robot: str, track_id: int, now: float) -> bool:
        return self.blocked.get((robot, track_id), -math.inf) > now

    def is_unreachable(self, robot: str, track_id: int, now: float) -> bool:
        return self.unreachable.get((robot, track_id), -math.inf) > now

    def next_expiry(self, robot: str, now: float) -> float:
        """When the soonest of ``robot``'s hold-offs runs out (inf: none is running)."""
        times = [t for (r, _), t in (*self.blocked.items(), *self.unreachable.items()) if r == robot and t > now]
        return min(times, default=math.inf)
