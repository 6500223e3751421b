"""Where the network runs: ONNX Runtime (the default) or torch.

Why ONNX Runtime: an episode only needs the forward pass. ONNX Runtime imports in about 0.1 s, where torch takes
about a second, and on this CPU it runs the graph in about two thirds of the traced torch time. The class maps
are the same (``tests/perception/test_learned_runtime.py`` checks them on rendered frames). torch stays the training
framework. ``bt-disasm perception train`` and ``perception export`` write the graph next to the weights
(``segnet_rgbd.onnx`` beside ``segnet_rgbd.pt``), with the weights' sha256 in its metadata. A graph that is
missing or was exported from other weights is not used: the run falls back to torch and says why
(``LearnedPerception.backend_note``).
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

BACKENDS = ("auto", "onnx", "torch")
#: the ONNX graph's metadata: the sha256 of the weights it was exported from (a stale graph is not used)
SOURCE_KEY = "bt_disasm.source_sha256"


def weights_sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def onnx_path(weights: Path) -> Path:
    return Path(weights).with_suffix(".onnx")


class OnnxRunner:
    """The exported decoded net in ONNX Runtime on one CPU thread pool of ``threads`` threads (1 if not given).
    Call with a (1, 5, H, W) float32 array; returns numpy (class map, probability, boundary)."""

    name = "onnx"

    def __init__(self, graph: Path, threads: int | None = None):
        import onnxruntime as ort

        so = ort.SessionOptions()
        so.intra_op_num_threads = max(1, threads or 1)
        so.inter_op_num_threads = 1
        # threads that spin while they wait collapse on a shared machine (see perception.commands.auto_threads)
        so.add_session_config_entry("session.intra_op.allow_spinning", "0")
        so.log_severity_level = 3
        self.session = ort.InferenceSession(str(graph), so, providers=["CPUExecutionProvider"])
        self.source_sha256 = self.session.get_modelmeta().custom_metadata_map.get(SOURCE_KEY)

    def __call__(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        cls, prob, boundary = self.session.run(None, {"x": np.ascontiguousarray(x, np.float32)})
        return cls, prob, boundary


def onnx_problem(weights: Path) -> str | None:
    """Why the ONNX graph beside ``weights`` cannot stand in for them, or None if it can."""
    graph = onnx_path(weights)
    if not graph.is_file():
        return f"no ONNX graph at {graph} (write it with: bt-disasm perception export --weights {weights})"
    try:
        import onnxruntime  # noqa: F401
    except ImportError:
        return "onnxruntime is not installed"
    return None


def open_runner(weights: Path, backend: str = "auto", threads: int | None = None, image_size: tuple[int, int] = (240, 320)):
    """The runner for ``weights``, and a note saying why it is not the ONNX one ("" when it is).

    ``auto``: ONNX Runtime if the graph beside the weights was exported from these very weights, else torch;
    ``onnx``: ONNX Runtime or an error; ``torch``: torch."""
    if backend not in BACKENDS:
        raise ValueError(f"unknown perception backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    weights = Path(weights)
    note = ""
    if backend in ("auto", "onnx"):
        problem = onnx_problem(weights)
        if problem is None:
            runner = OnnxRunner(onnx_path(weights), threads)
            sha = weights_sha256(weights) if weights.is_file() else None
            if runner.source_sha256 == sha:
                return runner, ""
            problem = f"{onnx_path(weights)} was exported from other weights than {weights} (re-export: bt-disasm perception export --weights {weights})"
        if backend == "onnx":
            raise FileNotFoundError(problem)
        note = problem + "; using torch"
    from .network import TorchRunner

    return TorchRunner(weights, threads, image_size), note
