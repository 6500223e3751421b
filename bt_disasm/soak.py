"""``bt-disasm soak``: many episodes over generated packs, optionally with injected faults, and a summary of
what held: objects removed, collisions, stalls, faults injected and recovered, and the makespan penalty of the
faults against the same packs and seeds without them.

Why on top of the benchmark's pool (``bt_disasm.bench.run_bench``): the same fresh process per episode, the same
``--packs`` syntax and the same per-episode record; a soak only chooses other episodes and sums up other things.
"""

from __future__ import annotations

import json
import math
import statistics
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from .bench import Config, _per_pack_ratio, input_problems, run_bench

FAULTY, FAULT_FREE = "with faults", "fault-free"
KINDS = ("grasp", "slip", "detect", "robot_down")


def episodes(n: int, packs: list[str] | None) -> list[tuple[str, int]]:
    """The first ``n`` (pack, seed) pairs: without ``packs`` generated packs 0..n-1 at seed 0; with them every
    pack at seed 0, then every pack at seed 1, and so on."""
    if not packs:
        return [(f"generated:{i}", 0) for i in range(n)]
    rounds = math.ceil(n / len(packs))
    return [(pk, s) for s in range(rounds) for pk in packs][:n]


def summarize(results: list[dict]) -> dict:
    """One row per configuration (with faults, fault-free): totals, medians and the penalty of the faults."""
    rows: dict[str, dict] = {}
    for label in (FAULTY, FAULT_FREE):
        rs = [r for r in results if r["label"] == label]
        if not rs:
            continue
        done = [r for r in rs if r["removed"] == r["total"] and r["in_correct_bin"] == r["total"]]
        faults = {k: {"injected": sum(r["fault_summary"].get(k, {}).get("injected", 0) for r in rs),
                      "recovered": sum(r["fault_summary"].get(k, {}).get("recovered", 0) for r in rs)} for k in KINDS}
        rows[label] = {
            "episodes": len(rs),
            "completed": len(done),
            "removed": sum(r["removed"] for r in rs),
            "in_correct_bin": sum(r["in_correct_bin"] for r in rs),
            "total": sum(r["total"] for r in rs),
            "removed_pct": 100.0 * sum(r["removed"] for r in rs) / max(1, sum(r["total"] for r in rs)),
            "collisions": sum(r["collisions"] for r in rs),
            "episodes_with_collisions": sum(1 for r in rs if r["collisions"]),
            "protective_stops": sum(r["protective_stops"] for r in rs),
            "stalls": sum(1 for r in rs if r.get("stall")),
            "makespan_median_s": statistics.median(r["makespan_s"] for r in rs),
            "makespan_max_s": max(r["makespan_s"] for r in rs),
            "faults": faults,
            "faults_injected": sum(f["injected"] for f in faults.values()),
            "faults_recovered": sum(f["recovered"] for f in faults.values()),
            "wall_median_s": statistics.median(r["wall_s"] for r in rs),
        }
    faulty, free = rows.get(FAULTY), rows.get(FAULT_FREE)
    if faulty and free:
        base = [r for r in results if r["label"] == FAULT_FREE]
        faulty["makespan_penalty"] = faulty["makespan_median_s"] / free["makespan_median_s"] if free["makespan_median_s"] else None
        faulty["makespan_penalty_per_episode_median"] = _per_pack_ratio([r for r in results if r["label"] == FAULTY], base)
    return rows


def print_summary(rows: dict, console: Console, title: str) -> None:
    t = Table(title=title)
    cols = ("", "episodes", "completed", "removed", "in right bin", "collisions", "stalls", "stops",
            "faults injected", "recovered", "makespan median s (max)", "penalty (median / per episode)", "wall s/ep")
    for c in cols:
        t.add_column(c, justify="left" if not c else "right")
    for label, r in rows.items():
        inj = ", ".join(f"{k} {v['injected']}" for k, v in r["faults"].items() if v["injected"]) or "0"
        rec = ", ".join(f"{k} {v['recovered']}" for k, v in r["faults"].items() if v["injected"]) or "-"
        pen = "-"
        if r.get("makespan_penalty"):
            per = r.get("makespan_penalty_per_episode_median")
            pen = f"{r['makespan_penalty']:.3f} / {per:.3f}" if per else f"{r['makespan_penalty']:.3f}"
        t.add_row(
            label, str(r["episodes"]), f"{r['completed']}/{r['episodes']}", f"{r['removed']}/{r['total']} ({r['removed_pct']:.1f} %)",
            str(r["in_correct_bin"]), str(r["collisions"]), str(r["stalls"]), str(r["protective_stops"]), inj, rec,
            f"{r['makespan_median_s']:.1f} ({r['makespan_max_s']:.1f})", pen, f"{r['wall_median_s']:.1f}",
        )
    console.print(t)


def _cmd(args) -> int:
    from .faults.spec import FaultSpec, FaultSpecError
    from .packgen import parse_pack_list

    console = Console(width=180)
    err = Console(stderr=True)
    try:
        packs = parse_pack_list(args.packs) if args.packs else None
        spec = FaultSpec.parse(args.faults) if args.faults else FaultSpec()
    except (ValueError, FaultSpecError) as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 2
    if args.episodes < 1 or args.jobs < 1:
        err.print("error: --episodes and --jobs must be >= 1", style="red", markup=False)
        return 2
    if args.planner is not None:
        from .planning.ompl_planner import available_planners

        if args.planner not in available_planners():
            err.print(f"error: unknown planner '{args.planner}'; available: {', '.join(available_planners())}", style="red", markup=False)
            return 2
    from .config import ConfigError, load_cell
    from .faults.runtime import build_faults

    try:
        build_faults(load_cell(args.cell), args.faults, 0)  # a robot the cell lacks fails here, not in every episode
    except (ConfigError, FileNotFoundError) as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 2
    eps = episodes(args.episodes, packs)
    configs = [Config(FAULTY, args.tree, args.cell, args.faults)] if spec.active else []
    if not spec.active or not args.no_baseline:
        configs.append(Config(FAULT_FREE, args.tree, args.cell, None))
    problems = input_problems(configs, list(dict.fromkeys(pack for pack, _ in eps)), out=Path(args.out), planner=args.planner,
                              perception=args.perception)
    if problems:  # before the first episode: a tree error used to end the soak in a worker's traceback
        for m in problems:
            err.print(m, style="red", markup=False, highlight=False, soft_wrap=True)
        return 2
    tasks = [(c, seed, 1.0, args.planner, args.perception, pack, False) for c in configs for pack, seed in eps]
    t0 = time.perf_counter()
    results = run_bench([], [1.0], args.jobs, args.planner, configs, perception=args.perception, tasks=tasks)
    rows = summarize(results)
    perception = ", ".join(sorted({r["perception"] for r in results}))
    planner = args.planner or "the cell's"
    title = (f"soak: {len(eps)} episodes ({eps[0][0]} .. {eps[-1][0]}, seeds {sorted({s for _, s in eps})}) on {args.cell}, "
             f"planner {planner}, perception {perception}, faults {spec.describe()}")
    print_summary(rows, console, title)
    bad = [r for r in results if r["removed"] != r["total"] or r["in_correct_bin"] != r["total"] or r["collisions"]]
    for r in bad:
        console.print(f"  {r['label']}: {r['pack']} seed {r['seed']}: {r['removed']}/{r['total']} removed, {r['in_correct_bin']} in the right bin, "
                      f"{r['collisions']} collisions" + (f"; robots down {r['robots_down']}" if r["robots_down"] else "")
                      + (f"; stall: {r['stall'][:160]}" if r.get("stall") else ""), markup=False)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"episodes": [list(e) for e in eps], "cell": args.cell, "tree": args.tree, "planner": args.planner,
                               "perception": perception, "faults": spec.describe(), "summary": rows, "runs": results}, indent=2))
    console.print(f"{len(results)} episodes in {time.perf_counter() - t0:.0f} s; wrote {out}")
    return 0 if not bad else 1


def register(sub) -> None:
    s = sub.add_parser("soak", help="many episodes over generated packs, with injected faults and their penalty",
                       description=__doc__.split("\n\n")[0])
    s.add_argument("--episodes", type=int, default=20, help="episodes (default 20): generated packs 0..N-1 at seed 0, or the --packs in turn, seed by seed")
    s.add_argument("--packs", default="", help="generated:A-B, generated:S, pack files or names, comma-separated")
    s.add_argument("--faults", default=None, metavar="SPEC", help="grasp=P,slip=P,detect=P,noise=MM,robot_down=NAME@T (see bt-disasm run --help); "
                   "the same episodes also run without faults for the makespan penalty")
    s.add_argument("--no-baseline", action="store_true", help="with --faults: skip the fault-free runs (no penalty)")
    s.add_argument("--planner", default=None, help="OMPL planner (RRT, RRTConnect, RRTstar, ...; default: the cell's)")
    s.add_argument("--cell", default="ur10_x2")
    s.add_argument("--tree", default="disassembly")
    s.add_argument("--perception", choices=("oracle", "learned"), default=None, help="default: the cell's")
    s.add_argument("--jobs", type=int, default=2, help="episodes in parallel")
    s.add_argument("--out", default="runs/soak.json")
    s.set_defaults(func=_cmd)
