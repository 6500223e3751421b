"""Coordination in whole episodes: the pack that deadlocked the two-robot cell (both robots' pick corridors
into the cover blocked by the other's home pose) completes through one yield, and an episode that makes no
progress ends FAILURE with a stall report naming what each robot was doing."""

from pathlib import Path

import pytest

from bt_disasm.executor import RunOptions, run_episode

DEADLOCK_PACK = Path(__file__).parent / "data" / "wide_tray_deadlock.yaml"

IDLE_TREE = """
trees:
  Main:
    Repeat:
      name: forever
      num_success: -1
      child:
        WaitSim: {name: dawdle}
"""


def test_the_wide_tray_pack_that_deadlocked_two_robots_completes_through_a_yield():
    r = run_episode(RunOptions(cell="ur10_x2", pack=str(DEADLOCK_PACK), perception="oracle", seed=0, time_limit_s=300.0))
    assert r["status"] == "SUCCESS", r["stall"]
    assert r["removed"] == r["total"] == 23 and r["in_correct_bin"] == 23
    assert r["collisions"] == 0
    assert any("yields to" in text for _, text in r["yields"])  # the cycle was broken by one robot parking


def test_no_progress_ends_the_episode_with_a_stall_report(tmp_path):
    tree = tmp_path / "idle.yaml"
    tree.write_text(IDLE_TREE)
    r = run_episode(RunOptions(tree=str(tree), cell="ur10_x1", perception="oracle", time_limit_s=100.0, stall_s=4.0))
    assert r["status"] == "FAILURE" and r["removed"] == 0
    assert r["stall"] is not None and 4.0 <= r["stall"]["t"] < 4.2
    assert r["stall"]["message"].startswith("nothing removed for 4 s")
    assert "dawdle" in r["stall"]["message"]  # where the tree stood


def test_a_cover_the_nearest_posture_cannot_carry_goes_to_its_bin_in_another():
    """One robot, a large turned cover: the IK solution over the bin nearest the lift pose has no path with
    the cover held (the planner gives up every time and the run stalled), another posture over the bin is a
    straight move away; the motion service tries it when the first has no path."""
    pack = Path(__file__).parent / "data" / "large_cover_carry.yaml"
    r = run_episode(RunOptions(cell="ur10_x1", pack=str(pack), perception="oracle", seed=0, time_limit_s=400.0))
    assert r["stall"] is None
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 23 and r["collisions"] == 0


def test_a_pack_of_side_by_side_cables_closer_than_the_cup_is_wide_completes():
    """generated:27: four cables 37 mm apart on one module; the 44 mm cup overhangs the cables beside its
    target, and the planning clearance ruled out every pick of them (both robots stalled with 15/20 removed).
    The cup passes over what lies no higher than its target's top (planning.pick.passed_over)."""
    r = run_episode(RunOptions(cell="ur10_x2", pack="generated:27", perception="oracle", seed=0, time_limit_s=300.0))
    assert r["stall"] is None
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 20 and r["collisions"] == 0


@pytest.mark.parametrize("name, objects, perception", [("long_narrow", 19, "learned"), ("floor_plate_tall", 14, "learned"), ("near_walls", 16, "oracle")])
def test_a_hand_written_pack_the_generator_would_not_make_completes(name, objects, perception):
    """long_narrow: a long narrow tray turned -8 degrees, two rows of four stacks. floor_plate_tall: a stack of
    seven cells beside one of two, a plate on the tray floor; a robot that went straight on to the short stack
    while another lifted the tall one's top cell grazed the next cell (1.5 mm), which no look had seen yet: the
    lifted cell's shadow (worldmodel.Shadow) keeps plans out of its place until a camera sees it. near_walls: a
    7 cm cell 5 mm from a tray wall, which no pick over its centre reaches (the wrist meets the wall): the pick
    goes off centre, as far as the cup still seals on the face (planning.pick.pregrasp_points); with the oracle,
    since learned perception reads its small square plate on a long cell as a cell.
    tests/data/user_packs holds three more: one big module with six cables, a square pack with two modules,
    stacks turned 35-50 degrees."""
    pack = Path(__file__).parent / "data" / "user_packs" / f"{name}.yaml"
    r = run_episode(RunOptions(cell="ur10_x2", pack=str(pack), perception=perception, seed=0, time_limit_s=300.0))
    assert r["stall"] is None
    assert r["removed"] == r["total"] == r["in_correct_bin"] == objects and r["collisions"] == 0
