"""Images of generated packs (``--pack``): a pack list spreads over the images deterministically and each image
records its pack; the scene generator keeps a generated pack's precedence (its own plates before the cells below
them, screws before cables before modules, a cable-less module free at once), turns what it adds with the pack,
and the evaluation reads each image's own pack."""

import json
from argparse import Namespace
from pathlib import Path

import numpy as np
import pytest

from bt_disasm.perception.learned.dataset import PACK_COLOUR_SHARE, GeneratorOptions, SceneGenerator, load_dataset, pack_options, write_dataset
from bt_disasm.perception.learned.evaluate import TruthBuilder, camera_image

# not benchmark packs (100-149) and not training packs (1000-1199): 2001 has a module with three cables and seven
# screws, two plates on stacks and a turned tray (12.2 degrees); 2025 has two plates, seven cells and no module
RICH, SMALL = "generated:2001", "generated:2025"


@pytest.fixture(scope="module")
def rich():
    g = SceneGenerator(GeneratorOptions(pack=RICH))
    yield g
    g.close()


def test_pack_options():
    share = {"p_pack_colour": PACK_COLOUR_SHARE}
    assert pack_options(None) == {}
    assert pack_options("generated:7") == {"pack": "generated:7", **share}
    assert pack_options("generated:3-5") == {"packs": ("generated:3", "generated:4", "generated:5"), **share}
    assert pack_options("nissan_env200,generated:9") == {"packs": ("nissan_env200", "generated:9"), **share}


def test_pack_list_spreads_over_images_and_is_recorded(tmp_path, rich):
    opts = GeneratorOptions(packs=(SMALL, RICH), shard_size=3, p_carry=0.0)
    write_dataset(tmp_path / "d", 21, 5, opts, pack_arg=f"{SMALL},{RICH}")
    ds = load_dataset(tmp_path / "d")
    assert list(ds.pack) == [SMALL, RICH, SMALL, RICH, SMALL]
    assert ds.meta["pack_arg"] == f"{SMALL},{RICH}"
    # image 3 is the rich pack's scene 3 of seed 21, whichever shard and order it was rendered in
    one = SceneGenerator(GeneratorOptions(pack=RICH, p_carry=0.0))
    try:
        s = one.render(21, 3)
    finally:
        one.close()
    assert np.array_equal(ds.rgb[3], s.rgb) and np.array_equal(ds.inst[3], s.inst)
    # the truth of each image comes from its own pack: nothing in place is taken for carried, and the pack's
    # plates (Plate_k) are known objects there
    truth = TruthBuilder(ds)
    for i in range(len(ds)):
        gt = truth(i, camera_image(ds, i))
        assert not gt.carried, i
    names = {n for i in range(len(ds)) for *_, n in ds.objects(i)}
    assert {"Battery_Top"} <= names


def test_generated_precedence(rich):
    g = rich
    plates = g.pack_plates
    assert len(plates) == 2 and all(g.plate_on[p].startswith("Leaf_Cell_") for p in plates)
    mods = [n for n, s in g.specs.items() if s.object_class == "battery_module"]
    seen_plate_kept = seen_module_gone = False
    for seed in range(60):
        removed = g._stage(np.random.default_rng(seed))
        for p in plates:  # a plate still there: the cell it lies on (and so its stack) is too
            if p not in removed:
                assert g.plate_on[p] not in removed
                seen_plate_kept |= bool(set(g.cover) <= removed)
        for st in g.stacks:
            gone = [n in removed for n in st]
            assert gone == sorted(gone, reverse=True)  # top-down
        for n, s in g.specs.items():
            if s.object_class == "cable" and n in removed:
                assert all(h in removed for h in g.holders[n])
            if s.object_class == "battery_module" and n in removed:
                assert all(c in removed for c in g.covered_by.get(n, []))
                seen_module_gone = True
    assert seen_plate_kept and seen_module_gone and mods
    late = SceneGenerator(GeneratorOptions(pack=RICH, p_late=1.0, p_cover_on=0.0))
    try:
        for seed in range(10):
            removed = late._stage(np.random.default_rng(seed))
            assert set(plates) <= removed and all(n in removed for n, s in late.specs.items() if s.object_class in ("screw", "cable"))
    finally:
        late.close()


def test_bare_module_is_free():
    """A module no cable covers can go once the cover is off (before, it never left a scene)."""
    from bt_disasm.config import ObjectSpec

    g = SceneGenerator(GeneratorOptions(pack=SMALL))
    try:
        assert not g._bare_module("Battery_Top")
        spec = ObjectSpec("Battery_Module", "battery_module", "box", (0.2, 0.3, 0.04), (0.0, 0.0, 0.03))
        g.specs["Battery_Module"] = spec
        assert g._bare_module("Battery_Module")
        gone = [("Battery_Module" in g._stage(np.random.default_rng(s))) for s in range(40)]
        assert 0 < sum(gone) < 40
    finally:
        g.specs.pop("Battery_Module", None)
        g.close()


def test_objects_lie_where_the_turned_pack_puts_them(rich):
    """Labels' top centres: pack objects near their (turned) home; extra plates on their support, inside its
    turned footprint, named apart from the pack's own plates."""
    g = rich
    extra = 0
    for i in range(16):
        s = g.render(5, i)
        for o in s.objects:
            if o["name"] in g.specs:
                home = g.home_xyz[o["name"]] + [0, 0, g.specs[o["name"]].half_height]
                d = np.linalg.norm(o["top"] - home)
                assert d < 0.02 or d > 0.05, (o["name"], d)  # jittered in place, or carried by the other arm
            else:
                assert o["name"].startswith("Extra_Plate_") and o["class"] == "plate"
                extra += 1
                px, py = g.pack.to_pack(*o["top"][:2])
                assert g.pack.over_tray(*o["top"][:2]), (px, py)
    assert extra > 0


def test_cli_dataset_and_eval_pack(tmp_path):
    from bt_disasm.perception import commands

    ns = dict(seed=9, count=2, shard_size=200, cell="ur10_x2", late_stage=0.0, quiet=True)
    out = tmp_path / "g"
    assert commands._dataset_cmd(Namespace(out=str(out), pack=SMALL, **ns)) == 0
    meta = json.loads((out / "meta.json").read_text())
    assert meta["pack_arg"] == SMALL and meta["options"]["pack"] == SMALL
    assert commands._dataset_cmd(Namespace(out=str(tmp_path / "bad"), pack="generated:x", **ns)) == 2
    assert commands._dataset_cmd(Namespace(out=str(tmp_path / "bad"), pack="generated:5-3", **ns)) == 2
    assert commands._dataset_cmd(Namespace(out=str(tmp_path / "bad"), pack="no_such_pack", **ns)) == 2
    assert not (tmp_path / "bad").exists()
    # eval --pack on a folder of another pack's images is an error, not a silent mismatch
    ev = dict(seed=9, count=2, cell="ur10_x2", limit=0, weights=None, threads=1, report=None, quiet=True)
    assert commands._eval_cmd(Namespace(data=str(out), pack="generated:2005", **ev)) == 2
    assert commands.default_folder(5001, 200, "ur10_x3", "generated:100-149") == Path("runs/perception/data_ur10_x3_generated100-149_seed5001_n200")
    assert commands.default_folder(1, 2400) == Path("runs/perception/data_seed1_n2400")
    assert commands._dataset_cmdline({"folder": "f", "seed": 1, "count": 2, "cell": "ur10_x3", "pack": "generated:1-2"}) == (
        "bt-disasm perception dataset f --cell ur10_x3 --pack generated:1-2 --seed 1 --count 2"
    )
