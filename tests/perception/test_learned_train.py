"""A tiny training run on a few rendered images lowers the loss; instances come apart at same-class contacts."""

import numpy as np
import torch

from bt_disasm.perception.learned.dataset import SceneGenerator, save_shard, load_dataset
from bt_disasm.perception.learned.infer import instances_from_output
from bt_disasm.perception.learned.train import TrainOptions, train


def test_tiny_training_lowers_the_loss(tmp_path):
    import json

    g = SceneGenerator()
    try:
        samples = [g.render(3, i) for i in range(4)]
    finally:
        g.close()
    save_shard(tmp_path / "shard_00000.npz", samples)
    (tmp_path / "meta.json").write_text(json.dumps({"seed": 3, "count": 4, "K": g.K.tolist(), "depth_scale_m": 1e-4, "shards": [{"file": "shard_00000.npz", "start": 0, "count": 4}]}))
    ds = load_dataset(tmp_path)
    threads = torch.get_num_threads()
    try:
        _, summary = train(ds, TrainOptions(seed=0, width=8, steps=40, batch=2, crop_hw=(96, 128), lr=1e-2, log_every=10))
    finally:
        torch.set_num_threads(threads)
    losses = [h["loss"] for h in summary["history"]]
    assert len(losses) == 4
    assert losses[-1] < 0.8 * losses[0], losses


def test_boundary_splits_touching_instances_of_one_class():
    cls = np.zeros((30, 40), np.uint8)
    cls[5:25, 5:35] = 6  # two leaf cells side by side: one class region
    bnd = np.zeros_like(cls, dtype=bool)
    bnd[5:25, 19:22] = True  # the predicted contact band
    inst = instances_from_output(cls, bnd)
    assert len(inst) == 2
    areas = sorted(int(i.mask.sum()) for i in inst)
    assert sum(areas) == 20 * 30 and abs(areas[0] - areas[1]) <= 40
    assert not (inst[0].mask & inst[1].mask).any()
