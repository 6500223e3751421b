"""Ctrl-C and SIGTERM end a run at the next tick instead of killing it mid-write.

Why: a KeyboardInterrupt raised wherever Python happens to be (inside PyBullet, the planner, Rerun's writer)
printed a long traceback and lost the report; the recording was left as ``.part``. With this handler the first
signal only asks the episode to stop; the loop ends after the tick in progress, the report is written with
status INTERRUPTED and the recording is closed. A second signal interrupts at once (KeyboardInterrupt).
"""

from __future__ import annotations

import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

SIGNALS = (signal.SIGINT, signal.SIGTERM)


@contextmanager
def stop_on_signal(request_stop: Callable[[str], None], announce: Callable[[str], None] | None = None) -> Iterator[None]:
    """While inside, SIGINT/SIGTERM call ``request_stop(name)`` once; a second one raises KeyboardInterrupt.
    Outside the main thread (where Python cannot take signals) it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous: dict[int, Any] = {}
    seen: list[str] = []

    def handler(signum: int, frame: Any) -> None:
        name = signal.Signals(signum).name
        if seen:
            raise KeyboardInterrupt
        seen.append(name)
        request_stop(name)
        (announce or (lambda m: print(m, file=sys.stderr)))(
            f"{name}: stopping at the next tick, writing the report and closing the recording "
            "(press Ctrl-C again to abort at once)")

    for s in SIGNALS:
        previous[s] = signal.signal(s, handler)
    try:
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
