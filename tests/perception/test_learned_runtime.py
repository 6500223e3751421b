"""Where the network runs: the shipped ONNX graph is the shipped weights' own, gives torch's class maps on
rendered scenes, a graph of other weights is never used, and an episode looks without importing torch."""

import shutil
import subprocess
import sys

import numpy as np
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.perception.learned.dataset import SceneGenerator
from bt_disasm.perception.learned.infer import DEFAULT_WEIGHTS, LearnedPerception
from bt_disasm.perception.learned.inputs import make_input
from bt_disasm.perception.learned.runtime import OnnxRunner, onnx_path, open_runner
from bt_disasm.resources import asset_path

WEIGHTS = asset_path(DEFAULT_WEIGHTS)


def _same_maps(a, b, x) -> None:
    ca, pa, ba = a(x)
    cb, pb, bb = b(x)
    assert ca.dtype == cb.dtype == np.uint8 and ca.shape == cb.shape == x.shape[-2:]
    assert np.count_nonzero(ca != cb) == 0 and np.count_nonzero(ba != bb) == 0
    assert np.abs(pa - pb).max() < 1e-4


def test_the_shipped_graph_is_the_shipped_weights_own():
    runner, note = open_runner(WEIGHTS)
    assert isinstance(runner, OnnxRunner) and note == ""


@pytest.mark.parametrize("cell,pack", [("ur10_x2", "nissan_env200"), ("ur10_x3", "generated:7")])
def test_onnx_and_torch_give_the_same_class_maps_on_rendered_scenes(cell, pack):
    onnx, _ = open_runner(WEIGHTS, "onnx", threads=1)
    torch_runner, _ = open_runner(WEIGHTS, "torch", threads=1)
    g = SceneGenerator(cell=load_cell(cell), pack=load_pack(pack))
    try:
        for i in range(3):
            s = g.render(31337, i)
            x = make_input(s.rgb, s.depth_m, g.K, s.T_world_cam)[None]
            assert np.count_nonzero(onnx(x)[0]) > 1000  # the objects are seen, not an empty map twice
            _same_maps(onnx, torch_runner, x)
    finally:
        g.close()


def test_a_graph_exported_from_other_weights_is_not_used(tmp_path):
    import torch

    from bt_disasm.perception.learned.network import export_onnx

    w = tmp_path / "w.pt"
    state = torch.load(WEIGHTS, map_location="cpu", weights_only=True)
    state["head.bias"] = state["head.bias"] + 0.5  # other weights, same shapes
    torch.save(state, w)
    shutil.copy(onnx_path(WEIGHTS), onnx_path(w))  # the shipped graph beside them: stale
    perc = LearnedPerception(weights=w, threads=1)
    assert perc.backend == "torch" and "other weights" in perc.backend_note and "perception export" in perc.backend_note
    with pytest.raises(FileNotFoundError, match="other weights"):
        open_runner(w, "onnx")
    export_onnx(w)  # what `bt-disasm perception export --weights w.pt` does
    fresh, note = open_runner(w, threads=1)
    assert isinstance(fresh, OnnxRunner) and note == ""
    x = np.random.default_rng(0).normal(size=(1, 5, 120, 160)).astype(np.float32)  # any size: the graph's axes are free
    _same_maps(fresh, open_runner(w, "torch", threads=1)[0], x)


def test_without_a_graph_the_run_uses_torch_and_says_how_to_export(tmp_path):
    w = tmp_path / "w.pt"
    shutil.copy(WEIGHTS, w)
    perc = LearnedPerception(weights=w, threads=1)
    assert perc.backend == "torch" and "no ONNX graph" in perc.backend_note and f"--weights {w}" in perc.backend_note
    with pytest.raises(ValueError, match="unknown perception backend"):
        open_runner(w, "tensorrt")


def test_an_episode_looks_with_the_learned_model_without_importing_torch():
    code = (
        "import sys\n"
        "from bt_disasm.executor import Episode, RunOptions\n"
        "ep = Episode(RunOptions(perception='learned', time_limit_s=3.0))\n"
        "ep.run()\n"
        "perc = ep.services.perception\n"
        "print(perc.loaded, perc.real().backend, 'torch' in sys.modules)\n"
        "ep.close()\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split()[-3:] == ["True", "onnx", "False"]


def test_a_cell_file_names_the_weights_an_episode_looks_with(tmp_path):
    """Weights fine-tuned on a user's pack (docs/perception.md) are used by a run without overwriting the shipped
    ones: ``perception_weights`` in the cell file (relative to it), or ``--weights``, which wins. The copy here is
    the shipped weights with their graph, record and constants, so the detections are the shipped ones too."""
    from bt_disasm.executor import Episode, RunOptions
    from bt_disasm.perception.learned.infer import postprocess_path

    models = tmp_path / "models"
    models.mkdir()
    for src in (WEIGHTS, WEIGHTS.with_suffix(".json"), onnx_path(WEIGHTS), postprocess_path(WEIGHTS)):
        shutil.copy(src, models / src.name.replace("segnet_rgbd", "mine"))
    cell = tmp_path / "cell.yaml"
    cell.write_text("perception_weights: models/mine.pt\n" + asset_path("cells/ur10_x2.yaml").read_text())
    reports = {}
    for name, opts in {"shipped": RunOptions(time_limit_s=4.0), "cell": RunOptions(cell=str(cell), time_limit_s=4.0),
                       "option": RunOptions(cell=str(cell), weights=str(WEIGHTS), time_limit_s=4.0)}.items():
        ep = Episode(opts)
        try:
            reports[name] = ep.run()
            perc = ep.services.perception
            assert perc.loaded and perc.real().backend == "onnx"
            assert perc.real().weights_path.resolve() == (models / "mine.pt" if name == "cell" else WEIGHTS).resolve()
        finally:
            ep.close()
    assert reports["cell"]["perception_weights"] == str((models / "mine.pt").resolve())
    assert reports["shipped"]["perception_weights"] is None
    assert reports["option"]["perception_weights"] == str(WEIGHTS.resolve())
    assert reports["cell"]["tracks"] == reports["shipped"]["tracks"]
