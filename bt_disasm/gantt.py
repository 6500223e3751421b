"""Pictures of episodes: each robot's activity over sim time (``run --gantt``), and the benchmark's plots
(makespan against robot count and speed; per-object removal times in the paper's layout).

Why matplotlib with the Agg backend: PNGs on a machine without a display, and the import is paid only by
the commands that draw.
"""

from __future__ import annotations

import re
from pathlib import Path

from .activity import ACTIVITY_COLORS, KINDS

#: compute instants (looks, plans) take no sim time; they are drawn this wide so that they can be seen
INSTANT_WIDTH_S = 0.25


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _rgb(kind: str) -> tuple[float, float, float]:
    c = ACTIVITY_COLORS[kind]
    return ((c >> 24) & 255) / 255, ((c >> 16) & 255) / 255, ((c >> 8) & 255) / 255


def _short(name: str) -> str:
    return name.replace(" (given up)", "?").replace("Leaf_Cell_", "LC").replace("Battery_Top", "Top").replace("Battery_Module", "Module").replace("Screw_", "S").replace("Cable_", "C")


def draw_gantt(ax, report: dict, title: str | None = None) -> None:
    """One episode's activity spans on ``ax``: a lane per robot, the work spans coloured by kind, each removal
    bracketed above its lane with the object's name, looks and plans as thin marks under it."""
    spans = report.get("activity") or []
    robots = list(report["robots"])
    lane_h = 0.8
    for i, robot in enumerate(robots):
        y = len(robots) - 1 - i
        mine = [s for s in spans if s["robot"] == robot]
        by_kind: dict[str, list[tuple[float, float]]] = {}
        for s in mine:
            if s["kind"] in ("perceive", "plan") and s["t1"] - s["t0"] < INSTANT_WIDTH_S:
                continue
            by_kind.setdefault(s["kind"], []).append((s["t0"], s["t1"] - s["t0"]))
        for kind, bars in by_kind.items():
            ax.broken_barh(bars, (y - lane_h / 2, lane_h * 0.7), facecolors=_rgb(kind), edgecolor="none")
        # compute instants: ticks in the bottom strip of the lane
        for k, kind in enumerate(("perceive", "plan")):
            marks = [(s["t0"], max(INSTANT_WIDTH_S, s["t1"] - s["t0"])) for s in mine if s["kind"] == kind]
            if marks:
                ax.broken_barh(marks, (y - lane_h / 2 + lane_h * (0.72 + 0.14 * k), lane_h * 0.12), facecolors=_rgb(kind), edgecolor="none")
        # one removal: from its first to its last span with that object, named above the bars
        objs: dict[str, list[float]] = {}
        for s in mine:
            if s["object"]:
                o = objs.setdefault(s["object"], [s["t0"], s["t1"]])
                o[0], o[1] = min(o[0], s["t0"]), max(o[1], s["t1"])
        for name, (t0, t1) in objs.items():
            ax.text((t0 + t1) / 2, y + lane_h * 0.08, _short(name), ha="center", va="center", fontsize=6, rotation=90 if t1 - t0 < 2.5 else 0, clip_on=True)
    ax.set_yticks(range(len(robots)), list(reversed(robots)))
    ax.set_ylim(-0.6, len(robots) - 0.4)
    ax.set_xlim(0, max([s["t1"] for s in spans] + [report.get("makespan_s", 0.0), 1.0]) * 1.01)
    ax.set_xlabel("sim time (s)")
    ax.grid(axis="x", alpha=0.3)
    if title is None:
        title = (f"{report['tree']} on {report['cell']}, {report['pack']}, planner {report['planner']}, seed {report['seed']}, "
                 f"speed {report.get('velocity_scaling')}: makespan {report['makespan_s']:.1f} s")
    ax.set_title(title, fontsize=9)


def legend_handles():
    from matplotlib.patches import Patch

    return [Patch(color=_rgb(k), label=k + (" (instant, mark)" if k in ("perceive", "plan") else "")) for k in KINDS]


def plot_gantt(report: dict, path: Path | str, title: str | None = None) -> Path:
    """Write one episode's Gantt chart to ``path`` (PNG)."""
    plt = _plt()
    n = len(report["robots"])
    fig, ax = plt.subplots(figsize=(14, 1.2 + 1.1 * n))
    draw_gantt(ax, report, title)
    ax.legend(handles=legend_handles(), loc="upper center", bbox_to_anchor=(0.5, -0.28 if n <= 2 else -0.2), ncol=len(KINDS), fontsize=8, frameon=False)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_scaling(summary: dict, path: Path | str, paper_makespan_s: float | None = None) -> Path:
    """Median makespan (min-max bars) against robot count, one line per speed, the alternating tree as a mark;
    below it, where the speed-ups over one robot are known, the speed-up against robot count beside what the
    cell would reach if its arms never met (``scheduled``), the bound the packs leave, and N."""
    plt = _plt()
    gains = any(r.get("speedup_vs_1_robot") for rows in summary.values() for r in rows.values())
    fig, axes = plt.subplots(2 if gains else 1, len(summary), figsize=(5.5 * len(summary), 8 if gains else 4), squeeze=False)
    if gains:
        for ax, rows in zip(axes[1], summary.values()):
            _plot_gains(ax, rows)
    for ax, (speed, rows) in zip(axes[0], summary.items()):
        top = max(r["makespan_max_s"] for r in rows.values())
        ticks = {r["robots"] for r in rows.values()}
        for name, conc in _series(rows).items():
            xs = [n for n, _ in conc]
            med = [r["makespan_median_s"] for _, r in conc]
            lo = [r["makespan_median_s"] - r["makespan_min_s"] for _, r in conc]
            hi = [r["makespan_max_s"] - r["makespan_median_s"] for _, r in conc]
            ax.errorbar(xs, med, yerr=[lo, hi], marker="o", capsize=3, label="concurrent (default tree)" if name == "concurrent" else name)
        alt = rows.get("alternating (paper)")
        if alt:  # beside the concurrent point of the same robot count
            ax.errorbar([alt["robots"] + 0.12], [alt["makespan_median_s"]], yerr=[[alt["makespan_median_s"] - alt["makespan_min_s"]], [alt["makespan_max_s"] - alt["makespan_median_s"]]],
                        marker="s", color="#777", capsize=3, ls="none", label="alternating (paper's protocol)")
        if paper_makespan_s and abs(float(speed) - 0.1) < 1e-9:
            ax.axhline(paper_makespan_s, color="r", ls="--", label=f"paper ({paper_makespan_s} s)")
            top = max(top, paper_makespan_s)
        ax.set_xticks(sorted(ticks))
        ax.set_xlim(min(ticks) - 0.5, max(ticks) + 0.5)
        ax.set_xlabel("robots")
        ax.set_ylabel("makespan (s)")
        ax.set_ylim(0, top * 1.15)
        ax.set_title(f"velocity scaling {speed}")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _series(rows: dict) -> dict[str, list[tuple[int, dict]]]:
    """The summary's rows but the alternating tree's as lines: one per tree on the shipped cells ("concurrent, 2
    robots"), a cell of the user's a point of its own; (robot count, row), fewest robots first."""
    series: dict[str, list[tuple[int, dict]]] = {}
    for k, r in rows.items():
        if not k.startswith("alternating"):
            m = re.fullmatch(r"(.*), \d+ robots?", k)
            series.setdefault(m.group(1) if m else k, []).append((r["robots"], r))
    for conc in series.values():
        conc.sort(key=lambda x: x[0])
    return series


def _plot_gains(ax, rows: dict) -> None:
    """Speed-up over one robot against robot count, per tree: reached (solid), scheduled (dashed: arms that never
    meet), the bound (dotted) and N (thin): the gaps say what the packs cost and what the arms' meeting costs."""
    series = _series({k: r for k, r in rows.items() if r.get("speedup_vs_1_robot")})
    ns = sorted({n for conc in series.values() for n, _ in conc})
    if not ns:
        return
    ax.plot(ns, ns, color="#bbb", lw=1, label="N robots, nothing lost")
    for i, (name, conc) in enumerate(series.items()):
        color = f"C{i}"
        label = "concurrent (default tree)" if name == "concurrent" else name
        ax.plot([n for n, _ in conc], [r["speedup_vs_1_robot"] for _, r in conc], marker="o", color=color, label=f"{label}: reached")
        sched = [(n, r["speedup_scheduled"]) for n, r in conc if r.get("speedup_scheduled")]
        if sched:
            ax.plot(*zip(*([(1, 1.0)] + sched)), ls="--", marker=".", color=color, label=f"{label}: scheduled, arms never meeting")
        for n, r in conc:
            ax.annotate(f"{r['speedup_vs_1_robot']:.2f}x", (n, r["speedup_vs_1_robot"]), textcoords="offset points", xytext=(6, -12), fontsize=7, color=color)
    bound = sorted({(r["robots"], r["speedup_bound"]) for conc in series.values() for _, r in conc if r.get("speedup_bound")})
    if bound:
        ax.plot(*zip(*bound), ls=":", color="#555", label="bound (cover and chains)")
    ax.set_xticks(ns)
    ax.set_xlim(min(ns) - 0.5, max(ns) + 0.5)
    ax.set_ylim(0, max(ns) + 0.5)
    ax.set_xlabel("robots")
    ax.set_ylabel("speed-up over one robot (median over packs)")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)


def plot_removal_times(rows: list[dict], planners: list[str], path: Path | str) -> Path:
    """Per-object removal times in the paper's Table 1 order: one panel per planner, the paper's bars beside
    ours (alternating and concurrent trees), bars coloured by robot."""
    plt = _plt()
    fig, axes = plt.subplots(len(planners), 1, figsize=(14, 3.2 * len(planners)), squeeze=False)
    names = [r["object"] for r in rows]
    x = list(range(len(names)))
    series = (("paper", "paper", "#999999"), ("alternating", "ours, alternating", "#3a7bd5"), ("concurrent", "ours, concurrent", "#2ecc71"))
    w = 0.27
    for ax, planner in zip(axes[:, 0], planners):
        for k, (key, label, color) in enumerate(series):
            vals = [(r.get(planner, {}).get(key) or {}).get("removal_time_s") for r in rows]
            ax.bar([i + (k - 1) * w for i in x], [v or 0.0 for v in vals], w, color=color, label=label)
        ax.set_xticks(x, [_short(n) for n in names], fontsize=7, rotation=60)
        ax.set_ylabel("removal time (s)")
        ax.set_title(f"{planner}: per-object removal time (paper's Table 1 order)", fontsize=9)
        ax.legend(fontsize=8, ncol=3)
        ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
