"""Paper-style tables (Tables 1 and 2: object, robot, removal time, path length; totals per robot)."""

from __future__ import annotations

from rich.console import Console
from rich.table import Table

# The paper's figures (shared/REFERENCE.md): alternating protocol, makespan = sum of per-object times.
PAPER = {
    "RRT": {"makespan_s": 543.06, "path_r1_cm": 3528.66, "path_r2_cm": 3397.33},
    "RRTConnect": {"makespan_s": 541.89, "path_r1_cm": 3531.10, "path_r2_cm": 3393.29},
    "RRTstar": {"makespan_s": 547.27, "path_r1_cm": 3532.93, "path_r2_cm": 3384.68},
}


def object_table(report: dict) -> Table:
    t = Table(title=f"Removal per object — {report['tree']} on {report['cell']}, planner {report['planner']}, seed {report['seed']}")
    t.add_column("#", justify="right")
    t.add_column("Object", no_wrap=True)
    t.add_column("Robot")
    t.add_column("Start (s)", justify="right")
    t.add_column("Removal time (s)", justify="right")
    t.add_column("Path length (cm)", justify="right")
    t.add_column("Bin", no_wrap=True)
    order = {n: i for i, n in enumerate(report["removal_order"])}
    rows = sorted(report["objects"], key=lambda o: order.get(o["name"], 10**6))
    for i, o in enumerate(rows, 1):
        ok = _mark(o)
        t.add_row(
            str(i),
            o["name"],
            o["robot"] or "-",
            f"{o['t_start']:.2f}" if o["t_start"] is not None else "-",
            f"{o['removal_time_s']:.2f}" if o["removal_time_s"] is not None else "-",
            f"{o['path_length_m'] * 100:.1f}" if o["path_length_m"] is not None else "-",
            f"{o['bin'] or '-'} {ok}" if o.get("reason") is None or o["bin"] else ok,
        )
    for name, r in report["robots"].items():
        t.add_row("", f"Total {name}", name, "", f"{r['removal_time_s']:.2f}", f"{r['path_length_m'] * 100:.1f}", f"{r['objects']} objects", style="bold")
    return t


def summary_table(report: dict) -> Table:
    from .paper import PAPER_SPEED

    speed = report.get("velocity_scaling")
    same_speed = speed is not None and abs(float(speed) - PAPER_SPEED) < 1e-9
    t = Table(title="Summary (ours vs the paper, whose robots take turns; the paper ran at velocity scaling 0.1)")
    t.add_column("")
    t.add_column(f"ours (velocity scaling {speed})", justify="right")
    t.add_column("paper (velocity scaling 0.1)" if same_speed else "paper (velocity scaling 0.1: NOT comparable)", justify="right")
    paper = PAPER.get(report["planner"], {})
    names = list(report["robots"])
    t.add_row("objects removed / in the right bin", f"{report['removed']}/{report['total']} · {report['in_correct_bin']}", "24/24")
    makespan = f"{report['makespan_s']:.2f}" if report.get("complete", True) else f"- (unfinished; last drop {report['makespan_s']:.2f})"
    t.add_row("makespan (s)", makespan, f"{paper.get('makespan_s', float('nan')):.2f}" if paper else "-")
    if len(names) >= 2 and paper:
        for k, n in enumerate(names[:2]):
            key = "path_r1_cm" if k == 0 else "path_r2_cm"
            t.add_row(f"path {n} (cm)", f"{report['robots'][n]['path_length_m'] * 100:.1f}", f"{paper[key]:.2f}")
    t.add_row("collisions", str(report["collisions"]), "-")
    t.add_row("min robot separation (m)", f"{report['min_separation_m']:.3f}", "-")
    pl = report["planning"]
    t.add_row("planning queries / failures", f"{pl['queries']} / {pl['failures']}", "-")
    t.add_row("planning median / p95 (ms)", f"{pl['median_ms']:.1f} / {pl['p95_ms']:.1f}", "-")
    t.add_row("wall-clock (s)", f"{report['wall_time_s']:.2f}", "-")
    wb = report.get("wall_breakdown_s")
    if wb:
        t.add_row("wall: startup / tree / planning / perception / physics / recording (s)",
                  " / ".join(f"{wb.get(k, 0.0):.1f}" for k in ("startup", "tree", "planning", "perception", "physics", "recording")), "-")
    return t


def _mark(o: dict) -> str:
    """✓ in its right bin; otherwise ✗ and why (wrong bin, held by a robot, time limit, ...)."""
    reason = o.get("reason")
    if reason is None and o["in_correct_bin"]:
        return "✓"
    if reason == "held" and o.get("held_by"):
        return f"✗ held by {o['held_by']}"
    return f"✗ {reason}" if reason else "✗"


def speed_note(report: dict) -> str:
    """One line that says whether the makespan above may be set beside the paper's."""
    from .paper import PAPER_SPEED

    speed = float(report.get("velocity_scaling") or 0.0)
    if abs(speed - PAPER_SPEED) < 1e-9:
        alt = "paper_alternating" in str(report.get("tree", ""))
        return ("Same speed as the paper (velocity scaling 0.1)" + ("; the alternating tree is the paper's protocol: like with like." if alt else
                "; this tree runs the robots concurrently, the paper's take turns (trees/paper_alternating.yaml is its protocol)."))
    return (f"The speeds differ: this run moved at velocity scaling {speed:g}, the paper's arms at {PAPER_SPEED}; the makespans are not "
            f"comparable. Run with --velocity-scaling {PAPER_SPEED}, or `bt-disasm bench --paper` for Tables 1 and 2 side by side.")


def print_report(report: dict, console: Console | None = None) -> None:
    console = console or Console()
    console.print(object_table(report))
    console.print(summary_table(report))
    from .outcome import end_message

    ending = end_message(report)
    if ending:
        console.print(ending, style="red", markup=False)
    console.print(speed_note(report), markup=False)
    if report.get("stall"):
        console.print(f"STALL at t={report['stall']['t']:.1f} s: {report['stall']['message']}", style="red", markup=False)
    faults = report.get("faults") or {}
    if faults.get("spec"):  # what was injected and what the trees recovered (bt_disasm.faults)
        kinds = [f"{k} {v['recovered']}/{v['injected']}" for k, v in faults["summary"].items() if v["injected"]]
        down = ", ".join(f"{r} at t={t:.1f} s" for r, t in faults["robots_down"].items())
        console.print(f"faults {faults['spec']}: recovered/injected " + (", ".join(kinds) or "none injected") + (f"; down: {down}" if down else "")
                      + (f"; only downed robots could take {', '.join(faults['only_down_robots_can_take'])}" if faults["only_down_robots_can_take"] else "")
                      + (f"; left to downed robots: {', '.join(faults['left_to_down_robots'])}" if faults.get("left_to_down_robots") else ""),
                      markup=False, highlight=False)
    yields = [text for _, text in report.get("yields", []) if " yields to " in text]
    if yields:
        console.print(f"{len(yields)} yield(s) resolved waits: " + "; ".join(yields[:3]) + (" ..." if len(yields) > 3 else ""), markup=False)
