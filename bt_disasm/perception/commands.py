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


def _progress(console: Console, quiet: bool = False):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    return Progress(
        TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn(),
        TextColumn("{task.fields[info]}"), console=console, transient=False, disable=quiet,
    )


def _ensure_dataset(folder: Path | None, seed: int, count: int, console: Console, quiet: bool) -> Path:
    from .learned.dataset import write_dataset

    folder = folder or DATA_ROOT / f"data_seed{seed}_n{count}"
    meta = folder / "meta.json"
    if meta.is_file():
        m = json.loads(meta.read_text())
        if m.get("seed") == seed and m.get("count") == count:
            return folder
    with _progress(console, quiet) as prog:
        task = prog.add_task(f"rendering seed {seed}", total=count, info=str(folder))
        write_dataset(folder, seed, count, progress=lambda n: prog.advance(task, n))
    return folder


def _dataset_cmd(args: argparse.Namespace) -> int:
    from .learned.dataset import GeneratorOptions, write_dataset

    err = Console(stderr=True)
    opts = GeneratorOptions(shard_size=args.shard_size)
    with _progress(err, args.quiet) as prog:
        task = prog.add_task(f"rendering seed {args.seed}", total=args.count, info=str(args.out))
        write_dataset(Path(args.out), args.seed, args.count, opts, progress=lambda n: prog.advance(task, n))
    Console().print(f"dataset: {args.out} ({args.count} images, seed {args.seed})")
    return 0


def _load(folder: Path, err: Console):
    from .learned.dataset import load_dataset

    if not (folder / "meta.json").is_file():
        err.print(f"[red]no dataset at {folder} (meta.json missing); make one with: bt-disasm perception dataset {folder}[/red]")
        return None
    return load_dataset(folder)


def _train_cmd(args: argparse.Namespace) -> int:
    import torch

    from .learned.dataset import GeneratorOptions
    from .learned.evaluate import evaluate, meets_targets, write_report
    from .learned.infer import LearnedPerception
    from .learned.train import TrainOptions, save_weights, train

    console, err = Console(), Console(stderr=True)
    train_dir = _ensure_dataset(Path(args.data) if args.data else None, args.train_seed, args.train_count, err, args.quiet)
    eval_dir = _ensure_dataset(Path(args.eval_data) if args.eval_data else None, args.eval_seed, args.eval_count, err, args.quiet)
    ds = _load(train_dir, err)
    if ds is None:
        return 2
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
    record = {
        "what": "RGB-D U-Net (bt_disasm.perception.learned.model.SegNet): class logits + same-class boundary",
        "model": {"width": net.width, "parameters": int(sum(p.numel() for p in net.parameters())), "input": "rgb, depth, height above table"},
        "classes": summary["classes"],
        "train_data": {"seed": args.train_seed, "count": args.train_count, "generator": GeneratorOptions().__dict__},
        "eval_data": {"seed": args.eval_seed, "count": args.eval_count},
        "training": {k: v for k, v in summary.items() if k not in ("classes",)},
        "loss_curve": [{"step": h["step"], "loss": round(h["loss"], 5)} for h in history[:: max(1, len(history) // 40)]],
        "software": {"torch": torch.__version__, "python": platform.python_version()},
        "reproduce": f"bt-disasm perception train --train-seed {args.train_seed} --train-count {args.train_count} "
        f"--eval-seed {args.eval_seed} --eval-count {args.eval_count} --seed {args.seed} --steps {args.steps} --lr {args.lr} --threads {args.threads}"
        + (f" --init {args.init}" if args.init else ""),
    }
    if args.init:  # fine-tuned: keep how the starting weights were made
        from .learned.infer import load_record

        record["initialised_from"] = load_record(Path(args.init))
    save_weights(net, out, record)
    _write_postprocess(out, ds, args.train_seed, args.train_count, console)
    eds = _load(eval_dir, err)
    if eds is not None:
        perc = LearnedPerception(weights=out, threads=1)
        with _progress(err, args.quiet) as prog:
            task = prog.add_task("evaluating", total=len(eds), info="")
            report = evaluate(perc, eds, lambda n: prog.advance(task, n))
        record["final_metrics"] = {k: v for k, v in report.items() if not k.startswith("_")}
        record["final_metrics"]["meets_targets"] = not meets_targets(report)
        save_weights(net, out, record)
        if args.plots:
            write_report(report, DATA_ROOT / "train_eval" / "report.json", eds)
        _print_report(console, record["final_metrics"])
    console.print(f"weights: {out} ({out.stat().st_size / 1e6:.2f} MB), record: {out.with_suffix('.json')}, log: {log_path}")
    return 0


def _write_postprocess(weights: Path, ds, seed: int, count: int, console: Console) -> None:
    from .learned.evaluate import size_prior
    from .learned.infer import postprocess_path

    rec = {
        "weights": weights.name,
        "min_top_width_m": size_prior(ds),
        "how": "per class, 0.5 x the 1st percentile of the narrower top-face side over the training set's targets "
        "(bt_disasm.perception.learned.evaluate.size_prior); LearnedPerception drops narrower detections",
        "data": {"seed": seed, "count": count},
        "reproduce": f"bt-disasm perception calibrate --weights {weights} --train-seed {seed} --train-count {count}",
    }
    path = postprocess_path(weights)
    path.write_text(json.dumps(rec, indent=2))
    console.print(f"post-processing constants: {path}")


def _calibrate_cmd(args: argparse.Namespace) -> int:
    console, err = Console(), Console(stderr=True)
    folder = _ensure_dataset(Path(args.data) if args.data else None, args.train_seed, args.train_count, err, args.quiet)
    ds = _load(folder, err)
    if ds is None:
        return 2
    _write_postprocess(Path(args.weights), ds, args.train_seed, args.train_count, console)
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
        f"{report['ms_per_frame']} ms/frame (p95 {report['ms_per_frame_p95']}; with detections {report.get('ms_per_frame_with_detections')})   load {report['load_s']} s"
    )
    if report.get("ms_parts"):
        console.print("time per frame, medians: " + ", ".join(f"{k.removesuffix('_ms')} {v} ms" for k, v in report["ms_parts"].items()))


def _eval_cmd(args: argparse.Namespace) -> int:
    from .learned.evaluate import evaluate, meets_targets, write_report
    from .learned.infer import LearnedPerception

    console, err = Console(), Console(stderr=True)
    folder = Path(args.data) if args.data else None
    folder = _ensure_dataset(folder, args.seed, args.count, err, args.quiet)
    ds = _load(folder, err)
    if ds is None:
        return 2
    if args.limit:
        from .learned.dataset import load_dataset

        ds = load_dataset(folder, limit=args.limit)
    try:
        perc = LearnedPerception(weights=args.weights, threads=args.threads)
    except FileNotFoundError as e:
        err.print(f"[red]{e}[/red]")
        return 2
    with _progress(err, args.quiet) as prog:
        task = prog.add_task("evaluating", total=len(ds), info="")
        report = evaluate(perc, ds, lambda n: prog.advance(task, n))
    _print_report(console, report)
    bad = meets_targets(report)
    console.print("targets: all met" if not bad else f"targets not met: {'; '.join(bad)}")
    if args.report:
        plots = write_report(report, Path(args.report), ds)
        console.print(f"report: {args.report}" + (f"; plots: {', '.join(str(p) for p in plots)}" if plots else ""))
    return 0 if not bad else 1


def register(sub) -> None:
    ap = sub.add_parser("perception", help="learned perception: dataset, train, eval")
    ps = ap.add_subparsers(dest="perception_command", required=True)

    d = ps.add_parser("dataset", help="render a labelled dataset (npz shards + meta.json)")
    d.add_argument("out", help="output folder")
    d.add_argument("--seed", type=int, default=DEFAULT_TRAIN_SEED)
    d.add_argument("--count", type=int, default=DEFAULT_TRAIN_COUNT)
    d.add_argument("--shard-size", type=int, default=200)
    d.add_argument("--quiet", action="store_true")
    d.set_defaults(func=_dataset_cmd)

    t = ps.add_parser("train", help="train the model (renders missing datasets first), write weights + record")
    t.add_argument("--data", default=None, help=f"training dataset folder (default: {DATA_ROOT}/data_seed<S>_n<N>)")
    t.add_argument("--eval-data", default=None, help="held-out dataset folder for the final metrics")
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
    t.add_argument("--out", default="assets/models/segnet_rgbd.pt")
    t.add_argument("--log", default=None, help="loss log (JSON lines; default next to the weights)")
    t.add_argument("--plots", action="store_true", help=f"also write the eval report and plots to {DATA_ROOT}/train_eval/")
    t.add_argument("--quiet", action="store_true")
    t.set_defaults(func=_train_cmd)

    c = ps.add_parser("calibrate", help="measure the post-processing constants (class size prior) on the training set")
    c.add_argument("--weights", default="assets/models/segnet_rgbd.pt", help="the weights they are for (written next to them)")
    c.add_argument("--data", default=None, help="training dataset folder (default: runs/perception/data_seed<S>_n<N>)")
    c.add_argument("--train-seed", type=int, default=DEFAULT_TRAIN_SEED)
    c.add_argument("--train-count", type=int, default=DEFAULT_TRAIN_COUNT)
    c.add_argument("--quiet", action="store_true")
    c.set_defaults(func=_calibrate_cmd)

    e = ps.add_parser("eval", help="evaluate on held-out seeds: per-class P/R/IoU, grasp error, timing")
    e.add_argument("--weights", default=None, help="weights file (default: the shipped assets/models/segnet_rgbd.pt)")
    e.add_argument("--data", default=None, help="dataset folder (default: render --seed/--count into runs/perception)")
    e.add_argument("--seed", type=int, default=DEFAULT_EVAL_SEED)
    e.add_argument("--count", type=int, default=DEFAULT_EVAL_COUNT)
    e.add_argument("--limit", type=int, default=None, help="only the first N images")
    e.add_argument(
        "--threads", type=int, default=os.cpu_count() or 1,
        help="torch threads (default: every core, as a perception process of its own would use them; episodes use 1)",
    )
    e.add_argument("--report", default=None, help="JSON report path; plots are written next to it")
    e.add_argument("--quiet", action="store_true")
    e.set_defaults(func=_eval_cmd)


__all__ = ["register"]
