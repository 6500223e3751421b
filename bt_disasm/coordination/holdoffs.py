"""Hold-offs: a target a robot just failed on is left alone for a while, to the others or to later.

Why two kinds: ``blocked`` (only other robots were in the way) is still work in sight, so the robot waits where it
is; ``unreachable`` (no way at all from here) is not. Expired entries are dropped as new ones come in.
A blocked target also ranks after every other one for as long as the robots that were in its way have not
moved (``stuck``, ended by ``moved_on`` when one of them commits a motion): the timed hold-off alone ran out
before its robot's next choice (it waits ``idle_poll_s`` between cycles, as long as ``blocked_hold_s``), so the
robot took the same blocked target again and again and never the next one.
A third kind has no expiry: ``by_down``, a target only robots that went down for good stand in the way of, or one
the robots still up failed to reach again and again while some are down. It lasts while the downed robots stand
where they are (``moved`` ends it when one of them moves again). And ``given_up``: a target a robot failed to
reach from home again and again, no robot in the way, with every robot up; it lasts until something is removed
(``scene_changed``: what stood beside it may have been what kept the cup out).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class HoldOffs:
    blocked: dict[tuple[str, int], float] = field(default_factory=dict)  # (robot, track id) -> until (sim time)
    unreachable: dict[tuple[str, int], float] = field(default_factory=dict)
    by_down: dict[tuple[str, int], frozenset[str]] = field(default_factory=dict)  # (robot, track id) -> the downed robots in the way
    tries: dict[tuple[str, int], int] = field(default_factory=dict)  # (robot, track id) -> failures to reach it
    given_up: set[tuple[str, int]] = field(default_factory=set)  # (robot, track id), until something is removed
    stuck: dict[tuple[str, int], frozenset[str]] = field(default_factory=dict)  # (robot, track id) -> the robots in its way, until one moves

    def hold_off(self, robot: str, track_id: int, until: float, now: float, blocked: bool, blockers: frozenset[str] = frozenset()) -> None:
        for table in (self.unreachable, self.blocked):
            for key in [k for k, t in table.items() if t <= now]:
                del table[key]
        (self.blocked if blocked else self.unreachable)[(robot, track_id)] = until
        if blocked and blockers:
            self.stuck[(robot, track_id)] = frozenset(blockers)

    def is_stuck(self, robot: str, track_id: int) -> bool:
        """Were other robots in the way of ``track_id`` when ``robot`` last tried it, and has none of them moved
        since? Then any other target is a better choice: trying it again finds the same robots in the way."""
        return (robot, track_id) in self.stuck

    def moved_on(self, robot: str) -> None:
        """``robot`` committed a motion: the targets it stood in the way of may be free now."""
        for key in [k for k, b in self.stuck.items() if robot in b]:
            del self.stuck[key]

    def is_blocked(self, robot: str, track_id: int, now: float) -> bool:
        return self.blocked.get((robot, track_id), -math.inf) > now

    def is_unreachable(self, robot: str, track_id: int, now: float) -> bool:
        return self.unreachable.get((robot, track_id), -math.inf) > now

    def hold_for_good(self, robot: str, track_id: int, down_blockers: frozenset[str]) -> None:
        self.by_down[(robot, track_id)] = frozenset(down_blockers)

    def is_held_by_down(self, robot: str, track_id: int) -> bool:
        return (robot, track_id) in self.by_down

    def give_up(self, robot: str, track_id: int) -> None:
        self.given_up.add((robot, track_id))

    def is_given_up(self, robot: str, track_id: int) -> bool:
        return (robot, track_id) in self.given_up

    def scene_changed(self) -> list[tuple[str, int]]:
        """Something was removed: the targets given up may be within reach now. Returns the ones that end."""
        ended = sorted(self.given_up)
        for k in ended:
            self.tries.pop(k, None)
        self.given_up.clear()
        return ended

    def moved(self, robots: set[str]) -> list[tuple[str, int]]:
        """``robots`` (down) moved again: what only they stood in the way of may be free now. Returns the
        hold-offs that ended."""
        ended = [k for k, b in self.by_down.items() if b & robots]
        for k in ended:
            del self.by_down[k]
            self.tries.pop(k, None)
        return ended

    def next_expiry(self, robot: str, now: float) -> float:
        """When the soonest of ``robot``'s hold-offs runs out (inf: none is running)."""
        times = [t for (r, _), t in (*self.blocked.items(), *self.unreachable.items()) if r == robot and t > now]
        return min(times, default=math.inf)
