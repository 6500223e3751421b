"""Training images from other cells: the generator copes with 1, 3 and 4 robots (every robot's camera, any
other arm carrying), datasets from several folders concatenate, and the CLI renders/trains/calibrates with
them and records what it used."""

import json
from argparse import Namespace
from pathlib import Path

import numpy as np
import pytest

from bt_disasm.perception.learned.dataset import (
    GeneratorOptions,
    SceneGenerator,
    concat_datasets,
    load_dataset,
    load_datasets,
    write_dataset,
)


@pytest.mark.parametrize("cell", ["ur10_x1", "ur10_x3", "ur10_x4"])
def test_generator_in_other_cells(cell):
    g = SceneGenerator(GeneratorOptions(cell=cell, p_carry=1.0, p_other_over_pack=0.7))
    try:
        robots = list(g.world.robots)
        samples = [g.render(11, i) for i in range(12)]
        cams = {s.camera for s in samples}
        assert cams <= set(robots) and len(cams) >= min(len(robots), 2)
        for s in samples:
            # the camera sits on its robot, near the pack, looking down at it
            base = np.array(g.cell.robots[robots.index(s.camera)].base_xyz)
            assert np.linalg.norm(s.T_world_cam[:2, 3] - base[:2]) < 1.2
            assert s.T_world_cam[2, 2] < -0.5
            assert [o["id"] for o in s.objects] == list(range(1, len(s.objects) + 1))
        assert sum(len(s.objects) for s in samples) > 30
        if len(robots) > 2:  # carried objects turn up under more than one of the other arms
            carriers = set()
            for i in range(40):
                rng_scene = g.render(12, i)
                for o in rng_scene.objects:
                    if o["top"][2] > 0.2:
                        tips = {n: np.array(g.world.link_pose(n, "tool_link")[0]) for n in robots if n != rng_scene.camera}
                        carriers.add(min(tips, key=lambda n: np.linalg.norm(tips[n] - o["top"])))
            assert len(carriers) >= 2, carriers
    finally:
        g.close()


def test_two_robot_scenes_unchanged_by_the_carrier_choice():
    """The x2 training set stays reproducible: with one other arm no extra random draw is made."""
    g = SceneGenerator(GeneratorOptions(p_carry=1.0))
    try:
        a = g.render(1, 5)
        assert g.render(1, 5).camera == a.camera
    finally:
        g.close()
    ds = load_dataset(Path("runs/perception/data_seed1_n2400"), limit=3) if Path("runs/perception/data_seed1_n2400/meta.json").is_file() else None
    if ds is not None:
        g = SceneGenerator()
        try:
            for i in range(3):
                s = g.render(1, i)
                assert np.array_equal(s.inst, ds.inst[i]) and str(ds.camera[i]) == s.camera
        finally:
            g.close()


@pytest.fixture(scope="module")
def two_sets(tmp_path_factory):
    root = tmp_path_factory.mktemp("cells")
    a = write_dataset(root / "a", 5, 3, GeneratorOptions(shard_size=2))
    b = write_dataset(root / "b", 6, 2, GeneratorOptions(cell="ur10_x3"))
    return a, b


def test_concat_datasets(two_sets):
    a, b = two_sets
    da, db = load_dataset(a), load_dataset(b)
    cat = load_datasets([a, b])
    assert len(cat) == 5 and cat.meta["count"] == 5 and cat.meta["seed"] is None
    assert [p["cell"] for p in cat.meta["parts"]] == ["ur10_x2", "ur10_x3"]
    assert [p["seed"] for p in cat.meta["parts"]] == [5, 6]
    for i in range(5):
        src, j = (da, i) if i < 3 else (db, i - 3)
        assert np.array_equal(cat.inst[i], src.inst[j])
        assert np.array_equal(cat.class_map(i), src.class_map(j))
        assert sorted(n for _, _, _, n in cat.objects(i)) == sorted(n for _, _, _, n in src.objects(j))
    assert concat_datasets([da]) is da


def test_cli_multi_folder_train_and_calibrate(two_sets, tmp_path):

    from bt_disasm.perception import commands

    a, b = two_sets
    out = tmp_path / "w.pt"
    args = Namespace(
        data=f"{a},{b}", eval_data=str(b), train_seed=1, train_count=2400, eval_seed=1001, eval_count=300, seed=0,
        steps=2, batch=2, lr=1e-3, width=8, init=None, threads=1, out=str(out), log=None, plots=False, quiet=True,
    )
    assert commands._train_cmd(args) == 0
    rec = json.loads(out.with_suffix(".json").read_text())
    assert rec["train_data"]["count"] == 5 and rec["train_data"]["seed"] == [5, 6]
    assert [p["folder"] for p in rec["train_data"]["parts"]] == [str(a), str(b)]
    assert f"--data {a},{b}" in rec["reproduce"]
    assert f"bt-disasm perception dataset {b} --cell ur10_x3 --seed 6 --count 2" in rec["reproduce"]
    assert "--width 8" in rec["reproduce"] and "--batch 2" in rec["reproduce"]
    assert rec["final_metrics"]["images"] == 2
    pp = json.loads((tmp_path / "w_postprocess.json").read_text())
    assert pp["data"]["parts"] == rec["train_data"]["parts"]
    assert pp["reproduce"] == f"bt-disasm perception calibrate --weights {out} --data {a},{b}"
    # calibrate on the same folders writes the same constants
    before = pp["min_top_width_m"]
    assert commands._calibrate_cmd(Namespace(weights=str(out), data=f"{a},{b}", train_seed=1, train_count=2400, quiet=True)) == 0
    assert json.loads((tmp_path / "w_postprocess.json").read_text())["min_top_width_m"] == before
    # a folder without a dataset is an error, not a silent re-render
    missing = tmp_path / "nothing"
    assert commands._train_cmd(Namespace(**{**vars(args), "data": f"{a},{missing}"})) == 2
    assert commands._train_cmd(Namespace(**{**vars(args), "eval_data": f"{missing},{b}"})) == 2
    assert not missing.exists()


def test_cli_eval_pools_several_sets(two_sets, tmp_path):
    """``eval --data A,B``: a row per set, then the pool, whose counts are the sets' counts added."""
    from bt_disasm.perception import commands

    a, b = two_sets
    ev = dict(seed=1001, count=2, cell="ur10_x2", limit=0, weights=None, threads=1, quiet=True)
    one = [tmp_path / "a.json", tmp_path / "b.json"]
    for folder, rep in zip((a, b), one):
        commands._eval_cmd(Namespace(data=str(folder), report=str(rep), **ev))
    both = tmp_path / "ab.json"
    commands._eval_cmd(Namespace(data=f"{a},{b}", report=str(both), **ev))
    pool, parts = json.loads(both.read_text()), [json.loads(r.read_text()) for r in one]
    assert pool["images"] == sum(r["images"] for r in parts) == 5
    assert [s["folder"] for s in pool["sets"]] == [str(a), str(b)] and pool["sets"][1]["cell"] == "ur10_x3"
    assert sum(v["tp"] for v in pool["classes"].values()) > 0  # the shipped weights find objects in these scenes
    for c, v in pool["classes"].items():
        for k in ("targets", "tp", "fp", "fn"):
            assert v[k] == sum(r["classes"][c][k] for r in parts), (c, k)
        assert [s["classes"][c]["tp"] for s in pool["sets"]] == [r["classes"][c]["tp"] for r in parts]
    assert pool["grasp_error_mm"]["n"] == sum(r["grasp_error_mm"]["n"] for r in parts)
    # a list names existing sets only: a missing one is an error, not a new dataset rendered under its name
    missing = tmp_path / "nothing"
    assert commands._eval_cmd(Namespace(data=f"{a},{missing}", report=None, **ev)) == 2
    assert not missing.exists() and not (tmp_path / f"{a.name},{missing.name}").exists()


def test_cli_dataset_cell(tmp_path):
    from bt_disasm.perception import commands

    out = tmp_path / "x4"
    assert commands._dataset_cmd(Namespace(out=str(out), seed=9, count=2, shard_size=200, cell="ur10_x4", late_stage=0.5, quiet=True)) == 0
    meta = json.loads((out / "meta.json").read_text())
    assert meta["options"]["cell"] == "ur10_x4" and meta["count"] == 2
    assert commands._dataset_cmd(Namespace(out=str(tmp_path / "bad"), seed=9, count=2, shard_size=200, cell="no_such_cell", late_stage=0.0, quiet=True)) == 2
    assert commands.default_folder(1, 2400) == Path("runs/perception/data_seed1_n2400")
    assert commands.default_folder(2001, 200, "ur10_x3") == Path("runs/perception/data_ur10_x3_seed2001_n200")


def test_late_stage_scenes():
    """--late-stage: the tray floor in view (stacks nearly or fully emptied), precedence still respected."""
    g = SceneGenerator(GeneratorOptions(p_late=1.0, p_cover_on=0.0))
    try:
        left_per_stack = []
        for seed in range(30):
            removed = g._stage(np.random.default_rng(seed))
            assert set(g.cover) <= removed
            assert all(n in removed for n, s in g.specs.items() if s.object_class in ("screw", "cable"))
            for st in g.stacks:
                gone = [n in removed for n in st]
                assert gone == sorted(gone, reverse=True)  # top-down
                left_per_stack.append(len(st) - sum(gone))
        assert max(left_per_stack) <= 2 and left_per_stack.count(0) > len(left_per_stack) / 3
        for i in range(4):  # in the tray (not carried by another arm): only what a late stage leaves
            s = g.render(3, i)
            in_place = [
                o for o in s.objects
                if o["name"] not in g.specs or np.linalg.norm(o["top"] - g.home_xyz[o["name"]] - [0, 0, g.specs[o["name"]].half_height]) < 0.05
            ]
            assert {o["class"] for o in in_place} <= {"battery_module", "leaf_cell", "plate"}
    finally:
        g.close()
