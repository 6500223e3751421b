"""Wall-time benchmark: start-up, validate, the default episode, per-frame perception; medians and targets.

    .venv/bin/python benchmarks/speed.py [--runs 3] [--episode-runs 3] [--frames 40] [--out runs/speed.json]

Each measurement runs in a fresh process (as a user's command does) and is repeated; the medians are printed
with the load average before and after, because this machine is shared. Targets (issue 15): start-up to the
first tick <= 1.5 s, ``validate`` of a shipped tree <= 1 s, the default episode with recording <= 7 s (real-time
factor >= 9), learned perception <= 30 ms per frame end to end on one thread (render excluded).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent

FRAMES = r"""
import json, statistics, sys, time
from bt_disasm.executor import Episode, RunOptions
from bt_disasm.planning.motion import MotionService
ep = Episode(RunOptions(perception="learned"))
perc = ep.services.perception.real()
images = []
# frames from an episode under way: the default run, sampled every few ticks while the robots work
n = int(sys.argv[1])
def grab(info):
    if info.tick % 45 == 0 and len(images) < n:
        images.append(ep.services.cameras[ep.robot_names[(info.tick // 45) % len(ep.robot_names)]].capture())
ep.on_tick = grab
ep.run()
ts, cpu, nets = [], [], []
for im in images:
    t, c = time.perf_counter(), time.process_time(); perc.detect(im); ts.append(time.perf_counter() - t); cpu.append(time.process_time() - c)
    nets.append(perc.last_timing["net_ms"])
print(json.dumps({"frames": len(images), "ms_median": statistics.median(ts) * 1e3, "ms_p95": sorted(ts)[int(0.95 * (len(ts) - 1))] * 1e3,
                  "cpu_ms_median": statistics.median(cpu) * 1e3,
                  "net_ms_median": statistics.median(nets), "backend": perc.backend}))
ep.close()
"""


def _load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "?"


def _child_cpu() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def _timed(cmd: list[str]) -> tuple[float, float]:
    """Wall and CPU seconds (user + system, every thread) of one command in a fresh process. On a shared machine
    the wall time grows with the load; the CPU time hardly does, and bounds what an idle machine would take."""
    c, t = _child_cpu(), time.perf_counter()
    subprocess.run(cmd, cwd=REPO, check=False, capture_output=True)
    return time.perf_counter() - t, _child_cpu() - c


def _report(args: list[str]) -> dict:
    with tempfile.TemporaryDirectory() as d:
        rep = Path(d) / "r.json"
        wall, cpu = _timed([str(BIN / "bt-disasm"), *args, "--report", str(rep)])
        r = json.loads(rep.read_text())
        r["_process_wall_s"], r["_process_cpu_s"] = wall, cpu
        return r


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=5, help="repetitions of the short measurements")
    ap.add_argument("--episode-runs", type=int, default=3, help="repetitions of the default episode")
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--out", default="runs/speed.json")
    a = ap.parse_args()
    out: dict = {"load_before": _load()}
    print(f"load average before: {out['load_before']} ({os.cpu_count()} cores)")

    # validate: the whole command, process start to exit
    runs = [_timed([str(BIN / "bt-disasm"), "validate", "trees/disassembly.yaml"]) for _ in range(a.runs)]
    out["validate_s"] = statistics.median(w for w, _ in runs)
    out["validate_cpu_s"] = statistics.median(c for _, c in runs)

    # the default episode with recording (learned perception, the cell's default): start-up and the whole run
    eps = []
    with tempfile.TemporaryDirectory() as d:
        for _ in range(a.episode_runs):
            eps.append(_report(["run", "trees/disassembly.yaml", "--seed", "0", "--rrd", str(Path(d) / "x.rrd"), "--quiet"]))
    out["episode_wall_s"] = statistics.median(r["_process_wall_s"] for r in eps)
    out["episode_cpu_s"] = statistics.median(r["_process_cpu_s"] for r in eps)
    out["startup_s"] = statistics.median(r["wall_breakdown_s"]["startup"] for r in eps)
    out["sim_time_s"] = eps[0]["sim_time_s"]
    out["makespan_s"] = eps[0]["makespan_s"]
    keys = [k for k in eps[0]["wall_breakdown_s"] if "/" not in k]
    out["episode_breakdown_s"] = {k: round(statistics.median(r["wall_breakdown_s"][k] for r in eps), 3) for k in keys}
    out["real_time_factor"] = out["sim_time_s"] / out["episode_wall_s"]

    # oracle start-up (no torch at all)
    orc = [_report(["run", "--perception", "oracle", "--no-rrd", "--quiet", "--time-limit", "2"]) for _ in range(a.runs)]
    out["startup_oracle_no_rrd_s"] = statistics.median(r["wall_breakdown_s"]["startup"] for r in orc)

    # per-frame perception on frames of a real episode, one thread
    done = subprocess.run([sys.executable, "-c", FRAMES, str(a.frames)], cwd=REPO, check=True, capture_output=True, text=True)
    out["perception"] = json.loads(done.stdout.strip().splitlines()[-1])
    out["load_after"] = _load()

    targets = {
        "startup to first tick <= 1.5 s": out["startup_s"] <= 1.5,
        "validate <= 1 s": out["validate_s"] <= 1.0,
        "default episode with recording <= 7 s": out["episode_wall_s"] <= 7.0,
        "real-time factor >= 9": out["real_time_factor"] >= 9.0,
        "perception <= 30 ms/frame (1 thread, render excluded)": out["perception"]["ms_median"] <= 30.0,
    }
    out["targets"] = targets
    print(f"validate: {out['validate_s']:.2f} s wall, {out['validate_cpu_s']:.2f} s CPU (medians of {a.runs})")
    print(f"default episode (learned, recording): {out['episode_wall_s']:.2f} s wall, {out['episode_cpu_s']:.2f} s CPU for {out['sim_time_s']:.1f} s sim "
          f"(real-time factor {out['real_time_factor']:.1f} wall, {out['sim_time_s'] / out['episode_cpu_s']:.1f} CPU); "
          f"start-up to first tick {out['startup_s']:.2f} s (medians of {a.episode_runs})")
    print("  breakdown (medians, s): " + ", ".join(f"{k} {v:.2f}" for k, v in out["episode_breakdown_s"].items()))
    print(f"start-up, oracle, no recording: {out['startup_oracle_no_rrd_s']:.2f} s")
    p = out["perception"]
    print(f"perception: {p['ms_median']:.1f} ms/frame median wall, {p['cpu_ms_median']:.1f} ms CPU, p95 {p['ms_p95']:.1f} ms, network {p['net_ms_median']:.1f} ms "
          f"({p['frames']} frames of the default episode, {p['backend']}, 1 thread)")
    print(f"load average after: {out['load_after']}")
    for k, ok in targets.items():
        print(f"  {'ok  ' if ok else 'MISS'} {k}")
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=2))
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
