"""``bt-disasm bench``: the concurrency benchmark, measured side by side in one invocation.

Runs, on the same seeds, the paper's alternating tree and the default concurrent tree on the paper's cell,
and the default tree on cells with 1, 2, 3 and 4 robots, at velocity scaling 1.0 and 0.1; prints makespans
(medians over the seeds), their ratios, idle fractions, protective stops, collisions and the minimum
separation, and writes every run to JSON (plus a plot). Each episode runs in a fresh process (PyBullet and
OMPL keep global state), several at a time.
"""

from __future__ import annotations

import json
import statistics
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from multiprocessing import get_context
from pathlib import Path

from rich.console import Console
from rich.table import Table

PAPER_MAKESPAN_S = 541.89  # RRTConnect, Table 1


@dataclass(frozen=True)
class Config:
    label: str
    tree: str
    cell: str


CONFIGS = (
    Config("alternating (paper)", "paper_alternating", "ur10_x2"),
    Config("concurrent, 1 robot", "disassembly", "ur10_x1"),
    Config("concurrent, 2 robots", "disassembly", "ur10_x2"),
    Config("concurrent, 3 robots", "disassembly", "ur10_x3"),
    Config("concurrent, 4 robots", "disassembly", "ur10_x4"),
)


def _one(cfg: Config, seed: int, speed: float, planner: str | None, perception: str | None = None) -> dict:
    from .executor import RunOptions, run_episode

    t0 = time.perf_counter()
    r = run_episode(
        RunOptions(tree=cfg.tree, cell=cfg.cell, seed=seed, velocity_scaling=speed, planner=planner, perception=perception, time_limit_s=3000.0)
    )
    idle = [v["idle_fraction"] for v in r["robots"].values()]
    return {
        **asdict(cfg),
        "seed": seed,
        "velocity_scaling": speed,
        "robots": len(r["robots"]),
        "makespan_s": r["makespan_s"],
        "removed": r["removed"],
        "in_correct_bin": r["in_correct_bin"],
        "perception": r["perception"],
        "total": r["total"],
        "collisions": r["collisions"],
        "protective_stops": r["protective_stops"],
        "min_separation_m": r["min_separation_m"],
        "safety_distance_m": r["safety_distance_m"],
        "idle_fraction": statistics.mean(idle),
        "per_robot": r["robots"],
        "status": r["status"],
        "wall_s": time.perf_counter() - t0,
    }


def run_bench(
    seeds: list[int], speeds: list[float], jobs: int, planner: str | None, configs=CONFIGS, console: Console | None = None, perception: str | None = None
) -> list[dict]:
    from rich.progress import Progress

    console = console or Console(stderr=True)
    tasks = [(c, s, v) for v in speeds for c in configs for s in seeds]
    results: list[dict] = []
    with Progress(console=console) as progress, ProcessPoolExecutor(jobs, mp_context=get_context("spawn"), max_tasks_per_child=1) as pool:
        bar = progress.add_task("episodes", total=len(tasks))
        futs = {pool.submit(_one, c, s, v, planner, perception): (c, s, v) for c, s, v in tasks}
        for fut in as_completed(futs):
            results.append(fut.result())
            progress.advance(bar)
    order = {(c.label, s, v): i for i, (c, s, v) in enumerate(tasks)}
    results.sort(key=lambda r: order[(r["label"], r["seed"], r["velocity_scaling"])])
    return results


def summarize(results: list[dict]) -> dict:
    """Medians per (speed, config) and the ratios the benchmark exists for."""
    out: dict = {}
    for speed in sorted({r["velocity_scaling"] for r in results}, reverse=True):
        rows = {}
        for label in dict.fromkeys(r["label"] for r in results):
            rs = [r for r in results if r["label"] == label and r["velocity_scaling"] == speed]
            if not rs:
                continue
            rows[label] = {
                "robots": rs[0]["robots"],
                "makespan_median_s": statistics.median(r["makespan_s"] for r in rs),
                "makespan_min_s": min(r["makespan_s"] for r in rs),
                "makespan_max_s": max(r["makespan_s"] for r in rs),
                "idle_fraction_median": statistics.median(r["idle_fraction"] for r in rs),
                "protective_stops": sum(r["protective_stops"] for r in rs),
                "collisions": sum(r["collisions"] for r in rs),
                "min_separation_m": min(r["min_separation_m"] for r in rs),
                "all_removed": all(r["removed"] == r["total"] for r in rs),
                "all_in_correct_bin": all(r.get("in_correct_bin", r["total"]) == r["total"] for r in rs),
                "runs": len(rs),
            }
        alt = rows.get("alternating (paper)", {}).get("makespan_median_s")
        one = rows.get("concurrent, 1 robot", {}).get("makespan_median_s")
        for row in rows.values():
            row["ratio_vs_alternating"] = row["makespan_median_s"] / alt if alt else None
            row["speedup_vs_1_robot"] = one / row["makespan_median_s"] if one else None
        out[str(speed)] = rows
    return out


def print_summary(summary: dict, console: Console) -> None:
    for speed, rows in summary.items():
        t = Table(title=f"velocity scaling {speed} — medians over seeds")
        for col in ("configuration", "robots", "makespan s (min-max)", "vs alternating", "speed-up vs 1", "idle+wait", "stops", "collisions", "min sep m", "all removed, right bin"):
            t.add_column(col, justify="left" if col == "configuration" else "right")
        for label, r in rows.items():
            t.add_row(
                label,
                str(r["robots"]),
                f"{r['makespan_median_s']:.1f} ({r['makespan_min_s']:.1f}-{r['makespan_max_s']:.1f})",
                f"{r['ratio_vs_alternating']:.3f}" if r["ratio_vs_alternating"] else "-",
                f"{r['speedup_vs_1_robot']:.2f}x" if r["speedup_vs_1_robot"] else "-",
                f"{r['idle_fraction_median']:.2f}",
                str(r["protective_stops"]),
                str(r["collisions"]),
                f"{r['min_separation_m']:.3f}",
                ("yes" if r["all_removed"] else "NO") + ", " + ("yes" if r.get("all_in_correct_bin", True) else "NO"),
            )
        console.print(t)
        two = rows.get("concurrent, 2 robots")
        if two and float(speed) == 0.1:
            console.print(f"paper (alternating, RRTConnect): {PAPER_MAKESPAN_S} s; ours concurrent 2 robots: {two['makespan_median_s']:.1f} s = {two['makespan_median_s'] / PAPER_MAKESPAN_S:.3f} of it")


def plot(summary: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(summary), figsize=(6 * len(summary), 4), squeeze=False)
    for ax, (speed, rows) in zip(axes[0], summary.items()):
        labels = list(rows)
        med = [rows[k]["makespan_median_s"] for k in labels]
        lo = [rows[k]["makespan_median_s"] - rows[k]["makespan_min_s"] for k in labels]
        hi = [rows[k]["makespan_max_s"] - rows[k]["makespan_median_s"] for k in labels]
        ax.bar(range(len(labels)), med, yerr=[lo, hi], color=["#999"] + ["#3a7bd5"] * (len(labels) - 1))
        ax.set_xticks(range(len(labels)), [k.replace("concurrent, ", "") for k in labels], rotation=20)
        ax.set_ylabel("makespan (s)")
        ax.set_title(f"velocity scaling {speed}")
        if float(speed) == 0.1:
            ax.axhline(PAPER_MAKESPAN_S, color="r", ls="--", label="paper (541.9 s)")
            ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def _cmd(args) -> int:
    console = Console(width=140)
    seeds = list(range(args.seeds))
    speeds = [float(s) for s in args.speeds.split(",")]
    t0 = time.perf_counter()
    configs = CONFIGS
    if args.robots:
        keep = {int(x) for x in args.robots.split(",")}
        configs = tuple(c for c in CONFIGS if c.tree == "paper_alternating" or int(c.cell[-1]) in keep)
    results = run_bench(seeds, speeds, args.jobs, args.planner, configs, perception=args.perception)
    summary = summarize(results)
    console.print(f"perception: {', '.join(sorted({r['perception'] for r in results}))}; seeds {seeds}")
    print_summary(summary, console)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"seeds": seeds, "speeds": speeds, "summary": summary, "runs": results}, indent=2))
    plot(summary, out.with_suffix(".png"))
    console.print(f"{len(results)} episodes in {time.perf_counter() - t0:.0f} s; wrote {out} and {out.with_suffix('.png')}")
    return 0


def register(sub) -> None:
    b = sub.add_parser("bench", help="concurrency benchmark: alternating vs concurrent, 1-4 robots, two speeds")
    b.add_argument("--seeds", type=int, default=3, help="seeds 0..N-1 (default 3)")
    b.add_argument("--speeds", default="1.0,0.1", help="velocity scalings, comma-separated")
    b.add_argument("--jobs", type=int, default=2, help="episodes in parallel")
    b.add_argument("--planner", default=None)
    b.add_argument("--perception", choices=("oracle", "learned"), default=None, help="for every run (default: each cell's own)")
    b.add_argument("--robots", default="", help="robot counts to run, e.g. 1,2 (default: 1,2,3,4)")
    b.add_argument("--out", default="runs/bench.json")
    b.set_defaults(func=_cmd)
