"""Real-time pacing: ``bt-disasm run --realtime [FACTOR]``.

Why: an episode normally runs as fast as the machine allows (sim time is not wall time), which is far too
fast to follow in Groot2 or btview; holding the tick loop back makes simulated time pass FACTOR times as
fast as wall time. Planning that takes longer than a tick's share is not sped up: pacing only ever waits.
"""

from __future__ import annotations

import time


class RealtimePacer:
    """Holds the tick loop back so that simulated time runs *factor* times as fast as wall time."""

    def __init__(self, factor: float = 1.0) -> None:
        if factor <= 0:
            raise ValueError(f"--realtime factor must be positive, not {factor}")
        self.factor = factor
        self._start: tuple[float, float] | None = None  # (wall, sim) at the first call

    def __call__(self, sim_time: float) -> None:
        now = time.monotonic()
        if self._start is None:
            self._start = (now, sim_time)
            return
        wall0, sim0 = self._start
        ahead = wall0 + (sim_time - sim0) / self.factor - now
        if ahead > 0:
            time.sleep(ahead)


__all__ = ["RealtimePacer"]
