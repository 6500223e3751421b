"""VacuumGrasp recovery: a grasp at a track where nothing is (a stale or phantom detection) feels no contact,
backs out the way it came, and marks the track lost, so no robot tries it again and the next look can make a
fresh track if something is there after all."""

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


def test_a_grasp_that_feels_nothing_backs_out_and_marks_the_track_lost(tmp_path):
    tree = tmp_path / "phantom.yaml"
    tree.write_text(TREE)
    ep = Episode(RunOptions(tree=str(tree), cell="ur10_x2", perception="oracle", seed=0, time_limit_s=20.0))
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
