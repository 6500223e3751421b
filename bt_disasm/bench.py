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
    faults: str | None = None  # --faults text (bt-disasm soak); None: none


CONFIGS = (
    Config("alternating (paper)", "paper_alternating", "ur10_x2"),
    Config("concurrent, 1 robot", "disassembly", "ur10_x1"),
    Config("concurrent, 2 robots", "disassembly", "ur10_x2"),
    Config("concurrent, 3 robots", "disassembly", "ur10_x3"),
    Config("concurrent, 4 robots", "disassembly", "ur10_x4"),
)


DEFAULT_PACK = "nissan_env200"


def _one(cfg: Config, seed: int, speed: float, planner: str | None, perception: str | None = None, pack: str = DEFAULT_PACK) -> dict:
    from .executor import RunOptions, run_episode

    t0 = time.perf_counter()
    r = run_episode(
        RunOptions(
            tree=cfg.tree, cell=cfg.cell, pack=pack, seed=seed, velocity_scaling=speed, planner=planner, perception=perception, time_limit_s=3000.0,
            faults=cfg.faults,
        )
    )
    faults = r.get("faults") or {}
    idle = [v["idle_fraction"] for v in r["robots"].values()]
    return {
        **asdict(cfg),
        "pack": pack,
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
        "stall": (r.get("stall") or {}).get("message"),
        "yields": len(r.get("yields", [])) // 2,
        "fault_summary": faults.get("summary") or {},
        "robots_down": faults.get("robots_down") or {},
        "wall_s": time.perf_counter() - t0,
    }


def run_bench(
    seeds: list[int],
    speeds: list[float],
    jobs: int,
    planner: str | None,
    configs=CONFIGS,
    console: Console | None = None,
    perception: str | None = None,
    packs: list[str] = (DEFAULT_PACK,),
    tasks: list[tuple] | None = None,
) -> list[dict]:
    """Every (config, seed, speed, pack) of the product, or the given ``tasks`` of that form, in a pool."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    console = console or Console(stderr=True)
    if tasks is None:
        tasks = [(c, s, v, pk) for v in speeds for pk in packs for c in configs for s in seeds]
    results: list[dict] = []
    columns = (TextColumn("[bold]episodes"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(), TextColumn("{task.fields[last]}"))
    with Progress(*columns, console=console) as progress, ProcessPoolExecutor(jobs, mp_context=get_context("spawn"), max_tasks_per_child=1) as pool:
        bar = progress.add_task("episodes", total=len(tasks), last="")
        futs = {pool.submit(_one, c, s, v, planner, perception, pk): (c, s, v, pk) for c, s, v, pk in tasks}
        for fut in as_completed(futs):
            r = fut.result()
            results.append(r)
            ok = "ok" if r["removed"] == r["total"] and not r["collisions"] else "INCOMPLETE"
            progress.update(bar, advance=1, last=f"{r['pack']} {r['cell']} {r['tree']}: {r['makespan_s']:.1f} s {ok}")
    order = {(c.label, s, v, pk): i for i, (c, s, v, pk) in enumerate(tasks)}
    results.sort(key=lambda r: order[(r["label"], r["seed"], r["velocity_scaling"], r["pack"])])
    return results


def _per_pack_ratio(rs: list[dict], base: list[dict], invert: bool = False) -> float | None:
    """Median over (pack, seed) of this configuration's makespan over the base configuration's on the same
    pack and seed (``invert``: base over this, a speed-up)."""
    by_key = {(r["pack"], r["seed"]): r["makespan_s"] for r in base}
    ratios = []
    for r in rs:
        b = by_key.get((r["pack"], r["seed"]))
        if b and r["makespan_s"] and r["removed"] == r["total"]:
            ratios.append(b / r["makespan_s"] if invert else r["makespan_s"] / b)
    return statistics.median(ratios) if ratios else None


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
                "completed": sum(1 for r in rs if r["removed"] == r["total"] and r.get("in_correct_bin", r["total"]) == r["total"]),
                "removed_pct": 100.0 * sum(r["removed"] for r in rs) / max(1, sum(r["total"] for r in rs)),
                "stalls": sum(1 for r in rs if r.get("stall")),
                "wall_median_s": statistics.median(r["wall_s"] for r in rs),
                "wall_max_s": max(r["wall_s"] for r in rs),
                "_runs": rs,
            }
        alt_rows = rows.get("alternating (paper)", {}).get("_runs")
        one_rows = rows.get("concurrent, 1 robot", {}).get("_runs")
        for row in rows.values():
            rs = row.pop("_runs")
            # on the same pack and seed, then the median: packs differ far more than configurations do
            row["ratio_vs_alternating"] = _per_pack_ratio(rs, alt_rows) if alt_rows else None
            row["speedup_vs_1_robot"] = _per_pack_ratio(rs, one_rows, invert=True) if one_rows else None
        out[str(speed)] = rows
    return out


def print_summary(summary: dict, console: Console, packs: int = 1) -> None:
    over = f"{packs} packs" if packs > 1 else "seeds"
    for speed, rows in summary.items():
        t = Table(title=f"velocity scaling {speed} — medians over {over} (ratios: median over packs and seeds of the same pack's ratio)")
        cols = ("configuration", "robots", "completed", "removed %", "makespan s (min-max)", "vs alternating", "speed-up vs 1", "idle+wait")
        cols += ("stops", "collisions", "stalls", "min sep m", "wall s/episode (max)")
        for col in cols:
            t.add_column(col, justify="left" if col == "configuration" else "right")
        for label, r in rows.items():
            t.add_row(
                label,
                str(r["robots"]),
                f"{r['completed']}/{r['runs']}",
                f"{r['removed_pct']:.1f}",
                f"{r['makespan_median_s']:.1f} ({r['makespan_min_s']:.1f}-{r['makespan_max_s']:.1f})",
                f"{r['ratio_vs_alternating']:.3f}" if r["ratio_vs_alternating"] else "-",
                f"{r['speedup_vs_1_robot']:.2f}x" if r["speedup_vs_1_robot"] else "-",
                f"{r['idle_fraction_median']:.2f}",
                str(r["protective_stops"]),
                str(r["collisions"]),
                str(r["stalls"]),
                f"{r['min_separation_m']:.3f}",
                f"{r['wall_median_s']:.1f} ({r['wall_max_s']:.1f})",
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
    from .packgen import parse_pack_list

    console = Console(width=160)
    err = Console(stderr=True)
    try:
        packs = parse_pack_list(args.packs) if args.packs else [DEFAULT_PACK]
        speeds = [float(s) for s in (args.speeds or ("1.0" if args.packs else "1.0,0.1")).split(",")]
    except ValueError as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 2
    n_seeds = args.seeds if args.seeds is not None else (1 if args.packs else 3)
    if n_seeds < 1 or args.jobs < 1 or any(not 0 < s <= 1 for s in speeds):
        err.print("error: --seeds and --jobs must be >= 1 and every speed in (0, 1]", style="red", markup=False)
        return 2
    seeds = list(range(n_seeds))
    t0 = time.perf_counter()
    configs = CONFIGS
    if args.robots:
        keep = {int(x) for x in args.robots.split(",")}
        configs = tuple(c for c in CONFIGS if c.tree == "paper_alternating" or int(c.cell[-1]) in keep)
    results = run_bench(seeds, speeds, args.jobs, args.planner, configs, perception=args.perception, packs=packs)
    summary = summarize(results)
    pk = f"{len(packs)} packs ({packs[0]} .. {packs[-1]})" if len(packs) > 1 else packs[0]
    console.print(f"perception: {', '.join(sorted({r['perception'] for r in results}))}; seeds {seeds}; pack {pk}")
    print_summary(summary, console, len(packs))
    for r in results:
        if r["removed"] != r["total"] or r["collisions"] or r.get("stall"):
            console.print(f"  {r['label']} on {r['pack']} seed {r['seed']}: {r['removed']}/{r['total']} removed, {r['collisions']} collisions"
                          + (f", stall: {r['stall']}" if r.get("stall") else ""), markup=False)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"seeds": seeds, "speeds": speeds, "packs": packs, "summary": summary, "runs": results}, indent=2))
    plot(summary, out.with_suffix(".png"))
    console.print(f"{len(results)} episodes in {time.perf_counter() - t0:.0f} s; wrote {out} and {out.with_suffix('.png')}")
    return 0


def register(sub) -> None:
    b = sub.add_parser("bench", help="concurrency benchmark: alternating vs concurrent, 1-4 robots, two speeds")
    b.add_argument("--seeds", type=int, default=None, help="seeds 0..N-1 (default 3; 1 with --packs)")
    b.add_argument("--speeds", default=None, help="velocity scalings, comma-separated (default 1.0,0.1; 1.0 with --packs)")
    b.add_argument("--packs", default="", help="packs to run on: generated:A-B, generated:S, pack files or names, comma-separated (default: nissan_env200)")
    b.add_argument("--jobs", type=int, default=2, help="episodes in parallel")
    b.add_argument("--planner", default=None)
    b.add_argument("--perception", choices=("oracle", "learned"), default=None, help="for every run (default: each cell's own)")
    b.add_argument("--robots", default="", help="robot counts to run, e.g. 1,2 (default: 1,2,3,4)")
    b.add_argument("--out", default="runs/bench.json")
    b.set_defaults(func=_cmd)
