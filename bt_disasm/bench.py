"""``bt-disasm bench``: the concurrency benchmark, measured side by side in one invocation.

Runs, on the same seeds, the paper's alternating tree and the default concurrent tree on the paper's cell,
and the default tree (or ``--tree``) on cells with 1, 2, 3 and 4 robots (or ``--cells``), at velocity scaling 1.0
and 0.1; prints makespans
(medians over the seeds), their ratios, idle fractions, protective stops, collisions and the minimum
separation, and writes every run to JSON (plus a plot). Each episode runs in a fresh process (PyBullet and
OMPL keep global state), several at a time.
"""

from __future__ import annotations

import functools
import json
import statistics
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from rich.console import Console
from rich.table import Table

from .coordination.bounds import speedup_bound as bounds_speedup

PAPER_MAKESPAN_S = 541.89  # RRTConnect, Table 1


@dataclass(frozen=True)
class Config:
    label: str
    tree: str
    cell: str
    faults: str | None = None  # --faults text (bt-disasm soak); None: none


ALTERNATING = "alternating (paper)"
DEFAULT_TREE = "disassembly"
SHIPPED_CELLS = ("ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4")
def config_label(tree: str, cell: str, cell_name: str, robots: int) -> str:
    """``concurrent, 2 robots`` for the shipped tree on a shipped cell; a tree of the user's goes by its file's
    stem, a cell of the user's by its name and robot count (``mine, pentagon_x5 (5 robots)``)."""
    name = "concurrent" if tree == DEFAULT_TREE else Path(tree).stem
    count = f"{robots} robot" + ("" if robots == 1 else "s")
    return f"{name}, {count}" if cell in SHIPPED_CELLS else f"{name}, {cell_name} ({count})"


def bench_configs(tree: str, cells: list[tuple[str, str, int]], keep: set[int] | None = None) -> tuple[Config, ...]:
    """The alternating tree on the paper's cell (the baseline), then ``tree`` on each of ``cells`` ((cell as
    given, its name, its robot count), in order) whose robot count is in ``keep`` (None: all). Why the tree and
    cells are options: a user benchmarks the tree and the cell they bring, beside the paper's protocol."""
    out = [Config(ALTERNATING, "paper_alternating", "ur10_x2")]
    for cell, name, robots in cells:
        if keep is None or robots in keep:
            out.append(Config(config_label(tree, cell, name, robots), tree, cell))
    return tuple(out)


# the default benchmark: "alternating (paper)", then "concurrent, 1 robot" .. "concurrent, 4 robots"
CONFIGS = bench_configs(DEFAULT_TREE, [(c, c, n) for n, c in enumerate(SHIPPED_CELLS, 1)])

DEFAULT_PACK = "nissan_env200"
DEFAULT_OUT = "runs/bench.json"


def _one(cfg: Config, seed: int, speed: float, planner: str | None, perception: str | None = None, pack: str = DEFAULT_PACK,
         charge_compute: bool = False, weights: str | None = None) -> dict:
    from .executor import RunOptions, run_episode

    t0 = time.perf_counter()
    r = run_episode(
        RunOptions(
            tree=cfg.tree, cell=cfg.cell, pack=pack, seed=seed, velocity_scaling=speed, planner=planner, perception=perception, time_limit_s=3000.0,
            charge_compute=charge_compute, weights=weights,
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
        "serial_s": r.get("serial_s"),
        "critical_path_s": r.get("critical_path_s"),
        "removed": r["removed"],
        "in_correct_bin": r["in_correct_bin"],
        "perception": r["perception"],
        "perception_weights": r.get("perception_weights"),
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
        "planner": r["planner"],
        "charge_compute": charge_compute,
        "compute_charged_s": r.get("compute_charged_s"),
        "objects": [{k: o[k] for k in ("name", "robot", "t_start", "t_grasp", "t_lifted", "t_drop", "t_end", "removal_time_s", "path_length_m", "in_correct_bin", "bin", "reason", "held_by")} for o in r["objects"]],
        "path_m": {n: v["path_length_m"] for n, v in r["robots"].items()},
        "activity": r.get("activity"),
        "wall_breakdown_s": r.get("wall_breakdown_s"),
        "fault_summary": faults.get("summary") or {},
        "robots_down": faults.get("robots_down") or {},
        "wall_s": time.perf_counter() - t0,
    }


#: fields of a bench result that depend on the machine, not on the episode
WALL_FIELDS = frozenset({"wall_s", "wall_breakdown_s", "activity", "task"})


def episode_fingerprint(r: dict) -> dict:
    """A result without its wall-clock fields (and the activity spans' measured compute): equal for the same
    episode on any engine and machine, unless compute is charged to the clock."""
    out = {k: v for k, v in r.items() if k not in WALL_FIELDS}
    out["activity"] = [{k: v for k, v in s.items() if k != "wall_s"} for s in r.get("activity") or []]
    return out


def run_bench(
    seeds: list[int],
    speeds: list[float],
    jobs: int,
    planner: str | None,
    configs=CONFIGS,
    console: Console | None = None,
    perception: str | None = None,
    packs: list[str] = (DEFAULT_PACK,),
    engine: str = "local",
    address: str | None = None,
    planners: list[str | None] | None = None,
    charge_compute: tuple[bool, ...] = (False,),
    tasks: list[tuple] | None = None,
    weights: str | None = None,
) -> list[dict]:
    """Every (speed, pack, configuration, seed, planner, charge) episode on ``engine``, or the given ``tasks``
    (tuples of ``_one``'s arguments: config, seed, speed, planner, perception, pack, charge[, weights]); in task order."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from .engines import run_tasks

    console = console or Console(stderr=True)
    planners = planners or [planner]
    if tasks is None:
        tasks = [(c, s, v, pl, perception, pk, cc, weights) for v in speeds for pk in packs for c in configs for s in seeds for pl in planners for cc in charge_compute]
    columns = (TextColumn("[bold]episodes"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(), TextColumn("{task.fields[last]}"))
    with Progress(*columns, console=console) as progress:
        bar = progress.add_task("episodes", total=len(tasks), last="")

        def done(r: dict) -> None:
            ok = "ok" if r["removed"] == r["total"] and not r["collisions"] else "INCOMPLETE"
            line = f"{r['pack']} {r['cell']} {r['tree']} {r['planner']}: {r['makespan_s']:.1f} s {ok}"
            progress.update(bar, advance=1, last=line)
            if not console.is_terminal:  # no live bar in a log file: one line per finished episode
                console.print(f"episode {int(progress.tasks[0].completed)}/{len(tasks)}: {line} ({r['wall_s']:.0f} s wall)", markup=False, highlight=False)

        results = run_tasks(_one_indexed, [(i, *t) for i, t in enumerate(tasks)], engine=engine, jobs=jobs, address=address, on_result=done)
    results.sort(key=lambda r: r["task"])
    return results


def _one_indexed(i: int, *task) -> dict:
    """``_one`` with the task's index in the result, so results come back in task order from any engine."""
    return {"task": i, **_one(*task)}


CSV_FIELDS = ("label", "tree", "cell", "pack", "seed", "planner", "velocity_scaling", "charge_compute", "robots", "makespan_s", "removed", "total",
              "in_correct_bin", "collisions", "protective_stops", "min_separation_m", "idle_fraction", "status", "stall", "yields", "perception", "wall_s")


def write_csv(results: list[dict], path: Path) -> None:
    """One row per episode (the JSON has everything; this is for spreadsheets and pandas)."""
    import csv

    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in results:
            w.writerow({k: r.get(k) for k in CSV_FIELDS})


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


def speedup_bound(one_robot: list[dict], n: int) -> float | None:
    """The most N robots could gain over one, median over packs and seeds (``coordination.bounds``): one
    robot's makespan T1 over the fastest N robots could be, no faster than the serial part (until one robot
    grasped what covers everything) plus the rest shared out, nor than the pack's critical path (what lies on or
    fastens an object goes first). An estimate, not a proof (N robots' bins may lie nearer than one robot's),
    but it shows how much of a speed-up the packs leave room for."""
    bounds = [bounds_speedup(r["makespan_s"], n, r.get("serial_s"), r.get("critical_path_s")) for r in one_robot
              if r["makespan_s"] and r.get("serial_s") is not None and r["removed"] == r["total"]]
    return statistics.median(bounds) if bounds else None


def scheduled_speedup(one_robot: list[dict], cell: str) -> float | None:
    """What ``cell``'s robots would gain over one robot if they never got in each other's way, median over
    packs and seeds (``coordination.bounds.scheduled_s``: the one-robot run's picks scheduled over the cell's
    robots, each object only by a robot with its bin and in reach). Between the bound and what a cell reaches:
    the gap down to it is the cost of whole picks, the lone cover robot and lifts; the gap below it, the arms'."""
    from .config import load_cell
    from .coordination.bounds import must_go_first, scheduled_s, takers

    try:
        c = load_cell(cell)
    except (OSError, ValueError):  # a cell that does not load was reported before the runs; here it only has no figure
        return None
    gains = []
    for r in one_robot:
        if not r["makespan_s"] or r["removed"] != r["total"] or not r.get("objects"):
            continue
        pack = _pack(r["pack"])
        if pack is None:
            continue
        t = scheduled_s(r["objects"], must_go_first(pack), takers(c, pack, c.coordination.reach_fraction), [rb.name for rb in c.robots])
        if t:
            gains.append(r["makespan_s"] / t)
    return statistics.median(gains) if gains else None


def _pack_checked(name: str):
    """A pack by name, checked (``InputError`` if it is not valid). A generated one is drawn once per process (it
    takes ~0.3 s, and the input check before the runs and the summary after them both need it; a seed always
    draws the same pack); a file is read each time (it may have been edited)."""
    from .validation import load_pack_checked

    return _generated(name) if name.startswith("generated:") else load_pack_checked(name)


@functools.lru_cache(maxsize=256)
def _generated(name: str):
    from .validation import load_pack_checked

    return load_pack_checked(name)


def _pack(name: str):
    """``_pack_checked``, or None if the pack does not load."""
    try:
        return _pack_checked(name)
    except (OSError, ValueError):
        return None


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
        alt_rows = rows.get(ALTERNATING, {}).get("_runs")
        # the speed-up is over the first one-robot configuration (ur10_x1 by default)
        one_rows = next((row["_runs"] for k, row in rows.items() if row["robots"] == 1 and k != ALTERNATING), None)
        for label, row in rows.items():
            rs = row.pop("_runs")
            # on the same pack and seed, then the median: packs differ far more than configurations do
            row["ratio_vs_alternating"] = _per_pack_ratio(rs, alt_rows) if alt_rows else None
            row["speedup_vs_1_robot"] = _per_pack_ratio(rs, one_rows, invert=True) if one_rows else None
            # what N robots at once could reach: nothing to measure the paper's protocol by, whose robots take turns
            concurrent = one_rows and label != ALTERNATING
            row["speedup_bound"] = speedup_bound(one_rows, row["robots"]) if concurrent else None
            cell = rs[0].get("cell")
            row["speedup_scheduled"] = scheduled_speedup(one_rows, cell) if concurrent and cell and row["robots"] > 1 else None
        out[str(speed)] = rows
    return out


def print_summary(summary: dict, console: Console, packs: int = 1) -> None:
    over = f"{packs} packs" if packs > 1 else "seeds"
    for speed, rows in summary.items():
        t = Table(title=f"velocity scaling {speed} — medians over {over} (ratios: median over packs and seeds of the same pack's ratio)")
        cols = ("configuration", "robots", "completed", "removed %", "makespan s (min-max)", "vs alternating", "speed-up vs 1", "bound", "scheduled",
                "idle+wait")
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
                f"{r['speedup_bound']:.2f}x" if r.get("speedup_bound") else "-",
                f"{r['speedup_scheduled']:.2f}x" if r.get("speedup_scheduled") else "-",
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
    from .engines import EngineError
    from .packgen import parse_pack_list

    console = Console(width=160)
    err = Console(stderr=True, emoji=False)
    if args.jobs < 1:
        err.print("error: --jobs must be >= 1", style="red", markup=False)
        return 2
    if args.address and args.engine != "ray":
        err.print("error: --address needs --engine ray", style="red", markup=False)
        return 2
    if args.paper and (args.tree != DEFAULT_TREE or args.cells or args.robots):
        err.print("error: --paper runs the paper's cell and its two trees; --tree, --cells and --robots do not apply to it",
                  style="red", markup=False, soft_wrap=True)
        return 2
    try:
        if args.paper:
            from .paper import run_paper

            return run_paper(args, console)
    except EngineError as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 2
    try:
        packs = parse_pack_list(args.packs) if args.packs else [DEFAULT_PACK]
        speeds = [float(s) for s in (args.speeds or ("1.0" if args.packs else "1.0,0.1")).split(",")]
    except ValueError as e:
        e = ValueError(f"--speeds {args.speeds}: every speed is a number in (0, 1]") if "float" in str(e) else e
        err.print(f"error: {e}", style="red", markup=False, soft_wrap=True)
        return 2
    n_seeds = args.seeds if args.seeds is not None else (1 if args.packs else 3)
    if n_seeds < 1 or any(not 0 < s <= 1 for s in speeds):  # (--jobs is checked above)
        err.print("error: --seeds must be >= 1 and every speed in (0, 1]", style="red", markup=False)
        return 2
    seeds = list(range(n_seeds))
    t0 = time.perf_counter()
    cell_args = [c.strip() for c in args.cells.split(",") if c.strip()] if args.cells else list(SHIPPED_CELLS)
    cells, problems = _load_cells(cell_args)
    if problems:
        for m in problems:
            err.print(m, style="red", markup=False, highlight=False, soft_wrap=True)
        return 2
    keep = None
    if args.robots:
        counts = sorted({n for _, _, n in cells})
        wrong = [x for x in args.robots.split(",") if not x.strip().isdigit() or int(x) not in counts]
        if wrong:
            err.print(f"error: --robots {args.robots}: the cells' robot counts are {', '.join(map(str, counts))}", style="red", markup=False)
            return 2
        keep = {int(x) for x in args.robots.split(",")}
    configs = bench_configs(args.tree, cells, keep)
    problems = input_problems(configs, packs, out=Path(args.out or DEFAULT_OUT), planner=args.planner, perception=args.perception,
                              weights=args.weights)  # before hours of episodes, not after
    if problems:
        for m in problems:
            err.print(m, style="red", markup=False, highlight=False, soft_wrap=True)
        return 2
    try:
        results = run_bench(seeds, speeds, args.jobs, args.planner, configs, perception=args.perception, packs=packs, engine=args.engine,
                            address=args.address, charge_compute=(False, True) if args.charge_compute else (False,),
                            weights=args.weights)
    except EngineError as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 2
    charged = [r for r in results if r["charge_compute"]]
    results = [r for r in results if not r["charge_compute"]]
    summary = summarize(results)
    pk = f"{len(packs)} packs ({packs[0]} .. {packs[-1]})" if len(packs) > 1 else packs[0]
    console.print(f"perception: {', '.join(sorted({r['perception'] for r in results}))}; seeds {seeds}; pack {pk}")
    print_summary(summary, console, len(packs))
    for r in results:
        if r["removed"] != r["total"] or r["collisions"] or r.get("stall"):
            console.print(f"  {r['label']} on {r['pack']} seed {r['seed']}: {r['removed']}/{r['total']} removed, {r['collisions']} collisions"
                          + (f", stall: {r['stall']}" if r.get("stall") else ""), markup=False)
    doc = {"seeds": seeds, "speeds": speeds, "packs": packs, "engine": args.engine, "summary": summary}
    if charged:
        doc["summary_compute_charged"] = summarize(charged)
        console.print("with measured planning and perception charged to the clock (--charge-compute):")
        print_summary(doc["summary_compute_charged"], console, len(packs))
    out = Path(args.out or DEFAULT_OUT)
    out.parent.mkdir(parents=True, exist_ok=True)
    pictures = write_pictures(results, summary, out)
    for r in results + charged:  # the spans of the drawn episodes are in their pictures; the rest would bloat the JSON
        r.pop("activity", None)
    out.write_text(json.dumps({**doc, "runs": results + charged}, indent=2))
    write_csv(results + charged, out.with_suffix(".csv"))
    console.print(f"{len(results) + len(charged)} episodes in {time.perf_counter() - t0:.0f} s on engine {args.engine}; wrote {out}, "
                  f"{out.with_suffix('.csv')}, {', '.join(str(p) for p in pictures)}")
    return 0


def _load_cells(given: list[str]) -> tuple[list[tuple[str, str, int]], list[str]]:
    """(cell as given, its name, its robot count) for each ``--cells`` entry, and every problem of those files."""
    from .validation import InputError, load_cell_checked

    cells, problems = [], []
    for c in dict.fromkeys(given):
        try:
            cfg = load_cell_checked(c)
        except InputError as e:  # a missing file too, at FILE:1:1
            problems += [str(d) for d in e.errors]
            continue
        cells.append((c, cfg.name, len(cfg.robots)))
    return cells, problems


def input_problems(configs, packs: list[str], *, out: Path, planner: str | None, perception: str | None,
                   weights: str | None = None) -> list[str]:
    """Every pack in every cell the episodes will use, each tree against each cell (and each pack's zones), the
    planner, the weights and the output path: all problems at once, before hours of episodes (bench, soak)."""
    from types import SimpleNamespace

    from .resources import resolve_named
    from .validation import InputError, check_together, load_cell_checked, tree_errors, tree_pack_errors
    from .validation.options import output_problem, weights_option_problem

    msgs: list[str] = []
    pairs = sorted({(c.tree, c.cell) for c in configs})
    for tree in sorted({t for t, _ in pairs}):
        try:
            resolve_named(tree, "trees")
        except FileNotFoundError as e:
            msgs.append(f"error: --tree {tree}: {e}")
    problem = output_problem(out, "--out")
    if problem:
        msgs.append(f"error: {problem}")
    if planner is not None:
        from .planning.ompl_planner import available_planners

        if planner not in available_planners():
            msgs.append(f"error: --planner {planner}: unknown (available: {', '.join(available_planners())})")
    problem = weights_option_problem(weights, perception)
    if problem:
        msgs.append(f"error: {problem}")
    cells = {}
    for c in sorted({c for _, c in pairs}):
        try:
            cells[c] = load_cell_checked(c)
        except InputError as e:
            msgs += [str(d) for d in e.errors]
    pairs = [(t, c) for t, c in pairs if c in cells]
    for tree, c in pairs:
        opts = SimpleNamespace(tree=tree, cell=c, plugins=(), overrides={}, include_paths=())
        msgs += [str(d) for d in tree_errors(opts, cells[c]) if str(d) not in msgs]  # one tree on two cells: once
    for name in packs:
        try:
            pack = _pack_checked(name)
        except InputError as e:
            msgs += [str(d) for d in e.errors]
            continue
        for cell in cells.values():
            msgs += [str(d) for d in check_together(cell, pack, perception)]
        for tree, c in pairs:
            msgs += [str(d) for d in tree_pack_errors(tree, [r.name for r in cells[c].robots], pack) if str(d) not in msgs]
    return msgs


def write_pictures(results: list[dict], summary: dict, out: Path) -> list[Path]:
    """The bar plot (``out``.png), makespan against robot count and speed (``out``_scaling.png), and one Gantt
    chart per configuration and speed, of its first pack and seed (``out``_gantt/)."""
    from .gantt import plot_gantt, plot_scaling

    pictures = [out.with_suffix(".png"), out.with_name(out.stem + "_scaling.png")]
    plot(summary, pictures[0])
    plot_scaling(summary, pictures[1], PAPER_MAKESPAN_S)
    gdir = out.with_name(out.stem + "_gantt")
    drawn: set[tuple] = set()
    for r in results:
        key = (r["label"], r["velocity_scaling"])
        if key in drawn or not r.get("activity"):
            continue
        drawn.add(key)
        name = f"{r['label'].replace(', ', '_').replace(' ', '_').replace('(', '').replace(')', '')}_v{r['velocity_scaling']}.png"
        plot_gantt({**r, "robots": r["per_robot"], "tree": r["tree"]}, gdir / name,
                   f"{r['label']} on {r['pack']}, seed {r['seed']}, speed {r['velocity_scaling']}: makespan {r['makespan_s']:.1f} s")
    if drawn:
        pictures.append(gdir)
    return pictures


def register(sub) -> None:
    b = sub.add_parser("bench", help="concurrency benchmark: alternating vs concurrent, 1-4 robots, two speeds")
    b.add_argument("--seeds", type=int, default=None, help="seeds 0..N-1 (default 3; 1 with --packs)")
    b.add_argument("--speeds", default=None, help="velocity scalings, comma-separated (default 1.0,0.1; 1.0 with --packs)")
    b.add_argument("--packs", default="", help="packs to run on: generated:A-B, generated:S, pack files or names, comma-separated (default: nissan_env200)")
    b.add_argument("--jobs", type=int, default=2, help="episodes in parallel")
    b.add_argument("--planner", default=None)
    b.add_argument("--perception", choices=("oracle", "learned"), default=None, help="for every run (default: each cell's own)")
    b.add_argument("--weights", default=None, metavar="FILE.pt", help="learned perception's weights for every run (default: each cell's)")
    b.add_argument("--robots", default="", help="robot counts to run, e.g. 1,2 (default: every cell's)")
    b.add_argument("--tree", default=DEFAULT_TREE, help="tree file or shipped name the concurrent rows run (default: disassembly); "
                   "the alternating row always runs the paper's protocol")
    b.add_argument("--cells", default="", help="cell files or shipped names for the concurrent rows, comma-separated "
                   "(default: ur10_x1,ur10_x2,ur10_x3,ur10_x4); the speed-up is over the first one-robot cell among them")
    b.add_argument("--out", default=None, help="results JSON (default runs/bench.json; with --paper a folder, default runs/paper)")
    b.add_argument("--paper", action="store_true",
                   help="the paper's Tables 1 and 2 beside ours: RRT, RRTConnect, RRTstar, alternating and concurrent trees, at velocity scaling 0.1")
    b.add_argument("--engine", choices=("local", "ray"), default="local", help="local process pool, or Ray (pip install 'bt_disasm[ray]')")
    b.add_argument("--address", default=None, help="with --engine ray: an existing cluster (e.g. ray://head:10001 or auto); default a local Ray")
    b.add_argument("--charge-compute", action="store_true",
                   help="also run every episode with measured planning and perception delaying each robot's moves, and report both")
    b.set_defaults(func=_cmd)
