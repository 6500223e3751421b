"""The network in torch: loading weights, the decoded graph, the frozen trace, and the export to ONNX.

Why apart from ``infer``: only training, ``perception export`` and the ``torch`` backend need torch (about a
second to import); an episode runs the exported ONNX graph (``runtime``) and never imports this module.
"""

from __future__ import annotations

import io
import os
import warnings
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from bt_disasm.resources import asset_path

from .infer import DEFAULT_WEIGHTS, load_record
from .model import SegNet
from .runtime import SOURCE_KEY, onnx_path, weights_sha256

ONNX_OPSET = 17


def build_model(weights: str | Path | None = None, state: dict | None = None) -> tuple[SegNet, dict]:
    path = Path(weights) if weights is not None else asset_path(DEFAULT_WEIGHTS)
    record = load_record(path) if state is None else {}
    if state is None:
        if not path.is_file():
            raise FileNotFoundError(f"no model weights at {path}; train them with: bt-disasm perception train")
        state = torch.load(path, map_location="cpu", weights_only=True)
    state = dict(state)
    width = int(state.pop("_width").item()) if "_width" in state else int(record.get("model", {}).get("width", 16))
    net = SegNet(width)
    net.load_state_dict({k: v.float() for k, v in state.items()})
    return net.eval(), record


class DecodedNet(nn.Module):
    """The net plus the per-pixel decoding, so it runs inside the traced (or exported) graph: the class map at
    full resolution (uint8, 0 = background), the softmax probability of each pixel's class at 1/2 resolution
    (only instance scores use it: a quarter of the work), and the boundary mask (bool)."""

    def __init__(self, net: SegNet):
        super().__init__()
        self.net = net

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        half = self.net.half_logits(x)
        y = F.interpolate(half, size=x.shape[-2:], mode="bilinear", align_corners=False)[0]
        cls = y[:-1].argmax(0)
        lg = half[0, :-1]
        prob = 1.0 / torch.exp(lg - lg.max(0, keepdim=True)[0]).sum(0)
        return cls.to(torch.uint8), prob, y[-1] > 0


def trace_cache_dir() -> Path:
    """Where frozen traces of the network are kept (``BT_DISASM_CACHE``, else ``~/.cache/bt_disasm``)."""
    return Path(os.environ.get("BT_DISASM_CACHE") or Path.home() / ".cache" / "bt_disasm")


def traced_model(eager: nn.Module, image_size: tuple[int, int], weights: Path) -> tuple[torch.jit.ScriptModule, bool]:
    """The frozen TorchScript trace of ``eager`` for one input size, and whether it came from the cache.

    Why a cache: tracing and freezing cost about a second at every start, loading a saved trace some 10 ms;
    the trace is the same computation, so detections do not change. The key covers the weights' bytes, the
    torch version and the size; a cache that cannot be read or written only costs the trace."""
    key = weights_sha256(weights)[:16] if weights.is_file() else "noweights"
    name = f"segnet_{key}_torch{torch.__version__.replace('+', '_')}_{image_size[0]}x{image_size[1]}.pt"
    path = trace_cache_dir() / name
    example = torch.zeros(1, 5, *image_size).contiguous(memory_format=torch.channels_last)
    with torch.inference_mode(), warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # torch.jit.load/save: "deprecated, use torch.export"
        if path.is_file():
            try:
                net = torch.jit.load(str(path), map_location="cpu")
                net(example)
                return net, True
            except Exception:  # noqa: BLE001 - a stale or broken cache entry: trace again
                pass
        net = torch.jit.freeze(torch.jit.trace(eager, example))
        net(example)  # first call optimises the graph
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            torch.jit.save(net, str(tmp))
        os.replace(tmp, path)  # atomic: episodes in parallel may write it at once
    except OSError:
        pass
    return net, False


class TorchRunner:
    """The decoded net in torch on channels-last data: the frozen trace for ``image_size``, eager for others.
    Call with a (1, 5, H, W) float32 array; returns numpy (class map, probability, boundary)."""

    name = "torch"

    def __init__(self, weights: Path, threads: int | None = None, image_size: tuple[int, int] = (240, 320)):
        if threads is not None:
            torch.set_num_threads(threads)
        net, _ = build_model(weights)
        self.eager = DecodedNet(net.to(memory_format=torch.channels_last)).eval()
        self.traced_hw = tuple(image_size)
        self.traced, self.from_cache = traced_model(self.eager, self.traced_hw, Path(weights))

    def __call__(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = torch.from_numpy(x).contiguous(memory_format=torch.channels_last)
        with torch.inference_mode():
            net = self.traced if tuple(t.shape[-2:]) == self.traced_hw else self.eager  # traced for one size
            cls_t, prob_t, bnd_t = net(t)
            return cls_t.numpy(), prob_t.numpy(), bnd_t.numpy()


def export_onnx(weights: str | Path, out: str | Path | None = None) -> Path:
    """Write the decoded net of ``weights`` as an ONNX graph (any image size), next to them unless ``out`` says
    otherwise, with the weights' sha256 in its metadata. Returns the path written."""
    import onnx

    weights = Path(weights)
    net, _ = build_model(weights)
    out = Path(out) if out is not None else onnx_path(weights)
    buf = io.BytesIO()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the TorchScript-based exporter's deprecation notice
        torch.onnx.export(
            DecodedNet(net).eval(), (torch.zeros(1, 5, 240, 320),), buf, input_names=["x"], output_names=["cls", "prob", "boundary"],
            opset_version=ONNX_OPSET, dynamo=False,
            dynamic_axes={"x": {2: "h", 3: "w"}, "cls": {0: "h", 1: "w"}, "prob": {0: "h2", 1: "w2"}, "boundary": {0: "h", 1: "w"}},
        )
    model = onnx.load_from_string(buf.getvalue())
    onnx.helper.set_model_props(model, {SOURCE_KEY: weights_sha256(weights), "bt_disasm.weights": weights.name})
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(f".{os.getpid()}.tmp")
    onnx.save(model, str(tmp))
    os.replace(tmp, out)
    return out
