# Default disassembly tree: every robot of the cell runs RobotWorker at the same time (Parallel root).
# Robots share the object list (/objects on the blackboard, filled by every Perceive); a robot claims its
# target atomically, and the time-aware conflict check in PlanMove/VacuumGrasp keeps the arms apart, so no
# zone is reserved (compare trees/paper_alternating.yaml, which reserves the whole pack: the paper's turns).
# Precedence is physical: any object nothing lies on is a candidate, nearest first (not by class priority), so
# one robot takes leaf cells while another unscrews.
main_tree_to_execute: Disassembly
include: [robot_worker.yaml]
trees:
  Disassembly:
    Parallel:
      name: robots
      policy: success_on_all
      children:
        - PerRobot: {ID: RobotWorker, zones: "", precedence: physical}
