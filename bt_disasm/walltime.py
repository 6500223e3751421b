"""Where an episode's wall time goes: start-up, the tree's own logic, planning, perception, physics, recording.

Why wrapping instead of timers in every service: the services stay unaware of it, and one reentrancy guard
keeps nested calls (a motion query that calls another) from being counted twice. The clock also feeds the
activity log (:mod:`bt_disasm.activity`) with the measured compute time of each look and plan, which
``--charge-compute`` turns into sim time.
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field
from typing import Any, Callable

#: ``time.perf_counter()`` when bt_disasm was first imported: the start of "startup" (the interpreter's own
#: start, some 30 ms, comes before it and is not counted).
PROCESS_T0 = time.perf_counter()

BUCKETS = ("startup", "tree", "planning", "perception", "physics", "recording", "other")


@dataclass
class WallClock:
    """Accumulates wall seconds per bucket. ``wrap`` times methods of an object; ``span`` times a block."""

    t0: float = field(default_factory=lambda: PROCESS_T0)
    seconds: dict[str, float] = field(default_factory=lambda: dict.fromkeys(BUCKETS, 0.0))
    detail: dict[str, float] = field(default_factory=dict)  # sub-buckets, e.g. perception/render
    _depth: int = 0

    def add(self, bucket: str, dt: float, detail: str | None = None) -> None:
        self.seconds[bucket] = self.seconds.get(bucket, 0.0) + dt
        if detail is not None:
            key = f"{bucket}/{detail}"
            self.detail[key] = self.detail.get(key, 0.0) + dt

    def wrap(self, obj: Any, names: tuple[str, ...], bucket: str, on_done: Callable[[str, tuple, float], None] | None = None) -> None:
        """Replace ``obj.<name>`` for each name by a timed version; only the outermost timed call counts.
        ``on_done(name, args, seconds)`` is told of each outermost call."""
        for name in names:
            orig = getattr(obj, name)

            @functools.wraps(orig)
            def timed(*args, __orig=orig, __name=name, **kwargs):
                if self._depth:
                    return __orig(*args, **kwargs)
                self._depth += 1
                t = time.perf_counter()
                try:
                    return __orig(*args, **kwargs)
                finally:
                    dt = time.perf_counter() - t
                    self._depth -= 1
                    self.add(bucket, dt, __name)
                    if on_done is not None:
                        on_done(__name, args, dt)

            setattr(obj, name, timed)

    def breakdown(self, total_s: float, tick_s: float) -> dict[str, float]:
        """The report's ``wall_breakdown_s``: ``tree`` is the tick time less the planning and perception spent
        inside it; ``other`` what the loop did besides (bookkeeping, reservations); ``total`` from the start."""
        out = dict(self.seconds)
        out["tree"] = max(0.0, tick_s - out["planning"] - out["perception"])
        accounted = sum(v for k, v in out.items() if k != "other")
        out["other"] = max(0.0, total_s - accounted)
        out["total"] = total_s
        out.update(self.detail)
        return {k: round(v, 3) for k, v in out.items()}
