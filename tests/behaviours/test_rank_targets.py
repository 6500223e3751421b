"""TargetKnown (the tree's straight_on step): after a drop, a robot that already knows a target it may take
goes from the bin straight to it; one that knows none (after the cover: everything under it is unseen) goes
home to look. ``--set RobotWorker.straight_on=false`` restores the paper's home-every-cycle protocol.
Hold-offs (a target left alone a while after a failed attempt) expire and are dropped."""

from bt_disasm.executor import Episode, RunOptions


def _labels(overrides: dict) -> list[str]:
    ep = Episode(RunOptions(cell="ur10_x1", perception="oracle", seed=0, time_limit_s=30.0, overrides=overrides))
    ctrl = ep.world.robots["ur10_1"].controller
    labels: list[str] = []
    commit = ctrl.commit
    ctrl.commit = lambda start, traj, label="": (labels.append(label), commit(start, traj, label))[1]
    try:
        ep.run()
    finally:
        ep.close()
    return labels


def _after_drops(labels: list[str]) -> list[str]:
    return [labels[i + 1] for i, x in enumerate(labels[:-1]) if x == "drop"]


def test_after_a_drop_a_known_target_is_taken_straight_from_the_bin():
    after = _after_drops(_labels({}))
    assert after[0] == "home"  # the cover: nothing under it has been seen yet
    assert "pregrasp" in after[1:]  # later, the next screw / leaf cell is already known


def test_straight_on_false_goes_home_after_every_drop():
    after = _after_drops(_labels({"RobotWorker.straight_on": "false"}))
    assert len(after) >= 3 and set(after) == {"home"}


def test_hold_offs_last_the_cells_parameters_and_expire():
    ep = Episode(RunOptions(cell="ur10_x1", perception="oracle", seed=0))
    try:
        co = ep.services.coordinator
        co.hold_off("ur10_1", 1, 0.0, blocked=True)  # only other robots were in the way: blocked_hold_s
        co.hold_off("ur10_1", 2, 0.0, blocked=False)  # no way to reach it: unreachable_hold_s
        p = co.params
        assert co.holdoffs.blocked == {("ur10_1", 1): p.blocked_hold_s}
        assert co.holdoffs.unreachable == {("ur10_1", 2): p.unreachable_hold_s}
        co.hold_off("ur10_1", 3, 1.0, blocked=True)  # the first has run out by then and is dropped
        assert co.holdoffs.blocked == {("ur10_1", 3): 1.0 + p.blocked_hold_s}
    finally:
        ep.close()


AWAIT_TREE = """
trees:
  Main:
    Sequence:
      name: check
      memory: true
      children:
        - Perceive: {name: look, robot: ur10_1}
        - RankTargets: {name: rank, robot: ur10_1, target: "{target}"}
        - ReserveZone: {name: claim, robot: ur10_1, target: "{target}"}
        - PlanMove: {name: to_pregrasp, robot: ur10_1, goal: pregrasp, target: "{target}"}
        - Inverter:
            name: nothing_brought
            child:
              AwaitLook: {name: others_look, robot: ur10_1}
"""


def _await_look_wait(tree_episode, cell: str) -> float:
    """Sim time AwaitLook spent before giving up, for ur10_1 above its (claimed, so not takeable) cover."""
    ep = tree_episode(AWAIT_TREE, cell)
    try:
        report = ep.run()
        assert report["status"] == "SUCCESS", report["events"][-5:]
        return ep.world.time - ep.world.robots["ur10_1"].controller.busy_until
    finally:
        ep.close()


def test_await_look_waits_for_a_robot_at_home_not_for_none(tree_episode):
    # ur10_2 rests at home (it has no tree here): its look comes at once, far sooner than ur10_1 could get home,
    # so ur10_1 waits for it where it is (one idle poll plus the look slack) before giving up, since that look
    # brings nothing new
    from bt_disasm.coordination import CoordinationParams

    p = CoordinationParams()
    slack = p.idle_poll_s + p.look_slack_s
    waited = _await_look_wait(tree_episode, "ur10_x2")
    assert slack - 0.05 <= waited <= slack + 0.1
    assert _await_look_wait(tree_episode, "ur10_x1") < 0.05  # alone in the cell: no look to wait for, go home
