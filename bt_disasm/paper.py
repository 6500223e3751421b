"""``bt-disasm bench --paper``: the paper's Tables 1 and 2 beside ours, per planner, at the paper's speed.

Why a module of its own: the paper's per-object figures are data (transcribed from shared/paper.txt, Tables
1 and 2), the comparison is a pure function of them and of episode results, and both the command and the
run summary (``report.py``) read them.

The paper's makespan is the sum of its per-object removal times (its robots take turns); ours is the time of
the last drop. For the alternating tree we also give the sum of our per-object times, the like-for-like
figure. The paper ran MoveIt at velocity scaling 0.1 (its arms move at a tenth of full speed), so we do too.
"""

from __future__ import annotations

import json
from pathlib import Path

PAPER_SPEED = 0.1
PLANNERS = ("RRT", "RRTConnect", "RRTstar")

# Table 1 (removal time, s) and Table 2 (path length, cm): object, robot, RRT, RRTConnect, RRTstar
TABLE1 = (
    ("Battery_Top", "ur10_1", 26.79, 26.87, 27.16),
    ("Screw_1", "ur10_2", 28.18, 27.93, 28.27),
    ("Screw_2", "ur10_1", 22.11, 21.72, 22.13),
    ("Screw_3", "ur10_2", 22.72, 23.31, 23.11),
    ("Screw_4", "ur10_1", 22.74, 22.73, 22.93),
    ("Cable_1", "ur10_2", 23.51, 23.52, 23.51),
    ("Cable_2", "ur10_1", 20.51, 21.18, 20.98),
    ("Leaf_Cell_1_1", "ur10_2", 23.11, 24.13, 23.51),
    ("Leaf_Cell_1_2", "ur10_1", 19.50, 19.38, 19.30),
    ("Leaf_Cell_1_3", "ur10_2", 23.51, 23.51, 24.52),
    ("Leaf_Cell_1_4", "ur10_1", 19.30, 19.12, 19.70),
    ("Leaf_Cell_1_5", "ur10_2", 23.92, 23.51, 23.71),
    ("Battery_Module", "ur10_1", 19.50, 19.50, 19.30),
    ("Leaf_Cell_1_6", "ur10_2", 24.39, 23.92, 24.92),
    ("Leaf_Cell_1_7", "ur10_1", 19.31, 19.50, 19.50),
    ("Leaf_Cell_1_8", "ur10_2", 22.70, 23.51, 23.32),
    ("Leaf_Cell_2_1", "ur10_1", 19.51, 19.38, 19.50),
    ("Leaf_Cell_2_2", "ur10_2", 24.92, 24.53, 25.13),
    ("Leaf_Cell_2_3", "ur10_1", 20.12, 20.71, 20.11),
    ("Leaf_Cell_2_4", "ur10_2", 26.52, 25.11, 25.72),
    ("Leaf_Cell_2_5", "ur10_1", 21.71, 21.70, 21.79),
    ("Leaf_Cell_2_6", "ur10_2", 22.99, 21.91, 23.32),
    ("Leaf_Cell_2_7", "ur10_1", 21.92, 21.71, 21.92),
    ("Leaf_Cell_2_8", "ur10_2", 23.58, 23.52, 23.93),
)
TABLE1_TOTAL_S = {"RRT": 543.06, "RRTConnect": 541.89, "RRTstar": 547.27}
TABLE2 = (
    ("Battery_Top", "ur10_1", 343.8, 343.4, 346.4),
    ("Screw_1", "ur10_2", 279.9, 281.6, 272.5),
    ("Screw_2", "ur10_1", 290.5, 289.6, 290.4),
    ("Screw_3", "ur10_2", 253.9, 258.4, 255.4),
    ("Screw_4", "ur10_1", 253.6, 254.1, 254.3),
    ("Cable_1", "ur10_2", 288.2, 287.3, 286.2),
    ("Cable_2", "ur10_1", 256.1, 256.7, 255.9),
    ("Leaf_Cell_1_1", "ur10_2", 279.3, 277.8, 280.2),
    ("Leaf_Cell_1_2", "ur10_1", 292.3, 292.2, 291.5),
    ("Leaf_Cell_1_3", "ur10_2", 284.0, 284.7, 284.3),
    ("Leaf_Cell_1_4", "ur10_1", 294.2, 295.5, 294.5),
    ("Leaf_Cell_1_5", "ur10_2", 290.2, 290.4, 291.7),
    ("Battery_Module", "ur10_1", 297.3, 297.3, 297.6),
    ("Leaf_Cell_1_6", "ur10_2", 295.5, 296.0, 296.2),
    ("Leaf_Cell_1_7", "ur10_1", 298.6, 299.7, 299.5),
    ("Leaf_Cell_1_8", "ur10_2", 291.5, 287.4, 279.3),
    ("Leaf_Cell_2_1", "ur10_1", 306.0, 305.2, 305.9),
    ("Leaf_Cell_2_2", "ur10_2", 281.1, 282.7, 281.8),
    ("Leaf_Cell_2_3", "ur10_1", 253.6, 253.9, 254.8),
    ("Leaf_Cell_2_4", "ur10_2", 288.5, 288.0, 288.7),
    ("Leaf_Cell_2_5", "ur10_1", 318.7, 319.7, 319.0),
    ("Leaf_Cell_2_6", "ur10_2", 277.5, 270.8, 284.3),
    ("Leaf_Cell_2_7", "ur10_1", 324.1, 323.8, 323.1),
    ("Leaf_Cell_2_8", "ur10_2", 287.7, 288.3, 285.2),
)
TABLE2_TOTAL_CM = {
    "RRT": {"ur10_1": 3528.66, "ur10_2": 3397.33},
    "RRTConnect": {"ur10_1": 3531.10, "ur10_2": 3393.29},
    "RRTstar": {"ur10_1": 3532.93, "ur10_2": 3384.68},
}
TREES = {"alternating": "paper_alternating", "concurrent": "disassembly"}


def paper_rows(planner: str) -> list[dict]:
    k = PLANNERS.index(planner)
    paths = {row[0]: row[2 + k] for row in TABLE2}
    return [{"object": o, "robot": r, "removal_time_s": t[k], "path_cm": paths[o]} for o, r, *t in TABLE1]


def _ratio(a: float | None, b: float | None) -> float | None:
    return round(a / b, 3) if a is not None and b else None


def _ours(result: dict) -> dict:
    by_name = {o["name"]: o for o in result["objects"]}
    return {
        "makespan_s": result["makespan_s"],
        "sum_removal_s": round(sum(o["removal_time_s"] or 0.0 for o in result["objects"]), 3),
        "removed": result["removed"],
        "total": result["total"],
        "collisions": result["collisions"],
        "path_cm": {n: round(m * 100, 1) for n, m in result["path_m"].items()},
        "by_name": by_name,
        "compute_charged_s": result.get("compute_charged_s"),
    }


def compare(results: list[dict]) -> dict:
    """The paper.json document from bench results: per planner the three makespans, per-object rows
    (paper / alternating / concurrent: robot, removal time, path, ratios) and per-robot path totals; with
    ``--charge-compute`` runs also the makespans with compute charged to the clock."""
    doc: dict = {"speed": PAPER_SPEED, "planners": {}}
    for planner in PLANNERS:
        runs = {}
        for r in results:
            if r["planner"] != planner:
                continue
            kind = "alternating" if r["tree"] == TREES["alternating"] else "concurrent"
            runs[(kind, bool(r.get("charge_compute")))] = _ours(r)
        if not runs:
            continue
        alt, conc = runs.get(("alternating", False)), runs.get(("concurrent", False))
        rows = []
        for p in paper_rows(planner):
            row = {"object": p["object"], "paper": {"robot": p["robot"], "removal_time_s": p["removal_time_s"], "path_cm": p["path_cm"]}}
            for kind, ours in (("alternating", alt), ("concurrent", conc)):
                o = ours["by_name"].get(p["object"]) if ours else None
                if o is None:
                    row[kind] = None
                    continue
                t, path = o["removal_time_s"], round(o["path_length_m"] * 100, 1) if o["path_length_m"] is not None else None
                row[kind] = {"robot": o["robot"], "removal_time_s": t, "path_cm": path,
                             "time_ratio": _ratio(t, p["removal_time_s"]), "path_ratio": _ratio(path, p["path_cm"])}
            rows.append(row)
        paper_s = TABLE1_TOTAL_S[planner]
        entry = {
            "paper_makespan_s": paper_s,
            "alternating_makespan_s": alt["makespan_s"] if alt else None,
            "alternating_sum_removal_s": alt["sum_removal_s"] if alt else None,
            "concurrent_makespan_s": conc["makespan_s"] if conc else None,
            "alternating_vs_paper": _ratio(alt["makespan_s"], paper_s) if alt else None,
            "concurrent_vs_paper": _ratio(conc["makespan_s"], paper_s) if conc else None,
            "concurrent_vs_alternating": _ratio(conc["makespan_s"], alt["makespan_s"]) if alt and conc else None,
            "paths_cm": {
                "paper": TABLE2_TOTAL_CM[planner],
                "alternating": alt["path_cm"] if alt else None,
                "concurrent": conc["path_cm"] if conc else None,
            },
            "complete": {k: (v["removed"] == v["total"] and not v["collisions"]) for (k, cc), v in runs.items() if not cc},
            "rows": rows,
        }
        for kind in ("alternating", "concurrent"):
            charged = runs.get((kind, True))
            if charged:
                entry[f"{kind}_charged_makespan_s"] = charged["makespan_s"]
                entry[f"{kind}_compute_charged_s"] = charged["compute_charged_s"]
        doc["planners"][planner] = entry
    return doc


def _f(x, fmt: str = "{:.2f}") -> str:
    return fmt.format(x) if x is not None else "-"


def markdown(doc: dict) -> str:
    """paper.md: the makespans, then Table 1 and Table 2 beside ours, per planner."""
    out = [f"# The paper's Tables 1 and 2 beside ours (velocity scaling {doc['speed']}, cell ur10_x2, pack nissan_env200)", ""]
    out += ["The paper's makespan is the sum of its per-object times (its robots take turns); ours is the time of the last drop.",
            "\"alt. sum\" is the sum of our per-object times on the alternating tree, the paper's own measure.", ""]
    charged = any("alternating_charged_makespan_s" in e or "concurrent_charged_makespan_s" in e for e in doc["planners"].values())
    head = "| planner | paper (s) | alternating (s) | alt. sum (s) | concurrent (s) | alternating / paper | concurrent / paper | concurrent / alternating |"
    sep = "|---|---:|---:|---:|---:|---:|---:|---:|"
    if charged:
        head += " alternating, compute charged (s) | concurrent, compute charged (s) |"
        sep += "---:|---:|"
    out += [head, sep]
    for planner, e in doc["planners"].items():
        line = (f"| {planner} | {e['paper_makespan_s']:.2f} | {_f(e['alternating_makespan_s'])} | {_f(e['alternating_sum_removal_s'])} | "
                f"{_f(e['concurrent_makespan_s'])} | {_f(e['alternating_vs_paper'], '{:.3f}')} | {_f(e['concurrent_vs_paper'], '{:.3f}')} | "
                f"{_f(e['concurrent_vs_alternating'], '{:.3f}')} |")
        if charged:
            line += f" {_f(e.get('alternating_charged_makespan_s'))} | {_f(e.get('concurrent_charged_makespan_s'))} |"
        out.append(line)
    out.append("")
    out += ["Path per robot (cm): paper / alternating / concurrent", "", "| planner | robot | paper | alternating | concurrent |", "|---|---|---:|---:|---:|"]
    for planner, e in doc["planners"].items():
        for robot, cm in e["paths_cm"]["paper"].items():
            a = (e["paths_cm"]["alternating"] or {}).get(robot)
            c = (e["paths_cm"]["concurrent"] or {}).get(robot)
            out.append(f"| {planner} | {robot} | {cm:.2f} | {_f(a, '{:.1f}')} | {_f(c, '{:.1f}')} |")
    out.append("")
    for planner, e in doc["planners"].items():
        out += [f"## {planner}: Table 1 (removal time, s) and Table 2 (path, cm), per object", "",
                "| object | paper robot | paper s | alt. robot | alt. s | alt./paper | conc. robot | conc. s | paper cm | alt. cm | alt./paper | conc. cm |",
                "|---|---|---:|---|---:|---:|---|---:|---:|---:|---:|---:|"]
        for r in e["rows"]:
            p, a, c = r["paper"], r["alternating"] or {}, r["concurrent"] or {}
            out.append(f"| {r['object']} | {p['robot']} | {p['removal_time_s']:.2f} | {a.get('robot') or '-'} | {_f(a.get('removal_time_s'))} | "
                       f"{_f(a.get('time_ratio'), '{:.3f}')} | {c.get('robot') or '-'} | {_f(c.get('removal_time_s'))} | {p['path_cm']:.1f} | "
                       f"{_f(a.get('path_cm'), '{:.1f}')} | {_f(a.get('path_ratio'), '{:.3f}')} | {_f(c.get('path_cm'), '{:.1f}')} |")
        out.append(f"| **total** | | **{e['paper_makespan_s']:.2f}** | | **{_f(e['alternating_sum_removal_s'])}** | "
                   f"{_f(_ratio(e['alternating_sum_removal_s'], e['paper_makespan_s']), '{:.3f}')} | | | | | | |")
        out.append("")
    return "\n".join(out) + "\n"


def write(doc: dict, out_dir: Path) -> tuple[Path, Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    j, m = out_dir / "paper.json", out_dir / "paper.md"
    j.write_text(json.dumps(doc, indent=2))
    m.write_text(markdown(doc))
    return j, m


def print_tables(doc: dict, console) -> None:
    """The makespans and path totals, then per planner the per-object table (rich)."""
    from rich.table import Table

    t = Table(title=f"The paper vs ours at velocity scaling {doc['speed']} (paper: sum of per-object times; ours: last drop)")
    for col in ("planner", "paper s", "alternating s", "alt. sum s", "concurrent s", "alt./paper", "conc./paper", "conc./alt.",
                "path R1 paper/alt./conc. cm", "path R2 paper/alt./conc. cm"):
        t.add_column(col, justify="left" if col == "planner" else "right")
    for planner, e in doc["planners"].items():
        paths = []
        for robot in ("ur10_1", "ur10_2"):
            pp = e["paths_cm"]["paper"][robot]
            a = (e["paths_cm"]["alternating"] or {}).get(robot)
            c = (e["paths_cm"]["concurrent"] or {}).get(robot)
            paths.append(f"{pp:.0f} / {_f(a, '{:.0f}')} / {_f(c, '{:.0f}')}")
        t.add_row(planner, f"{e['paper_makespan_s']:.2f}", _f(e["alternating_makespan_s"]), _f(e["alternating_sum_removal_s"]),
                  _f(e["concurrent_makespan_s"]), _f(e["alternating_vs_paper"], "{:.3f}"), _f(e["concurrent_vs_paper"], "{:.3f}"),
                  _f(e["concurrent_vs_alternating"], "{:.3f}"), *paths)
    console.print(t)
    for planner, e in doc["planners"].items():
        if "alternating_charged_makespan_s" in e or "concurrent_charged_makespan_s" in e:
            console.print(f"{planner}, compute charged to the clock: alternating {_f(e.get('alternating_charged_makespan_s'))} s, "
                          f"concurrent {_f(e.get('concurrent_charged_makespan_s'))} s (free compute: {_f(e['alternating_makespan_s'])} / "
                          f"{_f(e['concurrent_makespan_s'])} s)", markup=False)
    for planner, e in doc["planners"].items():
        tt = Table(title=f"{planner}: Table 1 and Table 2 beside ours (alternating / concurrent)")
        for col in ("object", "paper robot", "paper s", "alt. robot", "alt. s", "alt./paper", "conc. robot", "conc. s", "paper cm", "alt. cm", "conc. cm"):
            tt.add_column(col, justify="left" if "robot" in col or col == "object" else "right")
        for r in e["rows"]:
            p, a, c = r["paper"], r["alternating"] or {}, r["concurrent"] or {}
            tt.add_row(r["object"], p["robot"], f"{p['removal_time_s']:.2f}", a.get("robot") or "-", _f(a.get("removal_time_s")),
                       _f(a.get("time_ratio"), "{:.3f}"), c.get("robot") or "-", _f(c.get("removal_time_s")), f"{p['path_cm']:.1f}",
                       _f(a.get("path_cm"), "{:.1f}"), _f(c.get("path_cm"), "{:.1f}"))
        tt.add_row("total", "", f"{e['paper_makespan_s']:.2f}", "", _f(e["alternating_sum_removal_s"]), "", "", "", "", "", "", style="bold")
        console.print(tt)
        break  # one per-object table on screen; paper.md has every planner's


def run_paper(args, console) -> int:
    """``bench --paper``: 3 planners x 2 trees on ur10_x2 at the paper's speed (x2 with --charge-compute),
    on the chosen engine; prints the tables, writes paper.json, paper.md, runs.json/.csv and the pictures."""
    import time

    from .bench import Config, run_bench, write_csv
    from .gantt import plot_gantt, plot_removal_times

    t0 = time.perf_counter()
    out_dir = Path(args.out or "runs/paper")
    configs = (Config("alternating (paper)", TREES["alternating"], "ur10_x2"), Config("concurrent, 2 robots", TREES["concurrent"], "ur10_x2"))
    charge = (False, True) if args.charge_compute else (False,)
    seed = 0  # one run per planner and tree, as the paper reports
    results = run_bench([seed], [PAPER_SPEED], args.jobs, None, configs, perception=args.perception, engine=args.engine, address=args.address,
                        planners=list(PLANNERS), charge_compute=charge)
    doc = compare(results)
    doc["seed"] = seed
    doc["perception"] = sorted({r["perception"] for r in results})
    base = {(r["tree"], r["charge_compute"]): r for r in results if r["planner"] == PLANNERS[0]}
    same: dict[str, dict[str, bool]] = {}
    for r in results:
        b = base.get((r["tree"], r["charge_compute"]))
        if b is not None and r["planner"] != PLANNERS[0] and not r["charge_compute"]:
            kind = "alternating" if r["tree"] == TREES["alternating"] else "concurrent"
            same.setdefault(kind, {})[r["planner"]] = b["objects"] == r["objects"] and b["makespan_s"] == r["makespan_s"]
    doc["identical_to_RRT"] = same
    print_tables(doc, console)
    for kind, by in same.items():
        if by and all(by.values()):
            console.print(f"note: on the {kind} tree {', '.join(by)} gave exactly the RRT run: every move there succeeds as a straight joint-space "
                          "segment, which is tried before any planner.", markup=False)
    console.print(f"the other planners' per-object tables: {out_dir / 'paper.md'}", markup=False)
    j, m = write(doc, out_dir)
    pictures = [plot_removal_times([{"object": r["object"], **{p: doc["planners"][p]["rows"][i] for p in doc["planners"]}}
                                    for i, r in enumerate(next(iter(doc["planners"].values()))["rows"])], list(doc["planners"]), out_dir / "removal_times.png")]
    for r in results:
        if r["planner"] == "RRTConnect" and r.get("activity"):
            kind = "alternating" if r["tree"] == TREES["alternating"] else "concurrent"
            name = f"gantt_{kind}{'_charged' if r['charge_compute'] else ''}.png"
            pictures.append(plot_gantt({**r, "robots": r["per_robot"]}, out_dir / name,
                                       f"{kind} tree, RRTConnect, speed {PAPER_SPEED}{', compute charged' if r['charge_compute'] else ''}: makespan {r['makespan_s']:.1f} s"))
    for r in results:
        r.pop("activity", None)
    (out_dir / "runs.json").write_text(json.dumps(results, indent=2))
    write_csv(results, out_dir / "runs.csv")
    console.print(f"{len(results)} episodes in {time.perf_counter() - t0:.0f} s on engine {args.engine}; wrote {j}, {m}, {out_dir / 'runs.json'}, "
                  f"{out_dir / 'runs.csv'}, " + ", ".join(str(p) for p in pictures), markup=False)
    return 0
