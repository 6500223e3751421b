"""The dataset generator: labels agree with the rendered geometry, scenes respect precedence, same seed ->
same scene, and shards round-trip."""

import numpy as np
import pytest

from bt_disasm.perception.learned.dataset import CLASSES, ROBOT_ID, SceneGenerator, load_dataset, save_shard
from bt_disasm.perception.learned.model import height_map
from bt_disasm.perception.learned.train import boundary_target


@pytest.fixture(scope="module")
def gen():
    g = SceneGenerator()
    yield g
    g.close()


@pytest.fixture(scope="module")
def samples(gen):
    return [gen.render(77, i) for i in range(10)]


def test_labels_match_rendered_geometry(gen, samples):
    checked = 0
    for s in samples:
        z = height_map(s.depth_m, gen.K, s.T_world_cam)
        for o in s.objects:
            m = s.inst == o["id"]
            assert m.any()
            if o["top"][2] > 0.2:
                continue  # carried by the other arm, tilted: its highest point is not the top centre
            spec = gen.specs.get(o["name"])
            hh = spec.half_height if spec else 0.003
            # every labelled pixel lies on the object (world height between its bottom and top, noise allowed)
            zs = z[m]
            assert np.percentile(zs, 95) <= o["top"][2] + 0.006, o["name"]
            assert np.percentile(zs, 5) >= o["top"][2] - 2 * hh - 0.006, o["name"]
            # the projected true top centre of an unoccluded object carries its label
            T_cw = np.linalg.inv(s.T_world_cam)
            pc = T_cw[:3, :3] @ o["top"] + T_cw[:3, 3]
            u = int(round(gen.K[0, 0] * pc[0] / pc[2] + gen.K[0, 2]))
            v = int(round(gen.K[1, 1] * pc[1] / pc[2] + gen.K[1, 2] - 1))
            h, w = m.shape
            if 2 <= u < w - 2 and 2 <= v < h - 2 and abs(s.depth_m[v, u] - pc[2]) < 0.004:
                assert s.inst[v, u] == o["id"], o["name"]
                checked += 1
    assert checked > 20
    # robot pixels are marked, object ids are dense 1..n
    assert any((s.inst == ROBOT_ID).any() for s in samples)
    for s in samples:
        assert [o["id"] for o in s.objects] == list(range(1, len(s.objects) + 1))
        assert {o["class"] for o in s.objects} <= set(CLASSES)


def test_precedence(gen, samples):
    for s in samples:
        cover = [o for o in s.objects if o["name"] == "Battery_Top"]
        if cover and abs(cover[0]["top"][2] - 0.13) < 0.01:  # the cover on the pack hides everything
            assert [o["name"] for o in s.objects] == ["Battery_Top"]
    # stacks are emptied top-down; a screw outlives nothing it holds
    for seed in range(40):
        rng = np.random.default_rng(seed)
        removed = gen._stage(rng)
        for st in gen.stacks:
            gone = [n in removed for n in st]
            assert gone == sorted(gone, reverse=True)
        for held, holders in gen.holders.items():
            if held in removed:
                assert all(h in removed for h in holders)
        if removed - set(gen.cover):
            assert set(gen.cover) <= removed


def test_same_seed_same_scene(gen):
    a, b = gen.render(5, 3), gen.render(5, 3)
    c = gen.render(5, 4)
    assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.inst, b.inst) and np.array_equal(a.depth_m, b.depth_m)
    assert not np.array_equal(a.rgb, c.rgb)


def test_shard_roundtrip_and_boundaries(tmp_path, samples):
    import json

    save_shard(tmp_path / "shard_00000.npz", samples[:4])
    (tmp_path / "meta.json").write_text(json.dumps({"seed": 77, "count": 4, "K": np.eye(3).tolist(), "depth_scale_m": 1e-4, "shards": [{"file": "shard_00000.npz", "start": 0, "count": 4}]}))
    ds = load_dataset(tmp_path)
    assert len(ds) == 4
    for i in range(4):
        assert np.array_equal(ds.inst[i], samples[i].inst)
        assert np.abs(ds.depth_m[i] - samples[i].depth_m).max() < 1e-4
        cm = ds.class_map(i)
        for o in samples[i].objects:
            assert (cm[samples[i].inst == o["id"]] == CLASSES.index(o["class"]) + 1).all()
    # two touching instances of one class get a boundary band; one lone instance gets none
    inst = np.zeros((20, 20), np.uint8)
    inst[2:18, 2:10], inst[2:18, 10:18] = 1, 2
    cls = (inst > 0).astype(np.uint8) * 6
    b = boundary_target(inst, cls)
    assert b[:, 8:12].any() and not b[:, :7].any() and not b[:, 13:].any()
    assert not boundary_target(np.where(inst == 1, 1, 0).astype(np.uint8), (inst == 1).astype(np.uint8)).any()
