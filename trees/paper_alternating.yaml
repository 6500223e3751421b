# The paper's protocol as a configuration of the same behaviours: one zone ("pack", defined in the pack
# file) covers the whole pack; a robot holds it from before it moves to its target until it has left the
# pack with the object, so the robots take turns in the pack exactly as in the paper's Algorithm 2.
main_tree_to_execute: Disassembly
include: [robot_worker.yaml]
trees:
  Disassembly:
    Parallel:
      name: robots
      policy: success_on_all
      children:
        - PerRobot: {ID: RobotWorker, zones: pack}
