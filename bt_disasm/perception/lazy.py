"""The learned perception, loaded at the first look instead of at start-up.

Why: importing torch and loading the network cost about a second that a run pays before its first tick, and
commands that build an episode without looking (``validate``, tests, the oracle) should not pay it at all.
The proxy has the perception interface; the first call that needs the model builds it (and that time is
counted as perception in the run's wall-time breakdown, ``perception/load``).
"""

from __future__ import annotations

import time
from typing import Any


class LazyLearnedPerception:
    """``LearnedPerception(**kwargs)``, constructed on first use."""

    name = "learned"

    def __init__(self, robot_bodies: set[int] | frozenset[int] = frozenset(), **kwargs: Any):
        self.robot_bodies = set(robot_bodies)
        self._kwargs = kwargs
        self._real: Any = None
        self.load_s: float | None = None

    @property
    def loaded(self) -> bool:
        return self._real is not None

    def real(self) -> Any:
        if self._real is None:
            t0 = time.perf_counter()
            from .learned import LearnedPerception

            self._real = LearnedPerception(robot_bodies=self.robot_bodies, **self._kwargs)
            self.load_s = time.perf_counter() - t0
        return self._real

    def detect(self, image):
        return self.real().detect(image)

    def __getattr__(self, name: str) -> Any:  # anything else of the interface (segment, classes, last_timing)
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.real(), name)
