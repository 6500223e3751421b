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
