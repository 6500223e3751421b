"""Object claims and workspace-zone reservations.

Why zones as data: with a single zone over the pack, "hold the zone while you work in the pack" *is* the
paper's alternating protocol (trees/paper_alternating.yaml); with no zones, robots share the pack and the
time-aware conflict check keeps them apart. Same code, two configurations.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .config import ZoneConfig
from .worldmodel import TrackState, WorldModel


@dataclass
class Reservations:
    model: WorldModel
    zones: dict[str, ZoneConfig]
    holders: dict[str, str] = field(default_factory=dict)  # zone -> robot
    policy: dict[str, str] = field(default_factory=dict)  # zone -> until_exit | until_home
    events: list[tuple[float, str]] = field(default_factory=list)

    def claim(self, track_id: int, robot: str, t: float) -> bool:
        """Atomically claim an object; False if another robot has it."""
        tr = self.model.tracks.get(track_id)
        if tr is None or tr.state != TrackState.DETECTED:
            return tr is not None and tr.owner == robot and tr.state == TrackState.CLAIMED
        if self.model.claimed_with(tr, robot):
            return False  # perhaps the object another robot has claimed (WorldModel._link_pieces)
        self.model.set_state(track_id, TrackState.CLAIMED, robot)
        self.events.append((t, f"{robot} claims {tr.label}"))
        return True

    def reserve(self, robot: str, zones: list[str], t: float, hold: str = "until_exit") -> bool:
        """All of ``zones`` or none (no hold-and-wait on part of them)."""
        if hold not in ("until_exit", "until_home"):
            raise KeyError(f"hold '{hold}' should be until_exit or until_home")
        for z in zones:
            if z not in self.zones:
                raise KeyError(f"unknown zone '{z}' (zones: {', '.join(self.zones) or 'none'})")
            if self.holders.get(z, robot) != robot:
                return False
        for z in zones:
            if self.holders.get(z) != robot:
                self.holders[z] = robot
                self.policy[z] = hold
                self.events.append((t, f"{robot} reserves zone {z}"))
        return True

    def release_zones(self, robot: str, t: float, at_home: bool = True) -> None:
        """Release the robot's zones (at home: all of them; elsewhere only the ``until_exit`` ones)."""
        for z in [z for z, r in self.holders.items() if r == robot and (at_home or self.policy.get(z) != "until_home")]:
            del self.holders[z]
            self.events.append((t, f"{robot} releases zone {z}"))

    def release_claims(self, robot: str, t: float) -> None:
        for tr in self.model.tracks.values():
            if tr.owner == robot and tr.state == TrackState.CLAIMED:
                self.model.set_state(tr.id, TrackState.DETECTED, None)
                self.events.append((t, f"{robot} releases {tr.label}"))

    def release_on_exit(self, robot: str, holding: bool, points: np.ndarray, t: float) -> None:
        """A robot that holds its object and has every link point out of a zone no longer needs it."""
        if not holding:
            return
        for z in [z for z, r in self.holders.items() if r == robot and self.policy.get(z) == "until_exit"]:
            zone = self.zones[z]
            if not any(zone.contains(pt) for pt in points):
                del self.holders[z]
                self.events.append((t, f"{robot} leaves zone {z}"))
