"""The run's own settings (command-line options) checked before anything is built: ranges and output paths.

Why here and not in argparse: ``RunOptions`` is also the API's input (bench, tests), and a value that argparse
accepts as a float (0, nan, 2.0) was silently replaced or failed at the first tick; the output paths were only
tried after the whole episode had run, which lost its report.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..executor import RunOptions


def _range(name: str, value: float | None, *, lo: float, hi: float | None = None, note: str = "") -> str | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return f"{name} should be a finite number, got {value!r}{note}"
    if value <= lo or (hi is not None and value > hi):
        want = f"in ({lo:g}, {hi:g}]" if hi is not None else f"> {lo:g}"
        return f"{name} should be {want}, got {value:g}{note}"
    return None


def option_problems(opts: RunOptions) -> list[str]:
    """What is wrong with ``opts`` (empty when nothing): each a message naming the option."""
    scaling = " (a fraction of the UR10's joint limits)"
    out = [
        _range("--velocity-scaling", opts.velocity_scaling, lo=0, hi=1, note=scaling),
        _range("--acceleration-scaling", opts.acceleration_scaling, lo=0, hi=1, note=scaling),
        _range("--time-limit", opts.time_limit_s, lo=0, note=" (sim seconds)"),
        _range("--stall-after", opts.stall_s, lo=0, note=" (sim seconds)"),
    ]
    msgs = [m for m in out if m]
    if opts.faults:
        from ..faults.spec import FaultSpec, FaultSpecError

        try:
            FaultSpec.parse(opts.faults)
        except FaultSpecError as e:
            msgs.append(str(e) if str(e).startswith("--faults") else f"--faults {opts.faults}: {e}")
    problem = weights_option_problem(opts.weights, opts.perception)
    if problem:
        msgs.append(problem)
    if opts.rrd is not None:
        problem = output_problem(Path(opts.rrd), "--rrd", ".rrd")
        if problem:
            msgs.append(problem)
        else:
            from ..recording.inuse import in_use, partial_path

            if in_use(Path(opts.rrd)):
                msgs.append(f"--rrd {opts.rrd}: another run is recording to it now (it holds {partial_path(Path(opts.rrd))}); "
                            f"give this run another --rrd, or --no-rrd")
    return msgs


def weights_problem(path: Path) -> str | None:
    """Why ``path`` is not a weights file learned perception can load (None: it is one). Checked before a run
    builds anything: the network is loaded only at the first look."""
    if not path.is_file():
        return f"no weights file at {path}"
    if path.suffix != ".pt":
        return f"{path} is not a .pt weights file"
    return None


def weights_option_problem(weights: str | None, perception: str | None) -> str | None:
    """What is wrong with a ``--weights`` option (run, bench) given with ``--perception`` (None: nothing)."""
    if weights is None:
        return None
    problem = weights_problem(Path(weights))
    if problem is None and perception == "oracle":
        problem = "it is for learned perception, not with --perception oracle"
    return f"--weights: {problem}" if problem else None


def output_problem(path: Path, option: str, suffix: str = ".json") -> str | None:
    """Why ``path`` cannot be written (a folder, a parent that is a file, no permission), or None.

    Creates nothing: the parent folders that are missing are checked for being creatable."""
    if path.is_dir():
        return f"{option} {path}: is a folder; name a file in it (e.g. {path / ('latest' + suffix)})"
    if path.name in ("", ".", ".."):
        return f"{option} {path}: name a file"
    parent = path.parent if str(path.parent) else Path(".")
    probe = parent
    while not probe.exists():
        if probe.parent == probe:
            break
        probe = probe.parent
    if probe.exists() and not probe.is_dir():
        return f"{option} {path}: {probe} is a file, not a folder"
    if not os.access(probe, os.W_OK | os.X_OK):
        return f"{option} {path}: the folder {probe} is not writable"
    if path.exists() and not os.access(path, os.W_OK):
        return f"{option} {path}: the file is not writable"
    return None
