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


def test_a_users_first_tree_without_a_yield_step_completes_the_wide_tray_through_the_default_guard():
    # tests/data/user_trees/simple.yaml has no YieldRequested: on this pack both robots waited on each other
    # from the first tick until the watchdog (0/23). Each robot's subtree now runs under the default yield
    # guard (bt_disasm.treefile.yieldguard), which parks the robot the coordinator tells to yield.
    tree = Path(__file__).parent / "data" / "user_trees" / "simple.yaml"
    r = run_episode(RunOptions(tree=str(tree), cell="ur10_x2", pack=str(DEADLOCK_PACK), perception="oracle", seed=0, time_limit_s=300.0))
    assert r["status"] == "SUCCESS", r["stall"]
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 23 and r["collisions"] == 0
    (t, said), *_ = r["yields"]
    assert t < 2.0 and said.startswith("ur10_2 yields to ur10_1")  # the idle blocker parked at once
    assert any("run under the default yield guard" in w for w in r["warnings"])


def test_a_users_first_tree_puts_away_what_it_still_holds_after_its_move_to_the_bin_failed():
    # generated:308, x2: ur10_1's move to the bin with a leaf cell was blocked by ur10_2; the tree has no branch
    # for an object still held, so ur10_1 went on to pregrasps of new targets with the cell on its cup, failed
    # each, and the watchdog ended the run at 9/14. RankTargets now chooses what the robot holds, the steps up to
    # the grasp see it done, and the move to the bin is tried again. (Since a robot with nothing to take yields at
    # once, generated:308 takes other turns and the move is no longer blocked; generated:324 has the same at 61 s.)
    tree = Path(__file__).parent / "data" / "user_trees" / "simple.yaml"
    r = run_episode(RunOptions(tree=str(tree), cell="ur10_x2", pack="generated:324", perception="learned", seed=0, time_limit_s=300.0))
    assert r["stall"] is None and r["collisions"] == 0
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 25
    assert any("blocked by another robot" in text and ".to_bin:" in text for _, _, text in r["events"])


def test_a_stall_with_work_only_a_look_can_make_says_so(tmp_path):
    # a user's tree whose robots never go home after a drop: what lay under lifted objects waits for a look from
    # a view that takes in the tray, which never comes; the waits alone named nobody
    simple = Path(__file__).parent / "data" / "user_trees" / "simple.yaml"
    tree = tmp_path / "no_home.yaml"
    tree.write_text("".join(line for line in simple.read_text().splitlines(keepends=True) if "goal: home" not in line))
    r = run_episode(RunOptions(tree=str(tree), cell="ur10_x2", pack="generated:101", perception="learned", seed=0, time_limit_s=300.0))
    assert r["status"] == "FAILURE" and r["removed"] < r["total"]
    assert r["stall"]["awaiting_look"] > 0
    assert "await a fresh look" in r["stall"]["message"]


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


@pytest.mark.parametrize("name, objects, perception", [("long_narrow", 19, "learned"), ("floor_plate_tall", 14, "learned"), ("near_walls", 16, "oracle"),
                                                        ("cylinder_grid", 28, "oracle")])
def test_a_hand_written_pack_the_generator_would_not_make_completes(name, objects, perception):
    """long_narrow: a long narrow tray turned -8 degrees, two rows of four stacks. floor_plate_tall: a stack of
    seven cells beside one of two, a plate on the tray floor; a robot that went straight on to the short stack
    while another lifted the tall one's top cell grazed the next cell (1.5 mm), which no look had seen yet: the
    lifted cell's shadow (worldmodel.Shadow) keeps plans out of its place until a camera sees it. near_walls: a
    7 cm cell 5 mm from a tray wall, which no pick over its centre reaches (the wrist meets the wall): the pick
    goes off centre, as far as the cup still seals on the face (planning.pick.pregrasp_points); with the oracle,
    since learned perception reads its small square plate on a long cell as a cell. cylinder_grid: 24 cylindrical
    cells standing 65 mm tall; on four drop spots a bin piled them over its walls (planning.pick.drop_spot spreads
    them over a finer grid); with the oracle, since learned perception never saw a cylinder cell.
    tests/data/user_packs holds three more: one big module with six cables, a square pack with two modules,
    stacks turned 35-50 degrees."""
    pack = Path(__file__).parent / "data" / "user_packs" / f"{name}.yaml"
    r = run_episode(RunOptions(cell="ur10_x2", pack=str(pack), perception=perception, seed=0, time_limit_s=300.0))
    assert r["stall"] is None
    assert r["removed"] == r["total"] == r["in_correct_bin"] == objects and r["collisions"] == 0


def test_three_robots_round_a_raised_tray_see_the_cover_as_big_as_it_is_and_lift_it():
    # the tray on an 8 cm pallet: two of ur10_x3's cameras (turned 120 degrees) each saw part of the cover, and the
    # rectangles fitted round those parts, turned along the image borders, grew the cover's track to 0.73 x 0.84 m,
    # over ur10_2's shoulder: every plan started "in collision" and the run ended at 15 s with 0 of 18 removed
    # (SUCCESS, the cover given up). The track now grows by the outline each view saw (worldmodel.footprint_union)
    pack = Path(__file__).parent / "data" / "user_packs" / "raised_tray.yaml"
    r = run_episode(RunOptions(cell="ur10_x3", pack=str(pack), perception="oracle", seed=0, time_limit_s=12.0))
    (top,) = [o for o in r["objects"] if o["class"] == "battery_top"]
    assert top["t_drop"] is not None and top["in_correct_bin"]
    assert not any("start state is invalid" in text for _, _, text in r["events"])
    assert r["collisions"] == 0 and r["protective_stops"] == 0


def test_one_cover_seen_in_two_strips_by_two_robots_is_lifted_by_one(tmp_path):
    # the side-by-side cell with the shipped home posture, as a user copies it: each camera sees a strip of the
    # cover, 13 cm from the other's; each robot claimed its strip and both lifted the cover (protective stops)
    import re

    cell = tmp_path / "copied.yaml"
    text = (Path(__file__).parent / "data" / "user_cells" / "side_by_side_x2.yaml").read_text()
    cell.write_text(re.sub(r"home_q: \[[0-9.]+,", "home_q: [2.4593,", text))
    r = run_episode(RunOptions(cell=str(cell), perception="oracle", seed=0, time_limit_s=10.0))
    assert any("lie outside every robot's camera view from home" in w for w in r["warnings"])
    (top,) = [o for o in r["objects"] if o["name"] == "Battery_Top"]
    assert top["t_grasp"] is not None and top["robot"] is not None
    grasps = [a for a in r["activity"] if a["kind"] == "grasp" and a["object"] == "Battery_Top"]
    assert {a["robot"] for a in grasps} == {top["robot"]}  # the other robot never came down on it
    assert r["protective_stops"] == 0 and r["collisions"] == 0


def test_a_users_first_tree_without_recovery_or_yield_completes_a_generated_pack(capsys):
    # tests/data/user_trees/simple.yaml: a failed move to a pregrasp left the target claimed; the robot's next
    # RankTargets skipped it (claimed) and so did the other robot's, and both waited until the watchdog (17/18)
    tree = Path(__file__).parent / "data" / "user_trees" / "simple.yaml"
    r = run_episode(RunOptions(tree=str(tree), cell="ur10_x2", pack="generated:101", perception="oracle", seed=0, time_limit_s=300.0))
    assert r["stall"] is None and r["collisions"] == 0
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 18
    (warning,) = r["warnings"]  # no YieldRequested: said before the run
    assert f"{tree}:7:3: warning: no node of this tree obeys the coordinator's order to yield" in warning


def test_five_robots_carry_a_cover_each_saw_only_in_part_without_touching_it():
    # tests/data/user_cells/pentagon_x5.yaml on generated:106: the first robot claimed the cover from its own view
    # (50 cm of 66); the planner carried a cover 16 cm short and another arm came down on the real one (2
    # collisions, then both stuck). The views cut at their borders now grow the track to hold them all.
    cell = Path(__file__).parent / "data" / "user_cells" / "pentagon_x5.yaml"
    r = run_episode(RunOptions(cell=str(cell), pack="generated:106", perception="learned", seed=0, time_limit_s=10.0))
    (top,) = [o for o in r["objects"] if o["name"] == "Battery_Top"]
    assert top["in_correct_bin"]
    assert r["collisions"] == 0 and r["protective_stops"] == 0


def test_a_tree_without_reserve_zone_reports_who_removed_each_object_and_when(tmp_path):
    # nothing in such a tree claims a target, and the removal records began only at a claim: every object was
    # reported removed by nobody, with a makespan of 0 s. The move above the target now starts the record.
    simple = Path(__file__).parent / "data" / "user_trees" / "simple.yaml"
    tree = tmp_path / "no_claims.yaml"
    tree.write_text("".join(line for line in simple.read_text().splitlines(keepends=True) if "ReserveZone" not in line))
    r = run_episode(RunOptions(tree=str(tree), cell="ur10_x2", pack="generated:311", perception="oracle", seed=0, time_limit_s=300.0))
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 5 and r["collisions"] == 0
    for o in r["objects"]:
        assert o["robot"] in ("ur10_1", "ur10_2") and 0 <= o["t_start"] < o["t_grasp"] < o["t_drop"], o
    assert r["makespan_s"] == max(o["t_drop"] for o in r["objects"]) > 0
    assert sum(rb["objects"] for rb in r["robots"].values()) == 5


def test_a_tree_that_never_moves_to_a_bin_keeps_hold_and_its_stall_says_why(tmp_path):
    # Drop released the cover over the pack: it fell back on what it had covered, was counted removed, and the
    # run ended SUCCESS with 1 of 5 objects out. Drop now fails over no bin, and the robot keeps hold.
    simple = Path(__file__).parent / "data" / "user_trees" / "simple.yaml"
    tree = tmp_path / "no_bin_move.yaml"
    tree.write_text("".join(line for line in simple.read_text().splitlines(keepends=True) if "goal: drop" not in line))
    r = run_episode(RunOptions(tree=str(tree), cell="ur10_x2", pack="generated:311", perception="oracle", seed=0, time_limit_s=300.0,
                               stall_s=6.0))
    assert r["status"] == "FAILURE" and r["removed"] == 0 and r["stall"] is not None
    (held,) = [o for o in r["objects"] if o["held_by"]]
    assert held["name"] == "Battery_Top" and held["reason"] == "held"
    assert "not over a bin: nothing released" in r["stall"]["message"]


def test_a_robot_out_of_work_does_not_stop_in_the_way_of_one_still_working():
    # generated:156, the paper's alternating tree: ur10_1 found the last cell given up and its tree ended at home;
    # ur10_2 tried the cell again, blocked by ur10_1's arm until the watchdog (20/21). Robots now stop together.
    r = run_episode(RunOptions(tree="paper_alternating", cell="ur10_x2", pack="generated:156", perception="oracle", seed=0, time_limit_s=400.0))
    assert r["stall"] is None and r["collisions"] == 0
    assert r["removed"] == r["total"] == r["in_correct_bin"] == 21
