"""Fewer cyclic garbage collections while an episode runs.

Why: an episode allocates millions of small containers (numpy arrays, tuples, py_trees generators), so with
CPython's default first-generation threshold (700) the collector ran ~550 times in a default episode and
walked torch's, scipy's and the tree's objects: 0.36 s of CPU. With 10 000 it runs ~220 times (0.14 s). Only
when unreachable cycles are freed changes, not what the episode computes; memory stays bounded (a collection
still runs every 10 000 net allocations). The previous thresholds are restored afterwards.
"""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator

EPISODE_GEN0_THRESHOLD = 10_000


@contextlib.contextmanager
def fewer_collections(gen0: int = EPISODE_GEN0_THRESHOLD) -> Iterator[None]:
    """Within the block, the first generation is collected after ``gen0`` net allocations (if more than now)."""
    old = gc.get_threshold()
    if old[0] and old[0] < gen0:  # 0: collection is off; a higher threshold set by the caller stays
        gc.set_threshold(gen0, *old[1:])
    try:
        yield
    finally:
        gc.set_threshold(*old)
