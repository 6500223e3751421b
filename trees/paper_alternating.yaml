# The paper's protocol as a configuration of the same behaviours: one zone ("pack", defined in the pack
# file) covers the whole pack; a robot holds it for its whole cycle (claim -> grasp -> bin -> home), so the
# robots take turns and the makespan is the sum of the per-object times, as in the paper's Table 1; targets
# follow the paper's strict class priority.
main_tree_to_execute: Disassembly
include: [robot_worker.yaml]
trees:
  Disassembly:
    Parallel:
      name: robots
      policy: success_on_all
      children:
        - PerRobot: {ID: RobotWorker, zones: pack, hold: until_home, precedence: class, straight_on: false}
