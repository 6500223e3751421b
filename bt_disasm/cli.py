"""``bt-disasm``: run a disassembly tree on a cell and a pack, print the paper-style tables, write the
JSON report and the Rerun recording."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console

if TYPE_CHECKING:
    from .executor import Episode, RunOptions
    from .monitoring.groot2 import Groot2Server

EXIT_CODES = """\
exit status:
  0    success (run: every object in its right bin and no collision, the report's
       "complete": true; validate: every file valid)
  1    run: the episode ended otherwise (an object left, held, dropped or in a wrong bin,
       a collision, the time limit, a stall; the report gives a reason per object);
       perception eval: the accuracy targets were not met
  2    usage error, or a tree, cell, pack, plugin or output path that cannot be used
       (the message says where; checked before the run starts)
  130  interrupted (Ctrl-C or SIGTERM): the run stops at the next tick, the report
       (status INTERRUPTED) is written and the recording closed
"""


def _run(args: argparse.Namespace) -> int:
    from rich.progress import BarColumn, Progress, TextColumn

    from .config import ConfigError
    from .executor import Episode, RunOptions
    from .report import print_report
    from .treefile import TreeFileError
    from .treefile.parameters import parse_assignments
    from .treefile.plugins import PluginError

    console = Console(stderr=False, width=None if sys.stdout.isatty() else 120)
    err = Console(stderr=True, emoji=False)
    try:
        overrides = parse_assignments(args.set or [])
    except ValueError as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 2
    from .monitoring.groot2 import Groot2Error
    from .monitoring.realtime import RealtimePacer

    try:
        pacer = RealtimePacer(args.realtime) if args.realtime is not None else None
    except ValueError as e:
        err.print(f"error: {e}", style="red", markup=False)
        return 2
    if args.groot2 is not None and not 1 <= args.groot2 <= 65534:
        err.print(f"error: --groot2 {args.groot2}: a port is 1-65534 (Groot2 also takes the next one)", style="red", markup=False)
        return 2
    from .validation.options import output_problem

    problem = output_problem(Path(args.report), "--report")
    if not problem and not args.no_rrd and Path(args.report).resolve() == Path(args.rrd).resolve():
        problem = f"--report and --rrd both name {args.report}: one would overwrite the other"
    if problem:
        err.print(f"error: {problem}", style="red", markup=False, highlight=False, soft_wrap=True)
        return 2
    opts = RunOptions(
        overrides=overrides,
        plugins=tuple(args.plugin or ()),
        include_paths=tuple(args.include_path or ()),
        tree=args.tree,
        cell=args.cell,
        pack=args.pack,
        planner=args.planner,
        seed=args.seed,
        perception=args.perception,
        weights=args.weights,
        velocity_scaling=args.velocity_scaling,
        acceleration_scaling=args.acceleration_scaling,
        time_limit_s=args.time_limit,
        stall_s=args.stall_after,
        faults=args.faults,
        rrd=None if args.no_rrd else Path(args.rrd),
        gui=args.gui,
        charge_compute=args.charge_compute,
    )
    from .validation.options import option_problems

    problems = option_problems(opts)  # before anything is built or written
    if problems:
        for m in problems:
            err.print(f"error: {m}", style="red", markup=False, highlight=False, soft_wrap=True)
        return 2
    try:
        if opts.planner is not None:
            from .planning.ompl_planner import available_planners

            if opts.planner not in available_planners():
                import difflib

                near = difflib.get_close_matches(opts.planner, available_planners(), 1)
                hint = f" (did you mean {near[0]}?)" if near else ""
                err.print(f"error: unknown planner '{opts.planner}'{hint}; available: {', '.join(available_planners())}")
                return 2
        if opts.rrd is not None:
            opts.rrd.parent.mkdir(parents=True, exist_ok=True)
        with Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.fields[info]}"), console=err, transient=True, disable=args.quiet) as progress:
            task = progress.add_task("disassembling", total=None, info="")

            server = None

            def on_tick(info) -> None:
                if server is not None:
                    server.update()
                if pacer is not None:
                    pacer(info.sim_time)
                if info.tick % 15 == 0:
                    progress.update(task, total=info.total, completed=info.removed, info=f"{info.removed}/{info.total} removed · sim {info.sim_time:6.1f} s")

            episode = Episode(opts, on_tick)
            for text in episode.warnings:
                err.print(text, style="yellow", markup=False, highlight=False, soft_wrap=True)
            if args.groot2 is not None:
                server = _groot2_server(episode, opts, args.groot2)
                err.print(f"Groot2: serving the tree on port {args.groot2} (connect Groot2 or `btview` to "
                          f"localhost:{args.groot2})", markup=False, highlight=False)
            stats = None
            if args.show_tree:
                from .treefile.render import RunStats

                stats = RunStats()
                episode.tree.visitors.append(stats)
            from .interrupt import stop_on_signal

            out = Path(args.report)

            def write_report(rep: dict) -> None:
                out.parent.mkdir(parents=True, exist_ok=True)
                out.write_text(json.dumps(rep, indent=2))

            episode.on_report = write_report

            def stop(name: str) -> None:
                episode.stop_reason = name

            try:
                with stop_on_signal(stop, lambda m: err.print(m, style="yellow", markup=False, highlight=False)):
                    report = episode.run()
            except KeyboardInterrupt:  # a second Ctrl-C: abort at once
                part = f"; the recording so far is {opts.rrd}.part (it opens in rerun)" if opts.rrd is not None else ""
                err.print(f"aborted: no report{part}", style="red", markup=False, highlight=False, soft_wrap=True)
                return 130
            finally:
                if server is not None:
                    server.update()
                    server.close()
                episode.close()
    except (TreeFileError, ConfigError, FileNotFoundError, PluginError, Groot2Error) as e:
        err.print(str(e), style="red", markup=False, highlight=False, soft_wrap=True)  # one line per error
        return 2
    if not args.quiet:
        print_report(report, console)  # ends with how an unfinished run ended (the time limit, a stall, ...)
    if stats is not None:
        from .treefile.render import text_tree

        console.print(text_tree(episode.tree.root, stats=stats), markup=False, highlight=False)
    console.print(f"report: {out}")
    if report.get("recording_error"):
        err.print(f"error: the recording could not be closed: {report['recording_error']}", style="red", markup=False)
    elif opts.rrd is not None:
        console.print(f"recording: {opts.rrd}   (open it with: rerun {opts.rrd})")
    if args.gantt:
        from .gantt import plot_gantt

        console.print(f"gantt: {plot_gantt(report, args.gantt)}")
    if report["status"] == "INTERRUPTED":
        return 130
    return 0 if report["complete"] else 1


def _groot2_server(episode: Episode, opts: RunOptions, port: int) -> Groot2Server:
    """Serve *episode*'s tree over Groot2's protocol (see :mod:`bt_disasm.monitoring.groot2`)."""
    from .monitoring.groot2 import Groot2Server, describe_file
    from .treefile.plugins import extended_registry

    description = describe_file(str(episode.tree_file), episode.robot_names, episode.tree.root,
                                extended_registry(plugins=opts.plugins), opts.overrides, opts.include_paths)
    return Groot2Server(description, port)


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    ap = argparse.ArgumentParser(prog="bt-disasm", description=__doc__, epilog=EXIT_CODES,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = ap.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a disassembly episode", epilog=EXIT_CODES,
                         formatter_class=argparse.RawDescriptionHelpFormatter)
    run.add_argument("tree", nargs="?", default="disassembly", help="tree file path or shipped name (default: disassembly)")
    run.add_argument("--cell", default="ur10_x2", help="cell file or shipped name (default: ur10_x2)")
    run.add_argument("--pack", default="nissan_env200", help="pack file or shipped name (default: nissan_env200)")
    run.add_argument("--planner", default=None, help="OMPL planner by name (RRT, RRTConnect, RRTstar, PRM, BITstar, ...)")
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--perception", choices=["oracle", "learned"], default=None, help="oracle (segmentation buffer) or learned (the shipped torch model); default: the cell's")
    run.add_argument("--weights", default=None, metavar="FILE.pt", help="learned perception's weights (bt-disasm perception train --out); default: the cell's perception_weights, else the shipped ones")
    run.add_argument("--velocity-scaling", type=float, default=None)
    run.add_argument("--acceleration-scaling", type=float, default=None)
    run.add_argument("--time-limit", type=float, default=1200.0, help="sim-time limit in seconds")
    run.add_argument("--stall-after", type=float, default=None, metavar="S", help="end the run (FAILURE, with a stall report) when nothing was removed for S sim seconds (default: the cell's coordination.stall_s, 60)")
    run.add_argument("--report", default="runs/latest.json")
    run.add_argument("--rrd", default="runs/latest.rrd")
    run.add_argument("--no-rrd", action="store_true", help="do not record")
    run.add_argument("--gui", action="store_true", help="PyBullet GUI (needs a display)")
    run.add_argument("--gantt", default=None, metavar="FILE.png", help="draw each robot's activity over sim time (perceive, plan, move, grasp, drop, wait, idle)")
    run.add_argument("--charge-compute", action="store_true",
                     help="measured planning and perception time delays each robot's next move, as on a real robot (not reproducible to the tick)")
    run.add_argument("--groot2", nargs="?", const=1667, type=int, default=None, metavar="PORT",
                     help="serve the running tree over Groot2's protocol, as BehaviorTree.CPP's Groot2Publisher "
                          "(default port 1667; it also takes PORT+1); watch it with Groot2 or btview")
    run.add_argument("--realtime", nargs="?", const=1.0, type=float, default=None, metavar="FACTOR",
                     help="pace simulated time to wall time, FACTOR times as fast (default 1) so a person can watch")
    run.add_argument("--faults", default=None, metavar="SPEC",
                     help="inject faults, seeded by --seed: grasp=P,slip=P,detect=P,noise=MM,robot_down=NAME@T (or NAME@A-B: "
                          "a time drawn in [A, B]); on top of the cell's faults: block; 'none': no faults (docs/trees.md)")
    run.add_argument("--quiet", action="store_true")
    run.add_argument("--show-tree", action="store_true", help="after the run, print the tree with each node's final status and tick count")
    run.add_argument("--set", action="append", metavar="NAME=VALUE", help="tree parameter (a main-tree _ports entry, or Tree.name)")
    run.add_argument("--plugin", action="append", metavar="MODULE", help="import extra behaviour node types from MODULE")
    run.add_argument("-I", "--include-path", action="append", metavar="DIR", help="search path for tree includes")
    run.set_defaults(func=_run)
    # other command groups live in their own modules; each adds its sub-commands here
    for module in ("bt_disasm.treefile.commands", "bt_disasm.perception.commands", "bt_disasm.bench", "bt_disasm.packgen", "bt_disasm.soak"):
        try:
            mod = __import__(module, fromlist=["register"])
        except ModuleNotFoundError as e:
            if e.name != module:
                raise
            continue
        mod.register(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status (see EXIT_CODES)."""
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
