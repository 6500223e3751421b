"""The pack generator: the same seed gives the same pack, within the issue's ranges, passing every check
against the shipped cells; `generated:S` loads wherever a pack does; the checks catch what they claim to."""

import dataclasses
import math

import pytest

from bt_disasm import packgen
from bt_disasm.cli import main
from bt_disasm.config import load_pack, pack_from_data

SEEDS = range(100, 110)


@pytest.fixture(scope="module")
def cells():
    return packgen.shipped_cells()


@pytest.fixture(scope="module")
def packs(cells):
    return {s: packgen.generate_pack_data(s, cells=cells) for s in SEEDS}


def test_the_same_seed_gives_the_same_pack(packs, cells):
    assert packgen.generate_pack_data(103, cells=cells) == packs[103]
    assert packs[103] != packs[104]


def test_generated_packs_lie_in_the_ranges_and_pass_every_check(packs, cells):
    r = packgen.Ranges()
    for s, data in packs.items():
        pack = pack_from_data(data, packgen.Path(f"generated:{s}"))
        assert packgen.check_pack(pack, cells) == []
        sx, sy, _ = pack.tray.outer
        assert r.tray_x[0] <= sx <= r.tray_x[1] and r.tray_y[0] <= sy <= r.tray_y[1]
        assert math.hypot(*pack.origin[:2]) <= r.offset_max_m + 1e-9 and abs(math.degrees(pack.yaw)) <= r.yaw_max_deg
        classes = [o.object_class for o in pack.objects]
        assert classes.count("battery_top") == 1 and classes.count("battery_module") <= 2
        assert 2 * 1 <= classes.count("leaf_cell") <= 8 * 5 and classes.count("plate") <= 3
        for o in pack.objects:
            if o.object_class == "cable":
                holders = [h for h in pack.objects if o.name in h.holds]
                assert 1 <= len(holders) <= 3


def test_generated_seed_loads_wherever_a_pack_does(packs):
    pack = load_pack("generated:105")
    assert pack.name == "generated_105" and len(pack.objects) == len(packs[105]["objects"])
    with pytest.raises(ValueError, match="generated:SEED"):
        load_pack("generated:abc")


def test_pack_generate_writes_a_file_that_loads_as_the_same_pack(tmp_path, capsys):
    out = tmp_path / "p.yaml"
    assert main(["pack", "generate", "--seed", "107", "--out", str(out)]) == 0
    from_file, generated = load_pack(out), load_pack("generated:107")
    assert [dataclasses.astuple(o) for o in from_file.objects] == [dataclasses.astuple(o) for o in generated.objects]
    assert from_file.yaw == generated.yaw and from_file.origin == generated.origin
    assert main(["pack", "check", str(out)]) == 0
    assert main(["pack", "generate", "--seed", "107", "--out", str(tmp_path)]) == 2  # a folder: refused
    capsys.readouterr()
    assert main(["pack", "generate", "--seed", "-3"]) == 2  # numpy's seeding raised a traceback
    assert "--seed -3: a pack's seed is a whole number >= 0" in capsys.readouterr().err


def test_the_checks_catch_overlaps_cycles_reach_and_a_tray_on_a_bin(packs, cells):
    data = dict(packs[100])
    objs = [dict(o) for o in data["objects"]]
    cells_ = [o for o in objs if o["class"] == "leaf_cell"]
    cells_[0]["xyz"] = list(cells_[-1]["xyz"])  # two cells in one place
    cells_[0]["covers"] = [cells_[1]["name"]]
    cells_[1]["covers"] = [cells_[0]["name"]]  # and a cycle
    bad = pack_from_data({**data, "objects": objs}, packgen.Path("bad"))
    problems = packgen.check_pack(bad, cells)
    assert any("overlap" in p for p in problems) and any("cycle" in p for p in problems)
    far = pack_from_data({**data, "origin": [1.5, 0.0, 0.0]}, packgen.Path("far"))
    problems = packgen.check_pack(far, cells)
    assert any("reaches" in p for p in problems) and any("overlaps" in p and "bin" in p for p in problems)


def test_a_pack_level_yaw_turns_objects_about_the_origin():
    pack = load_pack("generated:101")
    o = pack.objects[1]
    x, y, _ = pack.world_xyz(o)
    px, py = pack.to_pack(x, y)
    assert px == pytest.approx(o.xyz[0]) and py == pytest.approx(o.xyz[1])
    assert pack.world_yaw(o) == pytest.approx(pack.yaw + o.yaw)
    assert pack.over_tray(*pack.to_world(0.0, 0.0)[:2]) and not pack.over_tray(*pack.to_world(pack.tray.outer[0], 0.0)[:2])


def test_an_object_without_a_colour_gets_its_class_colour(tmp_path):
    """Learned perception knows the classes by the colours it was trained on (the shipped pack's, the
    generator's): a user's pack that gives none must not render every object grey."""
    from bt_disasm.config import CLASS_COLORS, OTHER_COLOR, load_pack

    f = tmp_path / "p.yaml"
    f.write_text("name: p\nclasses: [battery_top, screw, cable, plate, battery_module, leaf_cell, fuse]\n"
                 "tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}\nobjects:\n"
                 "  - {name: C, class: cable, size: [0.18, 0.03, 0.008], xyz: [0, 0, 0.014]}\n"
                 "  - {name: F, class: fuse, size: [0.04, 0.02, 0.02], xyz: [0.2, 0.1, 0.02]}\n"
                 "  - {name: L, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.2, 0, 0.015], color: [0, 1, 0, 1]}\n")
    colors = {o.name: o.color for o in load_pack(f).objects}
    assert colors == {"C": CLASS_COLORS["cable"], "F": OTHER_COLOR, "L": (0.0, 1.0, 0.0, 1.0)}
    gen = load_pack("generated:101")
    assert all(o.color == CLASS_COLORS[o.object_class] for o in gen.objects)


OOD_PACKS = sorted((packgen.Path(__file__).resolve().parents[1] / "benchmarks" / "packs").glob("ood_*.yaml"))


@pytest.mark.parametrize("path", OOD_PACKS, ids=lambda p: p.stem)
def test_the_packs_the_generator_would_not_make_pass_every_check_and_lie_outside_its_ranges(path, cells):
    """benchmarks/packs: packs a user might bring (docs/packs.md); each must be a valid pack for every shipped
    cell, and each must lie outside what the generator draws in at least one respect."""
    pack = load_pack(path)
    assert packgen.check_pack(pack, cells) == []
    r = packgen.Ranges()
    sx, sy, _ = pack.tray.outer
    classes = [o.object_class for o in pack.objects]
    cells_per_stack = {}
    for o in pack.objects:
        if o.object_class == "leaf_cell":
            key = (round(o.xyz[0], 3), round(o.xyz[1], 3))
            cells_per_stack[key] = cells_per_stack.get(key, 0) + 1
    holds_non_cable = any(h for o in pack.objects for h in o.holds if next(x for x in pack.objects if x.name == h).object_class != "cable")
    outside = [
        not (r.tray_x[0] <= sx <= r.tray_x[1] and r.tray_y[0] <= sy <= r.tray_y[1]),
        math.hypot(*pack.origin[:2]) > r.offset_max_m or abs(math.degrees(pack.yaw)) > r.yaw_max_deg,
        classes.count("battery_module") > 2,
        max(cells_per_stack.values(), default=0) > 5,
        holds_non_cable,
    ]
    assert len(OOD_PACKS) >= 5 and any(outside), path.name
