"""Shipped cells: every object within reach of some robot; the 1-, 3- and 4-robot cells complete the pack with
the default tree and their own (learned) perception, without a collision (the two-robot cell is covered by
test_episode.py)."""

import json
from pathlib import Path

import pytest

from bt_disasm.cli import main
from bt_disasm.config import load_cell, load_pack, reach_report
from bt_disasm.executor import RunOptions, run_episode


@pytest.mark.parametrize("cell", ["ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4"])
def test_every_object_is_within_reach_of_some_robot(cell):
    reach = reach_report(load_cell(cell), load_pack("nissan_env200"))
    assert all(reach.values()), [o for o, r in reach.items() if not r]


@pytest.mark.parametrize("cell", ["ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4"])
def test_bin_at_finds_each_bin_by_its_inside_and_nothing_between(cell):
    c = load_cell(cell)
    for b in c.bins:
        x, y = b.center
        hx, hy = b.size[0] / 2, b.size[1] / 2
        assert c.bin_at(x, y) == b
        assert c.bin_at(x + 0.99 * hx, y - 0.99 * hy) == b
        assert c.bin_at(x + hx + 0.01, y) != b and c.bin_at(x, y - hy - 0.01) != b
    assert c.bin_at(0.0, 0.0) is None  # the tray's centre


@pytest.mark.parametrize("cell", ["ur10_x1", "ur10_x3", "ur10_x4"])
def test_cell_completes_the_pack(tmp_path, cell):
    out = tmp_path / "r.json"
    code = main(["run", "--cell", cell, "--seed", "0", "--report", str(out), "--no-rrd", "--quiet"])
    r = json.loads(out.read_text())
    assert code == 0, r["status"]
    assert r["removed"] == r["total"] == 24 and r["in_correct_bin"] == 24
    assert r["collisions"] == 0
    assert len(r["robots"]) == int(cell[-1])
    assert r["min_separation_m"] >= r["safety_distance_m"]


USER_CELLS = Path(__file__).resolve().parent / "data" / "user_cells"


@pytest.mark.parametrize("name", ["right_angle_x2", "tee_x3", "turned_x2", "side_by_side_no_home_x2"])
def test_a_cell_nobody_tuned_for_completes_a_generated_pack(name):
    # cells a user might write: the four-robot cell without two robots (a right angle) or one (a T), the
    # two-robot cell turned a quarter turn (across the pack's long side), and two robots side by side with no
    # home_q at all
    r = run_episode(RunOptions(cell=str(USER_CELLS / f"{name}.yaml"), pack="generated:100", perception="oracle", time_limit_s=300.0))
    assert r["removed"] == r["in_correct_bin"] == r["total"] and r["collisions"] == 0 and r["stall"] is None


def test_a_robot_without_home_q_gets_the_shipped_posture_turned_towards_the_cells_origin():
    from bt_disasm.config import HOME_POSTURE, default_home_q
    from bt_disasm.validation import load_inputs

    # every shipped cell's home is that posture (their bases face the origin, to within 0.02 degrees)
    for name in ("ur10_x1", "ur10_x2", "ur10_x3", "ur10_x4"):
        for r in load_cell(name).robots:
            assert default_home_q(r.base_xyz, r.base_yaw) == pytest.approx(r.home_q, abs=4e-4)
    # two robots side by side, both facing +x, 0.36 m off the pack's axis: each shoulder turned towards the origin
    cell = USER_CELLS / "side_by_side_no_home_x2.yaml"
    a, b = load_cell(cell).robots
    assert a.home_q[0] == pytest.approx(HOME_POSTURE[0] - 0.5261, abs=1e-3) and b.home_q[0] == pytest.approx(HOME_POSTURE[0] + 0.5261, abs=1e-3)
    assert a.home_q[1:] == b.home_q[1:] == HOME_POSTURE[1:]
    assert load_inputs(cell, "nissan_env200")[2] == []


def _cell_with_bins(tmp_path, bins: str) -> Path:
    text = (Path(__file__).parent / "data" / "user_cells" / "shared_cell_bin_x2.yaml").read_text()
    head = text.split("bins:")[0]
    path = tmp_path / "cell.yaml"
    path.write_text(head + "bins:\n" + bins + "camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}\n")
    return path


def test_a_bin_between_the_arms_is_theirs_together_and_one_without_a_robot_is_everyones(tmp_path):
    cell = load_cell(_cell_with_bins(tmp_path, """\
  - {name: shared, class: leaf_cell, robot: [ur10_1, ur10_2], center: [0.00, 0.45], size: [0.34, 0.34, 0.12]}
  - {name: anyone, class: screw, center: [-0.36, 0.50], size: [0.24, 0.24, 0.10]}
  - {name: own_2, class: leaf_cell, robot: ur10_2, center: [0.00, -0.45], size: [0.34, 0.34, 0.12]}
"""))
    shared, anyone, own_2 = cell.bins
    assert shared.robots == ("ur10_1", "ur10_2") and anyone.robots == ("ur10_1", "ur10_2") and own_2.robots == ("ur10_2",)
    assert cell.has_bin("ur10_1", "screw") and cell.has_bin("ur10_2", "screw")
    assert cell.bin_for("ur10_1", "leaf_cell") is shared
    assert cell.bin_for("ur10_2", "leaf_cell") is own_2  # its own before the one it shares
    assert not cell.has_bin("ur10_1", "cable")


FOUR_CELLS = """
name: four_cells
origin: [0, 0, 0]
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Cell_1_1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.0, 0.0245], mass: 0.3}
  - {name: Cell_1_2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.0, 0.01475], mass: 0.3}
  - {name: Cell_2_1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, 0.0, 0.0245], mass: 0.3}
  - {name: Cell_2_2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, 0.0, 0.01475], mass: 0.3}
"""


def test_two_robots_put_their_cells_into_one_bin_they_share(tmp_path):
    # tests/data/user_cells/shared_cell_bin_x2.yaml: before, a list of robots was refused and a bin without a
    # robot was silently the first robot's (the shipped pack, oracle: 24/24 in 86.5 s, 71.0 s with a bin each)
    out, pack = tmp_path / "r.json", tmp_path / "pack.yaml"
    pack.write_text(FOUR_CELLS)
    cell = Path(__file__).parent / "data" / "user_cells" / "shared_cell_bin_x2.yaml"
    code = main(["run", "--cell", str(cell), "--pack", str(pack), "--perception", "oracle", "--seed", "0", "--report", str(out),
                 "--no-rrd", "--quiet"])
    r = json.loads(out.read_text())
    assert code == 0, r["status"]
    assert r["in_correct_bin"] == r["total"] == 4 and r["collisions"] == 0
    assert {o["bin"] for o in r["objects"]} == {"cell_bin"}
    assert {o["robot"] for o in r["objects"]} == {"ur10_1", "ur10_2"}
