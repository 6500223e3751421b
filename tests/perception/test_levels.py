"""Height limits over the tray in view (bt_disasm.perception.levels): a learned detection's lowest plausible top
keeps its height above the tray's floor (above its rim, for a cover), not its world height. A tray 9 cm tall
put its cover below every cover of the training images, and every look dropped it."""

import numpy as np

from bt_disasm.config import load_pack
from bt_disasm.perception.levels import CALIBRATION_TRAY, TrayLevels, height_limits

LIMITS = {"battery_top": 0.125, "leaf_cell": 0.0147, "screw": 0.0561}


def test_the_shipped_and_generated_packs_stand_on_the_calibration_tray_so_their_limits_stay_to_the_bit():
    for name in ("nissan_env200", "generated:101", "generated:140"):
        assert TrayLevels.of_pack(load_pack(name)) == CALIBRATION_TRAY, name
    assert height_limits(LIMITS, CALIBRATION_TRAY, CALIBRATION_TRAY) == LIMITS
    assert height_limits(LIMITS, CALIBRATION_TRAY, None) == LIMITS


def test_a_shorter_tray_lowers_the_covers_limit_and_a_raised_pack_every_limit():
    short = height_limits(LIMITS, CALIBRATION_TRAY, TrayLevels(0.01, 0.09))
    assert abs(short["battery_top"] - 0.095) < 1e-12  # 5 mm above the rim, as before
    assert short["leaf_cell"] == LIMITS["leaf_cell"] and short["screw"] == LIMITS["screw"]  # the floor did not move
    raised = height_limits(LIMITS, CALIBRATION_TRAY, TrayLevels(0.21, 0.32))  # the same tray on a 20 cm pallet
    assert all(abs(raised[c] - (z + 0.2)) < 1e-12 for c, z in LIMITS.items())


def test_a_learned_cover_on_a_short_tray_is_kept_where_the_tray_is_known():
    from bt_disasm.perception.learned import LearnedPerception
    from bt_disasm.perception.learned.infer import Instance
    from bt_disasm.sim.camera import CameraImage

    K = np.array([[200.0, 0, 160], [0, 200.0, 120], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # looking straight down from 1 m
    T[2, 3] = 1.0
    depth = np.full((240, 320), 1.0 - 0.10, np.float32)  # a cover's top 10 cm up: on the rim of a 9 cm tray
    seg = np.full((240, 320), -1, np.int32)
    img = CameraImage(np.zeros((240, 320, 3), np.uint8), depth, seg, seg, K, T, "r", 0.0)
    wide = np.zeros((240, 320), bool)
    wide[20:220, 40:280] = True
    perc = LearnedPerception(threads=1, min_top_width={}, min_top_z={"battery_top": 0.125})
    assert perc.detection(Instance(0, wide, 0.9), img, None) is None  # as measured: below every cover seen
    perc.set_tray(TrayLevels(0.01, 0.09))
    assert perc.detection(Instance(0, wide, 0.9), img, None) is not None
    perc = LearnedPerception(threads=1, min_top_width={}, min_top_z={"battery_top": 0.125}, tray=TrayLevels(0.01, 0.09))
    assert perc.detection(Instance(0, wide, 0.9), img, None) is not None


def test_a_pack_in_a_shorter_tray_has_its_cover_taken_with_learned_perception():
    # tests/data/user_packs/short_tray.yaml: generated:101 in a 9 cm tray; before, 0/18 removed, ended at t = 0
    from pathlib import Path

    from bt_disasm.executor import RunOptions, run_episode

    pack = Path(__file__).resolve().parents[1] / "data" / "user_packs" / "short_tray.yaml"
    r = run_episode(RunOptions(cell="ur10_x2", pack=str(pack), perception="learned", seed=0, time_limit_s=10.0))
    (top,) = [o for o in r["objects"] if o["name"] == "Battery_Top"]
    assert top["in_correct_bin"] and r["collisions"] == 0
    assert r["status"] == "RUNNING"  # the work goes on past the time limit (it ended SUCCESS at t = 0 before)


def test_a_pack_on_a_pallet_comes_out_whole_with_learned_perception():
    # tests/data/user_packs/raised_tray.yaml: generated:101 8 cm higher; the network, given world heights, found 11/18
    from pathlib import Path

    from bt_disasm.executor import RunOptions, run_episode

    pack = Path(__file__).resolve().parents[1] / "data" / "user_packs" / "raised_tray.yaml"
    r = run_episode(RunOptions(cell="ur10_x2", pack=str(pack), perception="learned", seed=0, time_limit_s=300.0))
    assert r["stall"] is None and r["collisions"] == 0
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 18
