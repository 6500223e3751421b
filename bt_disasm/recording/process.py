"""A ``Recorder`` in a process of its own: the episode loop queues the calls, a child process makes them.

Why: recording cost the default episode about 1.7 s of its wall time (Rerun's import, about 0.4 s, and the
conversion of every tick's poses to Arrow columns), all on the loop's thread. A second process does that work on
the other core while the simulation runs; the loop only pickles each tick's calls.

Protocol: the parent writes length-prefixed pickles of call batches to the child's stdin, from a writer thread,
so that a busy child never blocks the loop. ``close()`` sends ``close`` and waits for the child's answer: the
file is then complete at ``path``, or an ``OSError`` says why not (the same as ``Recorder.close`` raises). If the
parent goes away without closing (killed, crashed), the child sees the end of its input and finishes the
``.part`` file (``Recorder``'s mark of an interrupted recording), readable up to where it stopped.

The child ignores SIGINT: a Ctrl-C in a terminal reaches the whole process group, and the parent stops its run
at the next tick and closes the recording itself.
"""

from __future__ import annotations

import atexit
import os
import pickle
import queue
import signal
import struct
import subprocess
import sys
import tempfile
import threading
from pathlib import Path
from typing import Any, BinaryIO

_HEADER = struct.Struct("<Q")
_CLOSE = "__close__"


class RecordingError(OSError):
    """The recorder process failed (its message says how); an ``OSError`` like the file errors of a recorder in
    the same process, so callers handle both alike."""


def _write_bytes(out: BinaryIO, data: bytes) -> None:
    """One length-prefixed frame (``data``: a pickle)."""
    out.write(_HEADER.pack(len(data)))
    out.write(data)
    out.flush()


def _write_frame(out: BinaryIO, obj: Any) -> None:
    _write_bytes(out, pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL))


def _read_frame(inp: BinaryIO) -> Any:
    head = inp.read(_HEADER.size)
    if len(head) < _HEADER.size:
        raise EOFError
    (n,) = _HEADER.unpack(head)
    data = inp.read(n)
    if len(data) < n:
        raise EOFError
    return pickle.loads(data)


class RecorderProcess:
    """The ``Recorder`` interface (``log_*``, ``close``), made in a child process. ``kwargs`` go to ``Recorder``.

    Calls are batched: ``send()`` (the episode calls it once a tick) hands the batch to the writer thread every
    ``sends_per_batch`` calls; ``close()`` sends what is left. One pickle for several ticks costs less than one
    each: what repeats (the object names, the method names) is pickled once."""

    def __init__(self, path: str | Path, sends_per_batch: int = 10, **kwargs: Any) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)  # as Recorder does, before this returns
        self.sends_per_batch = max(1, int(sends_per_batch))
        self._sends = 0
        self._batch: list[tuple[str, tuple, dict]] = []
        self._closed = False
        self._stderr = tempfile.TemporaryFile()  # a file, not a pipe: a chatty child must never block on it
        self._proc = subprocess.Popen(
            [sys.executable, "-m", "bt_disasm.recording.process"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self._stderr,
        )
        self._queue: queue.SimpleQueue[bytes | None] = queue.SimpleQueue()
        self._write_error: BaseException | None = None
        self._writer = threading.Thread(target=self._write_loop, name="bt_disasm-recorder-writer", daemon=True)
        self._writer.start()
        atexit.register(self._abandon)  # an interpreter that exits without close() still hands over what it has
        self._call("__init__", (str(self.path),), kwargs)
        self.send(now=True)

    # -------------------------------------------------------------- the Recorder interface
    def __getattr__(self, name: str) -> Any:
        if not name.startswith("log_"):
            raise AttributeError(name)

        def call(*args: Any, **kwargs: Any) -> None:
            self._call(name, args, kwargs)

        return call

    @property
    def closed(self) -> bool:
        return self._closed

    def __enter__(self) -> RecorderProcess:
        return self

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        if exc_type is not None and not self._closed:
            self._call("__abort__", (f"{exc_type.__name__}: {exc}",), {})
        self.close()

    def _call(self, name: str, args: tuple, kwargs: dict) -> None:
        if self._closed:
            raise RuntimeError(f"Recorder for {self.path} is closed")
        self._batch.append((name, args, kwargs))

    def send(self, now: bool = False) -> None:
        """Hand the calls made so far to the child, at every ``sends_per_batch``-th call or ``now`` (pickled
        then: later changes to the arrays they hold do not matter)."""
        self._sends += 1
        if self._batch and (now or self._sends % self.sends_per_batch == 0):
            self._queue.put(pickle.dumps(self._batch, protocol=pickle.HIGHEST_PROTOCOL))
            self._batch = []

    def close(self) -> None:
        """Finish the recording and wait for the child: the file is complete at ``path`` when this returns."""
        if self._closed:
            return
        self._batch.append((_CLOSE, (), {}))
        self.send(now=True)
        self._closed = True
        atexit.unregister(self._abandon)
        self._queue.put(None)
        self._writer.join()
        try:
            answer = _read_frame(self._proc.stdout)
        except EOFError:
            answer = None
        self._proc.wait()
        self._stderr.seek(0)
        err = self._stderr.read().decode(errors="replace").strip()
        self._stderr.close()
        if answer is None:
            why = err.splitlines()[-1] if err else (str(self._write_error) if self._write_error else "")
            raise RecordingError(f"the recorder process ended without finishing {self.path}" + (f": {why}" if why else ""))
        if answer[0] != "ok":
            _, errno, text = answer
            raise RecordingError(errno, text) if errno is not None else RecordingError(text)

    def _abandon(self) -> None:
        """At interpreter exit without ``close()`` (an exception ended the run): write what is queued and end the
        child's input, so that it finishes the ``.part`` file; then wait for it, a little."""
        if self._closed:
            return
        self._closed = True
        self.send(now=True)
        self._queue.put(None)
        self._writer.join(timeout=30)
        try:
            self._proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            pass

    def _write_loop(self) -> None:
        out = self._proc.stdin
        try:
            while True:
                data = self._queue.get()
                if data is None:
                    break
                _write_bytes(out, data)
        except (BrokenPipeError, OSError) as e:  # the child is gone: close() reports it
            self._write_error = e
        finally:
            try:
                out.close()
            except OSError:
                pass


def _serve(inp: BinaryIO, out: BinaryIO) -> int:
    """The child: make the calls in order, answer ``close``; at the end of the input, keep the ``.part``."""
    from .recorder import Recorder

    rec: Recorder | None = None
    failure: BaseException | None = None
    try:
        while True:
            try:
                batch = _read_frame(inp)
            except EOFError:  # the parent went away without closing: flush what there is into the .part
                if rec is not None and failure is None:
                    rec.flush()
                    rec.rec.flush()
                    rec.rec.disconnect()
                return 1
            for name, args, kwargs in batch:
                if name == _CLOSE:
                    if failure is None and rec is not None:
                        try:
                            rec.close()
                        except BaseException as e:  # noqa: BLE001 - reported to the parent
                            failure = e
                    if failure is None:
                        _write_frame(out, ("ok",))
                    else:
                        _write_frame(out, ("error", getattr(failure, "errno", None), getattr(failure, "strerror", None) or f"{type(failure).__name__}: {failure}"))
                    return 0
                if failure is not None:
                    continue  # keep reading to the close, then say what went wrong
                try:
                    if name == "__init__":
                        rec = Recorder(*args, **kwargs)
                    elif name == "__abort__":  # as Recorder.__exit__ on an exception
                        rec.log_event(rec._last_tick, rec._last_time, f"episode aborted: {args[0]}", "ERROR")
                    else:
                        getattr(rec, name)(*args, **kwargs)
                except BaseException as e:  # noqa: BLE001 - reported at close
                    failure = e
    finally:
        out.flush()


def main() -> int:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent closes the recording on Ctrl-C
    inp, out = sys.stdin.buffer, sys.stdout.buffer
    sys.stdout = sys.stderr  # nothing else may write to the protocol stream
    code = _serve(inp, out)
    out.flush()
    os._exit(code)  # no interpreter teardown: the file is written and closed


if __name__ == "__main__":
    main()
