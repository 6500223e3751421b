"""The no-progress watchdog: an episode in which nothing was removed for ``stall_s`` of sim time ends.

Why: a cell that waits forever says nothing; one that stops with "who waits on whom, and for what" can be
debugged. The executor ends the episode FAILURE and the report carries the message as ``stall``.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class StallWatchdog:
    stall_s: float
    last_progress: float = 0.0
    last_count: int = 0

    def progress(self, removed: int, now: float) -> None:
        if removed != self.last_count:
            self.last_count, self.last_progress = removed, now

    def stalled(self, now: float) -> bool:
        return now - self.last_progress >= self.stall_s
