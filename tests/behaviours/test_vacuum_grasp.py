"""VacuumGrasp recovery: a grasp at a track where nothing is (a stale or phantom detection) feels no contact,
backs out the way it came, and marks the track lost, so no robot tries it again and the next look can make a
fresh track if something is there after all. A grasp on an object still screwed down (a screw perception missed)
seals and stays down: that track is right, so it is kept, and every robot leaves it until something is removed."""

import numpy as np

from bt_disasm.executor import Episode, RunOptions
from bt_disasm.worldmodel import Track, TrackState

TREE = """
trees:
  Main:
    Sequence:
      name: pick_phantom
      memory: true
      children:
        - PlanMove: {name: to_pregrasp, robot: ur10_1, goal: pregrasp, target: 99}
        - VacuumGrasp: {name: grasp, robot: ur10_1, target: 99}
"""


def _episode(tmp_path, tree_text: str, pack_text: str | None = None, time_limit_s: float = 20.0) -> Episode:
    """An oracle episode (ur10_x2, seed 0) running ``tree_text`` on ``pack_text`` (None: the shipped pack)."""
    tree, pack = tmp_path / "tree.yaml", tmp_path / "pack.yaml"
    tree.write_text(tree_text)
    if pack_text is not None:
        pack.write_text(pack_text)
    return Episode(RunOptions(tree=str(tree), cell="ur10_x2", pack=str(pack) if pack_text is not None else "nissan_env200",
                              perception="oracle", seed=0, time_limit_s=time_limit_s))


def test_a_grasp_that_feels_nothing_backs_out_and_marks_the_track_lost(tmp_path):
    ep = _episode(tmp_path, TREE)
    try:
        # a "screw" floating 7 cm above the cover: the cup will stop at its top face and touch nothing
        point = np.array([-0.05, 0.05, 0.20])
        ep.services.model.tracks[99] = Track(99, "screw", point, (-0.05, 0.05, 0.02, 0.02, 0.0), 0.20, 0.9, 0.0, 0.0)
        report = ep.run()
        arm = ep.services.motion.scene.arms["ur10_1"]
        tool = arm.kin.tool_pose(ep.world.robots["ur10_1"].controller.final_q)[:3, 3]
    finally:
        ep.close()
    assert report["status"] == "FAILURE"
    assert any("no contact at the suction cup" in text for _, _, text in report["events"])
    assert ep.services.model.tracks[99].state == TrackState.LOST
    assert ep.services.grippers["ur10_1"].held is None
    # back at the pregrasp height it started the approach from, not left hovering at the phantom's face
    assert abs(tool[2] - (point[2] + ep.cell.approach_height_m)) < 0.01
    assert report["collisions"] == 0


HELD_PACK = """
name: one_screwed_cable
origin: [0, 0, 0]
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.5, 0.4, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Module, class: battery_module, size: [0.2, 0.14, 0.04], xyz: [0, 0, 0.03], mass: 1.0}
  - {name: Cable, class: cable, size: [0.16, 0.03, 0.008], xyz: [0, 0, 0.054], mass: 0.05, covers: [Module]}
  - {name: Screw, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.06, 0, 0.064], mass: 0.02, holds: [Cable]}
"""


def test_a_grasp_on_an_object_held_down_backs_out_keeps_the_track_and_every_robot_leaves_it(tmp_path):
    ep = _episode(tmp_path, TREE, HELD_PACK)
    try:
        # the cable where it is, seen without its screw: the cup seals on it away from the screw
        point = np.array([-0.03, 0.0, 0.058])
        ep.services.model.tracks[99] = Track(99, "cable", point, (0.0, 0.0, 0.16, 0.03, 0.0), 0.058, 0.9, 0.0, 0.0)
        report = ep.run()
    finally:
        ep.close()
    assert report["status"] == "FAILURE"
    assert any("would not come up" in text for _, _, text in report["events"])
    assert not any("no contact" in text for _, _, text in report["events"])
    assert ep.services.model.tracks[99].state != TrackState.LOST  # it is there: not a phantom
    assert ep.services.coordinator.left_by_all(99, ["ur10_1", "ur10_2"])
    assert ep.services.grippers["ur10_1"].held is None
    assert {o["name"]: o["reason"] for o in report["objects"]}["Cable"] == "held down"
    assert report["collisions"] == 0


PIECE_PACK = """
name: a_cell_and_a_plate
origin: [0, 0, 0]
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.5, 0.4, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Cell, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.08, 0.04, 0.01475], mass: 0.3}
  - {name: Plate, class: plate, size: [0.08, 0.05, 0.005], xyz: [0.12, -0.1, 0.0125], mass: 0.05}
"""

PUT_AWAY = """
trees:
  Main:
    Sequence:
      name: put_away
      memory: true
      children:
        - PlanMove: {name: to_pregrasp, robot: ur10_1, goal: pregrasp, target: 99}
        - VacuumGrasp: {name: grasp, robot: ur10_1, target: 99}
        - PlanMove: {name: to_bin, robot: ur10_1, goal: drop, target: 99}
        - Drop: {name: drop, robot: ur10_1, target: 99}
"""


def test_a_piece_of_a_cell_seen_as_a_plate_weighs_as_a_cell_and_goes_to_the_cell_bin(tmp_path):
    # tests/data/user_packs/tall_stacks.yaml: one look at the last cell of a stack found a 4 x 3 cm "plate" on its
    # face and nothing else; the cup sealed on the cell and the plate bin got it
    ep = _episode(tmp_path, PUT_AWAY, PIECE_PACK, time_limit_s=30.0)
    try:
        point = np.array([-0.04, 0.07, 0.0195])  # over a corner of the cell's face
        ep.services.model.tracks[99] = Track(99, "plate", point, (-0.04, 0.07, 0.04, 0.03, 0.4), 0.0195, 0.7, 0.0, 0.0)
        report = ep.run()
        track = ep.services.model.tracks[99]
    finally:
        ep.close()
    assert any("weighs 0.30 kg on the cup, as a leaf_cell, not a plate" in text for _, _, text in report["events"])
    assert track.object_class == "leaf_cell" and track.weighed
    assert max(track.footprint[2:4]) >= 0.16  # the planner carries a cell-sized box, not the piece
    cell = {o["name"]: o for o in report["objects"]}["Cell"]
    assert cell["in_correct_bin"] and cell["bin"].startswith("cell_bin"), cell
    assert report["collisions"] == 0
