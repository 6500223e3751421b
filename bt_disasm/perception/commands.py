"""``bt-disasm perception``: render a labelled dataset, train the learned model, evaluate it.

Why one command group: the three steps share seeds and folders; ``train`` renders what it needs when the
dataset folders are missing, so one command reproduces the shipped weights from nothing.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
from pathlib import Path

from rich.console import Console

DEFAULT_TRAIN_SEED, DEFAULT_TRAIN_COUNT = 1, 2400
DEFAULT_EVAL_SEED, DEFAULT_EVAL_COUNT = 1001, 300
DATA_ROOT = Path("runs/perception")
DEFAULT_OUT = "assets/models/segnet_rgbd.pt"
DEFAULT_CELL = "ur10_x2"  # the cell the standard train/eval sets are rendered in


def pack_tag(pack: str | None) -> str:
    """A folder-name part for a ``--pack`` argument (``generated:100-149`` -> ``generated100-149``)."""
    import re

    return re.sub(r"[^A-Za-z0-9_.+-]+", "", (pack or "").replace(",", "+").replace("/", "_"))[:60]


def default_folder(seed: int, count: int, cell: str = DEFAULT_CELL, pack: str | None = None) -> Path:
    """Where a dataset of ``seed``/``count`` rendered in ``cell`` (of the packs ``pack`` names; unset: the shipped
    pack) lives by default (the standard x2 sets of the shipped pack keep their old names)."""
    if pack:
        return DATA_ROOT / f"data_{cell}_{pack_tag(pack)}_seed{seed}_n{count}"
    return DATA_ROOT / (f"data_seed{seed}_n{count}" if cell == DEFAULT_CELL else f"data_{cell}_seed{seed}_n{count}")


def _folders(arg: str | None) -> list[Path]:
    """``--data A,B,C``: the dataset folders (empty for the default)."""
    return [Path(x.strip()) for x in (arg or "").split(",") if x.strip()]


def _dataset_cmdline(d: dict) -> str:
    """The command that renders the dataset a record part ({folder, seed, count, cell}) names."""
    cell = f" --cell {d['cell']}" if d.get("cell", DEFAULT_CELL) != DEFAULT_CELL else ""
    late = f" --late-stage {d['p_late']}" if d.get("p_late") else ""
    pack = f" --pack {d['pack']}" if d.get("pack") else ""
    return f"bt-disasm perception dataset {d['folder']}{cell}{pack}{late} --seed {d['seed']} --count {d['count']}"


def _progress(console: Console, quiet: bool = False):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    return Progress(
        TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn(),
        TextColumn("{task.fields[info]}"), console=console, transient=False, disable=quiet,
    )


def _ensure_dataset(
    folder: Path | None, seed: int, count: int, console: Console, quiet: bool, cell: str = DEFAULT_CELL, pack: str | None = None
) -> Path:
    from .learned.dataset import GeneratorOptions, pack_options, write_dataset

    folder = folder or default_folder(seed, count, cell, pack)
    meta = folder / "meta.json"
    if meta.is_file():
        m = json.loads(meta.read_text())
        if (m.get("seed") == seed and m.get("count") == count and m.get("options", {}).get("cell", DEFAULT_CELL) == cell
                and (m.get("pack_arg") or None) == (pack or None)):
            return folder
    with _progress(console, quiet) as prog:
        task = prog.add_task(f"rendering seed {seed} ({cell}{', ' + pack if pack else ''})", total=count, info=str(folder))
        write_dataset(folder, seed, count, GeneratorOptions(cell=cell, **pack_options(pack)), progress=lambda n: prog.advance(task, n), pack_arg=pack)
    return folder


def _training_data(args: argparse.Namespace, err: Console):
    """The training set. ``--data`` unset: the default folder for --train-seed/--train-count, rendered when
    missing or holding another seed/count (as before). One folder: used as it is when it holds a dataset,
    else rendered there with --train-seed/--train-count. Several comma-separated folders: each must hold a
    dataset already (``bt-disasm perception dataset``); they are concatenated in memory. Each part's own
    seed/count/cell is recorded. Returns (dataset or None, parts: [{folder, seed, count, cell}])."""
    from .learned.dataset import concat_datasets, dataset_summary

    folders = _folders(args.data)
    if not folders:
        folders = [_ensure_dataset(None, args.train_seed, args.train_count, err, args.quiet)]
    elif len(folders) == 1 and not (folders[0] / "meta.json").is_file():
        folders = [_ensure_dataset(folders[0], args.train_seed, args.train_count, err, args.quiet)]
    loaded = []
    for folder in folders:
        ds = _load(folder, err)
        if ds is None:
            return None, []
        loaded.append(ds)
    parts = [dict(dataset_summary(d), folder=str(f)) for d, f in zip(loaded, folders)]
    return concat_datasets(loaded), parts


def _pack_arg_error(pack: str | None, err: Console) -> bool:
    """Say why a ``--pack`` argument is no good (an unknown pack, a malformed range); True when it is."""
    if not pack:
        return False
    from bt_disasm.config import load_pack
    from bt_disasm.packgen import parse_pack_list

    try:
        names = parse_pack_list(pack)
        for n in names:
            if not n.startswith("generated:"):  # generated packs are drawn when rendering (each takes a moment)
                load_pack(n)
    except Exception as e:  # noqa: BLE001 - say which pack, not a traceback
        err.print(f"[red]--pack {pack!r}: {e}[/red]")
        return True
    return False


def _dataset_cmd(args: argparse.Namespace) -> int:
    from .learned.dataset import GeneratorOptions, pack_options, write_dataset

    from bt_disasm.config import load_cell

    err = Console(stderr=True)
    try:
        load_cell(args.cell)
    except Exception as e:  # noqa: BLE001 - say which cell, not a traceback
        err.print(f"[red]no cell {args.cell!r}: {e}[/red]")
        return 2
    pack = getattr(args, "pack", None)  # unset: the shipped pack
    if _pack_arg_error(pack, err):
        return 2
    opts = GeneratorOptions(cell=args.cell, shard_size=args.shard_size, p_late=args.late_stage, **pack_options(pack))
    with _progress(err, args.quiet) as prog:
        task = prog.add_task(f"rendering seed {args.seed} ({args.cell})", total=args.count, info=str(args.out))
        write_dataset(Path(args.out), args.seed, args.count, opts, progress=lambda n: prog.advance(task, n), pack_arg=pack)
    packs = f", packs {pack}" if pack else ""
    Console().print(f"dataset: {args.out} ({args.count} images, seed {args.seed}, cell {args.cell}{packs})")
    return 0


def _load(folder: Path, err: Console, limit: int | None = None):
    from .learned.dataset import load_dataset

    if not (folder / "meta.json").is_file():
        err.print(f"[red]no dataset at {folder} (meta.json missing); make one with: bt-disasm perception dataset {folder}[/red]")
        return None
    return load_dataset(folder, limit)


def _train_cmd(args: argparse.Namespace) -> int:
    import torch

    from .learned.dataset import GeneratorOptions
    from .learned.evaluate import evaluate, meets_targets, write_report
    from .learned.infer import LearnedPerception
    from .learned.train import TrainOptions, save_weights, train

    console, err = Console(), Console(stderr=True)
    ds, parts = _training_data(args, err)
    if ds is None:
        return 2
    eval_folders = _folders(args.eval_data)
    absent = [f for f in eval_folders if not (f / "meta.json").is_file()] if len(eval_folders) > 1 else []
    if absent:
        err.print(f"[red]--eval-data: no dataset in {', '.join(map(str, absent))} (render several with `perception dataset` first)[/red]")
        return 2
    if not eval_folders:
        eval_folders = [_ensure_dataset(None, args.eval_seed, args.eval_count, err, args.quiet)]
    elif len(eval_folders) == 1 and not (eval_folders[0] / "meta.json").is_file():
        eval_folders = [_ensure_dataset(eval_folders[0], args.eval_seed, args.eval_count, err, args.quiet)]
    topts = TrainOptions(seed=args.seed, width=args.width, steps=args.steps, batch=args.batch, lr=args.lr, threads=args.threads, init=args.init)
    out = Path(args.out)
    log_path = Path(args.log) if args.log else out.with_name(out.stem + "_train_log.jsonl")
    log_path.parent.mkdir(parents=True, exist_ok=True)
    with _progress(err, args.quiet) as prog:
        task = prog.add_task("training", total=topts.steps, info="")

        def on_step(step: int, rec: dict) -> None:
            if rec:
                prog.update(task, completed=step, info=f"loss {rec['loss']:.4f} (ce {rec['ce']:.4f}, boundary {rec['boundary']:.4f}) lr {rec['lr']:.2e}")
            else:
                prog.update(task, completed=step)

        net, summary = train(ds, topts, on_step, log_path)
    history = summary.pop("history")
    if len(parts) == 1:
        d = parts[0]
        generator = dict(GeneratorOptions().__dict__, **ds.meta.get("options", {}))
        train_data = {"seed": d["seed"], "count": d["count"], "generator": generator}
        data_args = f"--train-seed {d['seed']} --train-count {d['count']}"
        render = []
        if args.data:
            train_data["folder"] = d["folder"]
            data_args = f"--data {d['folder']} " + data_args
            if d["cell"] != DEFAULT_CELL:  # train renders missing folders in the default cell only
                render = [_dataset_cmdline(d)]
    else:  # several folders, concatenated: each part's own seed/count/cell
        generator = {k: v for k, v in ds.meta.get("options", {}).items() if k != "cell"}
        train_data = {"seed": [d["seed"] for d in parts], "count": len(ds), "parts": parts, "generator": generator}
        data_args = "--data " + ",".join(d["folder"] for d in parts)
        render = [_dataset_cmdline(d) for d in parts]
    eval_args = f"--eval-data {','.join(str(f) for f in eval_folders)}" if args.eval_data else f"--eval-seed {args.eval_seed} --eval-count {args.eval_count}"
    extra = "".join(
        f" --{k} {getattr(args, k)}" for k, d in (("batch", 8), ("width", 16)) if getattr(args, k) != d
    ) + (f" --out {args.out}" if Path(args.out) != Path(DEFAULT_OUT) else "")
    train_line = (
        f"bt-disasm perception train {data_args} {eval_args} --seed {args.seed} --steps {args.steps} --lr {args.lr}"
        f" --threads {args.threads}{extra}" + (f" --init {args.init}" if args.init else "")
    )
    record = {
        "what": "RGB-D U-Net (bt_disasm.perception.learned.model.SegNet): class logits + same-class boundary",
        "model": {"width": net.width, "parameters": int(sum(p.numel() for p in net.parameters())), "input": "rgb, depth, height above table"},
        "classes": summary["classes"],
        "train_data": train_data,
        "eval_data": {"seed": args.eval_seed, "count": args.eval_count} if not args.eval_data else
        {"seed": None, "count": None, "folders": [str(f) for f in eval_folders]},
        "training": {k: v for k, v in summary.items() if k not in ("classes",)},
        "loss_curve": [{"step": h["step"], "loss": round(h["loss"], 5)} for h in history[:: max(1, len(history) // 40)]],
        "software": {"torch": torch.__version__, "python": platform.python_version()},
        # the datasets are rendered deterministically from (seed, index): render them, then train
        "reproduce": " && ".join(render + [train_line]),
    }
    if args.init:  # fine-tuned: keep how the starting weights were made
        from .learned.infer import load_record

        start = load_record(Path(args.init))
        record["initialised_from"] = start
        if start.get("reproduce"):  # from nothing: how the starting weights were made, then this step
            record["reproduce_from_scratch"] = start.get("reproduce_from_scratch", start["reproduce"]) + " && " + record["reproduce"]
    save_weights(net, out, record)
    _write_postprocess(out, ds, parts, console, multi=len(parts) > 1)
    for k, eval_dir in enumerate(eval_folders):
        eds = _load(eval_dir, err)
        if eds is None:
            continue
        if k == 0:
            perc = LearnedPerception(weights=out, threads=1)
        with _progress(err, args.quiet) as prog:
            task = prog.add_task(f"evaluating {eval_dir}", total=len(eds), info="")
            report = evaluate(perc, eds, lambda n: prog.advance(task, n))
        metrics = {k2: v for k2, v in report.items() if not k2.startswith("_")}
        metrics["meets_targets"] = not meets_targets(report)
        if k == 0:
            record["final_metrics"] = metrics
            if args.plots:
                write_report(report, DATA_ROOT / "train_eval" / "report.json", eds)
        else:  # further held-out sets (other cells' viewpoints)
            metrics["folder"] = str(eval_dir)
            metrics["cell"] = eds.meta.get("options", {}).get("cell", DEFAULT_CELL)
            record.setdefault("final_metrics_more", []).append(metrics)
        save_weights(net, out, record)
        _print_report(console, metrics)
    console.print(f"weights: {out} ({out.stat().st_size / 1e6:.2f} MB), ONNX graph: {out.with_suffix('.onnx')}, record: {out.with_suffix('.json')}, log: {log_path}")
    return 0


def _write_postprocess(weights: Path, ds, parts: list[dict], console: Console, multi: bool = False) -> None:
    """``parts``: the training data as [{folder, seed, count, cell}]; ``multi``: named by ``--data A,B,C``."""
    from .learned.evaluate import postprocess_priors
    from .learned.infer import postprocess_path

    if multi:
        data = {"seed": [d["seed"] for d in parts], "count": len(ds), "parts": parts}
        data_args = "--data " + ",".join(d["folder"] for d in parts)
    else:
        d = parts[0]
        data = {"seed": d["seed"], "count": d["count"]}
        data_args = f"--train-seed {d['seed']} --train-count {d['count']}"
        if Path(d["folder"]) != default_folder(d["seed"], d["count"]):
            data["folder"] = d["folder"]
            data_args = f"--data {d['folder']} " + data_args
    priors = postprocess_priors(ds)
    rec = {
        "weights": weights.name,
        "min_top_width_m": priors["min_top_width_m"],
        "min_top_z_m": priors["min_top_z_m"],
        "calibration_tray": priors["calibration_tray"],
        "how": "min_top_width_m: per class, 0.5 x the 1st percentile of the narrower top-face side over the training set's targets "
        "(bt_disasm.perception.learned.evaluate.size_prior); min_top_z_m: per class, the 1st percentile of the targets' top-face "
        "height less 5 mm (evaluate.height_prior), over calibration_tray's levels (world z of the tray floor and rim). "
        "LearnedPerception drops narrower or lower detections; over another tray a limit keeps its height above the floor "
        "(above the rim, for the cover: bt_disasm.perception.levels)",
        "data": data,
        "reproduce": f"bt-disasm perception calibrate --weights {weights} {data_args}",
    }
    path = postprocess_path(weights)
    path.write_text(json.dumps(rec, indent=2))
    console.print(f"post-processing constants: {path}")


def _calibrate_cmd(args: argparse.Namespace) -> int:
    console, err = Console(), Console(stderr=True)
    ds, parts = _training_data(args, err)
    if ds is None:
        return 2
    _write_postprocess(Path(args.weights), ds, parts, console, multi=len(parts) > 1)
    return 0


def _print_report(console: Console, report: dict) -> None:
    from rich.table import Table

    t = Table(title=f"learned perception on {report['images']} held-out images (seed {report.get('dataset_seed')})")
    for col in ("class", "targets", "precision", "recall", "mask IoU"):
        t.add_column(col, justify="right" if col != "class" else "left")
    for c, v in report["classes"].items():
        f = lambda x: "-" if x is None else f"{x:.3f}"  # noqa: E731
        t.add_row(c, str(v["targets"]), f(v["precision"]), f(v["recall"]), f(v["mask_iou"]))
    console.print(t)
    g = report["grasp_error_mm"]
    console.print(
        f"grasp-point error: median {g['median']} mm, p95 {g['p95']} mm (n={g['n']}; oracle {g['oracle_median']} / {g['oracle_p95']} mm)   "
        f"{report['ms_per_frame']} ms/frame (p95 {report['ms_per_frame_p95']}; with detections {report.get('ms_per_frame_with_detections')})   load {report['load_s']} s ({report.get('backend')})"
    )
    if report.get("ms_parts"):
        console.print("time per frame, medians: " + ", ".join(f"{k.removesuffix('_ms')} {v} ms" for k, v in report["ms_parts"].items()))


def _eval_cmd(args: argparse.Namespace) -> int:
    from .learned.evaluate import evaluate, meets_targets, pooled, write_report
    from .learned.infer import LearnedPerception

    console, err = Console(), Console(stderr=True)
    pack = getattr(args, "pack", None)  # unset: the shipped pack
    if _pack_arg_error(pack, err):
        return 2
    several = bool(args.data) and "," in args.data
    folders = [Path(f) for f in args.data.split(",") if f] if args.data else [None]
    for folder in folders:
        if folder is not None and pack and (folder / "meta.json").is_file():
            got = json.loads((folder / "meta.json").read_text()).get("pack_arg")
            if got != pack:
                err.print(f"[red]{folder} holds images of {got or 'the shipped pack'}, not --pack {pack}[/red]")
                return 2
    limit = args.limit or None  # 0: every image
    if several:  # existing sets only: a missing one is an error, not a new set rendered under that name
        sets = [_load(f, err, limit) for f in folders]
        if any(ds is None for ds in sets):
            return 2
    else:
        folder = folders[0]
        if folder is None or not (folder / "meta.json").is_file():
            folder = _ensure_dataset(folder, args.seed, args.count, err, args.quiet, args.cell, pack)
        folders = [folder]
        sets = [_load(folder, err, limit)]
        if sets[0] is None:
            return 2
    try:
        perc = LearnedPerception(
            weights=args.weights, threads=args.threads if args.threads is not None else auto_threads(),
            backend=getattr(args, "backend", "auto"),
        )
    except FileNotFoundError as e:
        err.print(f"[red]{e}[/red]")
        return 2
    if perc.backend_note:
        err.print(f"[yellow]{perc.backend_note}[/yellow]")
    reports = []
    with _progress(err, args.quiet) as prog:
        task = prog.add_task("evaluating", total=sum(len(ds) for ds in sets), info="")
        for folder, ds in zip(folders, sets):
            prog.update(task, info=folder.name)
            reports.append(evaluate(perc, ds, lambda n: prog.advance(task, n)))
    report = reports[0] if not several else pooled(perc, reports)
    if several:
        _print_sets(console, folders, sets, reports)
        console.print(f"[bold]pooled over the {len(sets)} sets[/bold]")
    _print_report(console, report)
    bad = meets_targets(report)
    console.print("targets: all met" if not bad else f"targets not met: {'; '.join(bad)}")
    if several:
        short = [f"{f.name}: {'; '.join(b)}" for f, r in zip(folders, reports) if (b := meets_targets(r))]
        console.print("each set alone: " + ("all met" if not short else "not met on " + " | ".join(short)))
        report["sets"] = [
            dict({k: v for k, v in r.items() if not k.startswith("_")}, folder=str(f), cell=ds.meta.get("options", {}).get("cell", DEFAULT_CELL),
                 meets_targets=not meets_targets(r))
            for f, ds, r in zip(folders, sets, reports)
        ]
    if args.report:
        plots = write_report(report, Path(args.report), sets[0])
        console.print(f"report: {args.report}" + (f"; plots: {', '.join(str(p) for p in plots)}" if plots else ""))
    return 0 if not bad else 1


def _print_sets(console: Console, folders: list[Path], sets: list, reports: list[dict]) -> None:
    """One row per set: each class's precision over recall and its targets, a figure below the target in red."""
    from rich.table import Table

    from .learned.evaluate import _SHORT, CLASSES

    t = Table(title="each set: precision / recall (targets)")
    t.add_column("set", overflow="fold")
    t.add_column("images", justify="right")
    for c in CLASSES:
        t.add_column(_SHORT[c], justify="right")
    for f, ds, r in zip(folders, sets, reports):
        row = []
        for c in CLASSES:
            v = r["classes"][c]
            if not v["targets"] and not v["fp"]:
                row.append("-")
                continue
            figs = ["-" if x is None else (f"[red]{x:.3f}[/red]" if x < 0.95 and v["targets"] else f"{x:.3f}") for x in (v["precision"], v["recall"])]
            row.append(f"{figs[0]}\n{figs[1]}\n({v['targets']})")
        t.add_row(f.name, str(len(ds)), *row)
    console.print(t)


def _export_cmd(args: argparse.Namespace) -> int:
    from .learned.network import export_onnx

    err = Console(stderr=True)
    if not Path(args.weights).is_file():
        err.print(f"[red]no weights at {args.weights}[/red]")
        return 2
    out = export_onnx(args.weights, args.out)
    Console().print(f"ONNX graph: {out} ({out.stat().st_size / 1e6:.2f} MB), exported from {args.weights}")
    return 0


def auto_threads() -> int:
    """The network's threads for a perception process: the cores that the 1-minute load average leaves free, less
    one for everything else the process does, at most 4, at least 1. Why: torch's threads spin while they wait
    (ONNX Runtime's are told not to), and on a machine shared with other processes more threads than free cores
    collapse (torch, 2 threads on this 2-core machine with one other process: 439 ms per frame; 1 thread: 29 ms)."""
    n = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except OSError:  # not on every platform
        load = 0.0
    return max(1, min(4, int(n - load - 1 + 0.5)))


def register(sub) -> None:
    ap = sub.add_parser("perception", help="learned perception: dataset, train, eval")
    ps = ap.add_subparsers(dest="perception_command", required=True)

    d = ps.add_parser("dataset", help="render a labelled dataset (npz shards + meta.json)")
    d.add_argument("out", help="output folder")
    d.add_argument("--seed", type=int, default=DEFAULT_TRAIN_SEED)
    d.add_argument("--count", type=int, default=DEFAULT_TRAIN_COUNT)
    d.add_argument("--shard-size", type=int, default=200)
    d.add_argument("--cell", default=DEFAULT_CELL, help=f"cell whose robots' cameras the scenes are seen from (default {DEFAULT_CELL})")
    d.add_argument(
        "--late-stage", type=float, default=0.0, metavar="P",
        help="share of late-stage scenes (stacks nearly or fully emptied, module mostly gone: the tray floor in view)",
    )
    d.add_argument(
        "--pack", default=None, metavar="P",
        help="the packs shown: a pack name or file, generated:S, a range generated:A-B or a comma-separated list "
        "(image i shows the (i mod n)-th; default: the shipped pack)",
    )
    d.add_argument("--quiet", action="store_true")
    d.set_defaults(func=_dataset_cmd)

    t = ps.add_parser("train", help="train the model (renders missing datasets first), write weights + record")
    t.add_argument(
        "--data", default=None,
        help=f"training dataset folder (default: {DATA_ROOT}/data_seed<S>_n<N>, rendered if missing), or several "
        "comma-separated existing folders (A,B,C: concatenated; e.g. renders from several cells)",
    )
    t.add_argument(
        "--eval-data", default=None,
        help="held-out dataset folder for the final metrics; several comma-separated: the first gives final_metrics, "
        "the others final_metrics_more",
    )
    t.add_argument("--train-seed", type=int, default=DEFAULT_TRAIN_SEED)
    t.add_argument("--train-count", type=int, default=DEFAULT_TRAIN_COUNT)
    t.add_argument("--eval-seed", type=int, default=DEFAULT_EVAL_SEED)
    t.add_argument("--eval-count", type=int, default=DEFAULT_EVAL_COUNT)
    t.add_argument("--seed", type=int, default=0, help="training seed (init, crops)")
    t.add_argument("--steps", type=int, default=1800)
    t.add_argument("--batch", type=int, default=8)
    t.add_argument("--lr", type=float, default=3e-3)
    t.add_argument("--width", type=int, default=16)
    t.add_argument("--init", default=None, help="start from these weights (fine-tuning) instead of a fresh model")
    t.add_argument("--threads", type=int, default=1, help="torch threads (1 is fastest on the shared 2-core machine)")
    t.add_argument("--out", default=DEFAULT_OUT)
    t.add_argument("--log", default=None, help="loss log (JSON lines; default next to the weights)")
    t.add_argument("--plots", action="store_true", help=f"also write the eval report and plots to {DATA_ROOT}/train_eval/")
    t.add_argument("--quiet", action="store_true")
    t.set_defaults(func=_train_cmd)

    c = ps.add_parser("calibrate", help="measure the post-processing constants (class size prior) on the training set")
    c.add_argument("--weights", default="assets/models/segnet_rgbd.pt", help="the weights they are for (written next to them)")
    c.add_argument(
        "--data", default=None,
        help="training dataset folder (default: runs/perception/data_seed<S>_n<N>), or several comma-separated existing folders",
    )
    c.add_argument("--train-seed", type=int, default=DEFAULT_TRAIN_SEED)
    c.add_argument("--train-count", type=int, default=DEFAULT_TRAIN_COUNT)
    c.add_argument("--quiet", action="store_true")
    c.set_defaults(func=_calibrate_cmd)

    e = ps.add_parser("eval", help="evaluate on held-out seeds: per-class P/R/IoU, grasp error, timing")
    e.add_argument("--weights", default=None, help="weights file (default: the shipped assets/models/segnet_rgbd.pt)")
    e.add_argument(
        "--data", default=None,
        help="dataset folder (default: render --seed/--count/--cell into runs/perception), or several existing ones "
        "comma-separated (A,B,C: a row per set, then the figures pooled over all of them; the targets are judged on the pool)",
    )
    e.add_argument("--cell", default=DEFAULT_CELL, help="cell to render the default held-out set in (with --seed/--count)")
    e.add_argument("--seed", type=int, default=DEFAULT_EVAL_SEED)
    e.add_argument("--count", type=int, default=DEFAULT_EVAL_COUNT)
    e.add_argument("--limit", type=int, default=None, help="only the first N images")
    e.add_argument(
        "--pack", default=None, metavar="P",
        help="render the held-out set from these packs (as dataset --pack; default: the shipped pack), into "
        f"{DATA_ROOT}/data_<cell>_<packs>_seed<S>_n<N>",
    )
    e.add_argument(
        "--threads", type=int, default=None,
        help="the network's threads (default: the cores the load average leaves free, less one, at most 4, at least 1: a thread count "
        "that does not collapse when the machine is shared; episodes use 1)",
    )
    e.add_argument(
        "--backend", choices=("auto", "onnx", "torch"), default="auto",
        help="where the network runs: ONNX Runtime (auto: when the graph beside the weights was exported from them, as in "
        "episodes) or torch",
    )
    e.add_argument("--report", default=None, help="JSON report path; plots are written next to it")
    e.add_argument("--quiet", action="store_true")
    e.set_defaults(func=_eval_cmd)

    x = ps.add_parser("export", help="write the ONNX graph that episodes run, next to the weights (train does it too)")
    x.add_argument("--weights", default="assets/models/segnet_rgbd.pt", help="the weights to export")
    x.add_argument("--out", default=None, help="where to write it (default: the weights' path with .onnx)")
    x.set_defaults(func=_export_cmd)


__all__ = ["register"]
