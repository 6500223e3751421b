"""ClearOfPack (the recovery branch's "may I wait here?"): clear at home, not at a pregrasp over the pack, where a
robot waiting for blocked work would stand in the way of the robots it waits for."""


TREE = """
trees:
  Main:
    Sequence:
      name: check
      memory: true
      children:
        - ClearOfPack: {name: clear_at_home, robot: ur10_1}
        - Perceive: {name: look, robot: ur10_1}
        - RankTargets: {name: rank, robot: ur10_1, target: "{target}"}
        - PlanMove: {name: to_pregrasp, robot: ur10_1, goal: pregrasp, target: "{target}"}
        - Inverter:
            name: over_the_pack
            child:
              ClearOfPack: {name: clear_above_target, robot: ur10_1}
"""


def test_clear_of_pack_at_home_but_not_above_a_target(tree_episode):
    ep = tree_episode(TREE)
    try:
        report = ep.run()
    finally:
        ep.close()
    assert report["status"] == "SUCCESS", report["events"][-5:]


SEES_TREE = """
trees:
  Main:
    Sequence:
      name: check
      memory: true
      children:
        - Perceive: {name: look_from_home, robot: ur10_1}
        - SeesAwaited: {name: nothing_awaits, robot: ur10_1}
        - RankTargets: {name: rank, robot: ur10_1, target: "{target}"}
        - PlanMove: {name: to_pregrasp, robot: ur10_1, goal: pregrasp, target: "{target}"}
        - VacuumGrasp: {name: lift, robot: ur10_1, target: "{target}"}
        - Perceive: {name: look_holding_it, robot: ur10_1}
        - Inverter:
            name: place_hidden
            child:
              SeesAwaited: {name: sees_place_under_held, robot: ur10_1}
        - PlanMove: {name: to_bin, robot: ur10_1, goal: drop, target: "{target}"}
        - Drop: {name: drop, robot: ur10_1, target: "{target}"}
        - PlanMove: {name: home, robot: ur10_1, goal: home}
        - Perceive: {name: look_again_from_home, robot: ur10_1}
        - SeesAwaited: {name: place_seen, robot: ur10_1}
"""


def test_sees_awaited_fails_while_the_place_of_a_lifted_object_is_out_of_view_and_holds_once_home_sees_it(tree_episode):
    # the cover is lifted: what lies under it awaits a look; the robot holding it over the place cannot see it,
    # from home after the drop it does (the look there ends the shadow, and nothing else awaits one)
    ep = tree_episode(SEES_TREE, time_limit_s=60.0)
    try:
        report = ep.run()
        awaited = ep.services.model.awaiting_look()
    finally:
        ep.close()
    assert report["status"] == "SUCCESS", report["events"][-5:]
    assert awaited == []
