"""The shipped weights load, meet the issue's thresholds on a small held-out set, and agree with the oracle on
the real camera at home."""

import numpy as np
import pybullet as p
import pytest

from bt_disasm.config import load_cell, load_pack
from bt_disasm.perception.learned import LearnedPerception
from bt_disasm.perception.learned.dataset import SceneGenerator, load_dataset, save_shard
from bt_disasm.perception.learned.evaluate import _covered, evaluate
from bt_disasm.perception.oracle import OraclePerception
from bt_disasm.sim.camera import RGBDCamera
from bt_disasm.sim.world import World

HELD_OUT_SEED = 424242  # never used for training (train: 1, eval: 1001)


@pytest.fixture(scope="module")
def perception():
    return LearnedPerception(threads=1)


def test_weights_record(perception):
    rec = perception.record
    assert rec["classes"] == list(perception.classes)
    seeds = rec["train_data"]["seed"]  # one seed, or one per dataset folder when several were mixed
    assert HELD_OUT_SEED not in (seeds if isinstance(seeds, list) else [seeds]) and rec["eval_data"]["seed"] != HELD_OUT_SEED
    assert "final_metrics" in rec


def test_thresholds_on_small_held_out_set(perception, tmp_path):
    import json

    g = SceneGenerator()
    try:
        samples = [g.render(HELD_OUT_SEED, i) for i in range(24)]
        K = g.K
    finally:
        g.close()
    save_shard(tmp_path / "shard_00000.npz", samples)
    (tmp_path / "meta.json").write_text(json.dumps({"seed": HELD_OUT_SEED, "count": 24, "K": K.tolist(), "depth_scale_m": 1e-4, "shards": [{"file": "shard_00000.npz", "start": 0, "count": 24}]}))
    rep = evaluate(perception, load_dataset(tmp_path))
    tp = sum(v["tp"] for v in rep["classes"].values())
    fp = sum(v["fp"] for v in rep["classes"].values())
    fn = sum(v["fn"] for v in rep["classes"].values())
    assert tp / (tp + fp) >= 0.95 and tp / (tp + fn) >= 0.95, rep["classes"]
    for c, v in rep["classes"].items():
        if v["targets"] >= 10:  # small sample: per-class figures only where there are enough objects
            assert v["precision"] >= 0.9 and v["recall"] >= 0.9, (c, v)
    assert rep["grasp_error_mm"]["median"] <= 5.0
    assert rep["grasp_error_mm"]["p95"] <= 10.0


@pytest.mark.parametrize("cell", ["ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4"])  # every robot's home view in every shipped cell
def test_agrees_with_oracle_on_the_real_camera(perception, cell):
    w = World(load_cell(cell), load_pack("nissan_env200"))
    problems: list[str] = []
    try:
        robots = {r.body for r in w.robots.values()}
        perception.robot_bodies = robots
        orc = OraclePerception({o.body: o.spec.object_class for o in w.objects.values()}, robots)
        specs = {o.name: o for o in w.pack.objects}
        for stage in range(4):
            if stage == 1:  # cover off
                p.resetBasePositionAndOrientation(w.objects["Battery_Top"].body, [0, 2.0, 0.5], [0, 0, 0, 1], physicsClientId=w.client)
            if stage >= 2:  # the end of an episode: only the bottom cell of each stack left, then an empty tray
                for i, (name, o) in enumerate(w.objects.items()):
                    bottom = o.spec.object_class == "leaf_cell" and name[-1] in "48"
                    if name != "Battery_Top" and (stage == 3 or not bottom):
                        p.resetBasePositionAndOrientation(o.body, [0.1 * i, 3.0, 0.5], [0, 0, 0, 1], physicsClientId=w.client)
            # what the robots can pick: not a lower cell of a stack, whose side face the oracle may still pass as a
            # sliver from an oblique view (the x3/x4 cameras); the evaluation leaves those out the same way
            problems += _disagreements(w, perception, orc, specs, stage)
    finally:
        w.close()
    assert not problems, problems


def _disagreements(w, perception, orc, specs, stage) -> list[str]:
    """Where a robot's camera differs from the oracle: other classes, or a grasp point 5 mm or more away."""
    present = [(0, 0, _top(w, o), n) for n, o in w.objects.items()]
    covered = {o.body for n, o in w.objects.items() if _covered(n, _top(w, o), present, specs)}
    out = []
    for robot in w.robots:
        image = RGBDCamera(w, robot, w.cell.camera).capture()
        truth = [d for d in orc.detect(image) if d.instance_hint not in covered]
        got = perception.detect(image)
        classes, want = sorted(d.object_class for d in got), sorted(d.object_class for d in truth)
        if classes != want:
            out.append(f"{robot} stage {stage}: classes {classes}, oracle {want}")
            continue
        for d in truth:
            near = min(np.linalg.norm(g.grasp_point - d.grasp_point) for g in got if g.object_class == d.object_class)
            if not near < 0.005:
                out.append(f"{robot} stage {stage}: {d.object_class} grasp point {near * 1000:.1f} mm off")
    return out


def _top(w, obj) -> np.ndarray:
    pos, q = p.getBasePositionAndOrientation(obj.body, physicsClientId=w.client)
    return np.array(pos) + np.array(p.getMatrixFromQuaternion(q)).reshape(3, 3)[:, 2] * obj.spec.half_height


# generated packs the weights never saw (not the benchmark's 100-149, not training's 1000-1199): 2006 has two
# modules, a cable held by a screw and a plate on a stack; 2010 eight cells, two plates and a tray turned -11.6 degrees
@pytest.mark.parametrize("cell,pack", [("ur10_x2", "generated:2006"), ("ur10_x3", "generated:2010")])
def test_agrees_with_oracle_on_a_generated_pack(perception, cell, pack):
    w = World(load_cell(cell), load_pack(pack))
    problems: list[str] = []
    try:
        robots = {r.body for r in w.robots.values()}
        perception.robot_bodies = robots
        orc = OraclePerception({o.body: o.spec.object_class for o in w.objects.values()}, robots)
        specs = {o.name: o for o in w.pack.objects}
        bottom = set()  # the lowest cell of each stack (cells of one stack share their x, y)
        stacks: dict = {}
        for n, s in specs.items():
            if s.object_class == "leaf_cell":
                stacks.setdefault((round(s.xyz[0], 3), round(s.xyz[1], 3)), []).append(n)
        for st in stacks.values():
            bottom.add(min(st, key=lambda n: specs[n].xyz[2]))
        for stage in range(4):
            for i, (name, o) in enumerate(w.objects.items()):
                gone = (stage >= 1 and name == "Battery_Top") or (stage == 2 and name != "Battery_Top" and name not in bottom) or stage == 3
                if gone:
                    p.resetBasePositionAndOrientation(o.body, [0.1 * i, 3.0, 0.5], [0, 0, 0, 1], physicsClientId=w.client)
            problems += _disagreements(w, perception, orc, specs, stage)
    finally:
        w.close()
    assert not problems, problems
