"""PlanMove and VacuumGrasp when another robot's pick corridor stands over a lift: the lift waits for it (the
other robot moves on) instead of failing; and a robot left holding an object still in its resting place (its
lift given up) gets out by a straight lift before the joint-space move, instead of planning from a start in
collision forever."""

import numpy as np

from bt_disasm.executor import Episode, RunOptions

TREE = """
trees:
  Main:
    Sequence:
      name: pick_one
      memory: true
      children:
        - Perceive: {name: look, robot: ur10_1}
        - RankTargets: {name: rank, robot: ur10_1, target: "{target}"}
        - PlanMove: {name: to_pregrasp, robot: ur10_1, goal: pregrasp, target: "{target}"}
        - FailureIsSuccess:
            name: grasp_or_give_up
            child:
              VacuumGrasp: {name: grasp, robot: ur10_1, target: "{target}"}
        - Retry:
            name: retry_to_bin
            num_failures: 1000
            child:
              PlanMove: {name: to_bin, robot: ur10_1, goal: drop, target: "{target}"}
        - Drop: {name: drop, robot: ur10_1, target: "{target}"}
"""


def _pick_one_episode(tree_episode) -> tuple[Episode, list]:
    """ur10_1 picks one object with TREE; the list fills with (sim time of the commit, segment) for each of
    ur10_1's commitments."""
    ep = tree_episode(TREE, time_limit_s=60.0)
    ctrl = ep.world.robots["ur10_1"].controller
    committed: list = []
    orig_commit = ctrl.commit

    def commit(start, traj, label=""):
        seg = orig_commit(start, traj, label)
        committed.append((ep.world.time, seg))
        return seg

    ctrl.commit = commit
    return ep, committed


def _run_with_a_claim_over_the_lift(tree_episode, release_when):
    """ur10_2 (idle at home) claims a column over ur10_1's target while ur10_1 descends onto it; the claim is
    given back when ``release_when(ep, t_claim)`` says so (the move to the bin is retried until then).
    Returns the report, the claim and release times, ur10_1's committed segments and its kinematics."""
    ep, committed = _pick_one_episode(tree_episode)
    state: dict = {}
    scene = ep.services.motion.scene

    def on_tick(ti):
        if "claimed" not in state and committed and committed[-1][1].label == "approach":
            T = scene.arms["ur10_1"].kin.tool_pose(committed[-1][1].traj.positions[-1])
            cx, cy, z = T[:3, 3]
            scene.claim("ur10_2", [], (cx, cy, 0.05, 0.05, 0.0, z + 0.05, z + 0.10))
            state["claimed"] = ti.sim_time
        elif "claimed" in state and "released" not in state and release_when(ep, state["claimed"]):
            scene.release("ur10_2")
            state["released"] = ti.sim_time

    ep.on_tick = on_tick
    try:
        report = ep.run()
    finally:
        ep.close()
    segments = [seg for _, seg in committed]
    return report, state.get("claimed"), state.get("released"), segments, scene.arms["ur10_1"].kin


def test_a_lift_under_another_robots_claim_waits_for_it_then_lifts(tree_episode):
    report, t_claim, t_release, segments, _ = _run_with_a_claim_over_the_lift(tree_episode, lambda ep, t0: ep.world.time >= t0 + 4.0)
    assert t_claim is not None and t_release is not None
    assert report["status"] == "SUCCESS", report["events"][-5:]
    assert report["removed"] == 1 and report["collisions"] == 0
    lift = next(s for s in segments if s.label == "lift")
    assert lift.start >= t_release - 1e-6  # it waited for the claim to go
    assert "escape" not in [s.label for s in segments]


def test_an_object_held_in_place_is_lifted_out_before_the_move_to_the_bin(tree_episode):
    # the claim stays until the grasp has given up waiting for it: the object is held, still in the pack
    report, t_claim, t_release, segments, kin = _run_with_a_claim_over_the_lift(
        tree_episode, lambda ep, t0: any("grasp" in text and "lift" in text for _, lvl, text in ep.services.events if lvl == "WARN")
    )
    assert t_claim is not None and t_release is not None
    labels = [s.label for s in segments]
    assert "lift" not in labels
    assert labels[-2:] == ["escape", "drop"], labels
    assert report["status"] == "SUCCESS", report["events"][-5:]
    assert report["removed"] == 1 and report["collisions"] == 0
    escape = segments[-2]
    assert escape.start >= t_release - 1e-6
    a, b = (kin.tool_pose(q)[:3, 3] for q in (escape.traj.positions[0], escape.traj.positions[-1]))
    assert np.linalg.norm(b[:2] - a[:2]) < 0.005 and b[2] - a[2] > 0.05  # straight up and out


def test_the_move_to_the_bin_is_committed_behind_the_lift_before_the_lift_has_run(tree_episode):
    # pipelined picks: VacuumGrasp succeeds once lift and twist are committed, so the move to the bin is planned
    # from where they end and queued right behind them while the arm is still in the pack
    ep, committed = _pick_one_episode(tree_episode)
    try:
        report = ep.run()
    finally:
        ep.close()
    assert report["status"] == "SUCCESS" and report["removed"] == 1 and report["collisions"] == 0
    by_label = {seg.label: (t, seg) for t, seg in committed}
    assert {"approach", "lift", "twist", "drop"} <= set(by_label), list(by_label)
    t_lift, lift = by_label["lift"]
    _, twist = by_label["twist"]
    t_drop, drop = by_label["drop"]
    assert t_drop < lift.end  # planned while the lift was still to run
    assert abs(drop.start - twist.end) < 1e-6  # and it starts the moment the twist ends
    assert t_lift >= by_label["approach"][1].end - 1e-6  # the lift is committed only once the cup is down


def test_a_claimed_corridor_keeps_rests_out_but_not_moves_through_it():
    ep = Episode(RunOptions(cell="ur10_x2", perception="oracle", seed=0))
    try:
        motion, scene = ep.services.motion, ep.services.motion.scene
        q = np.asarray(ep.cell.robot("ur10_1").home_q, dtype=float)
        others = motion.others_rest("ur10_1")
        assert scene.state_valid("ur10_1", q, others, robot_margin=motion.opts.robot_margin)
        x, y, z = scene.arms["ur10_1"].kin.tool_pose(q)[:3, 3]
        scene.claim("ur10_2", [], (x, y, 0.05, 0.05, 0.0, z - 0.05, z + 0.05))  # a column through ur10_1's tool
        assert not scene.state_valid("ur10_1", q, others, robot_margin=motion.opts.robot_margin)
        assert scene.state_valid("ur10_1", q, others, robot_margin=motion.opts.robot_margin, claims=False)
    finally:
        ep.close()
