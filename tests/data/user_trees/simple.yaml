# A user's first tree: each robot looks, takes the best target, puts it away, goes home; it waits a moment when
# there is nothing to take, and stops when no work is left. No recovery branch (a failed move leaves its claim
# behind: RankTargets gives it back when its robot chooses again) and no yield block (each robot's subtree runs
# under the default yield guard, and `bt-disasm validate` says so: docs/trees.md).
main_tree_to_execute: Main
trees:
  Main:
    Parallel:
      name: robots
      policy: success_on_all
      children:
        - PerRobot: {ID: Worker}
  Worker:
    _ports: {robot: ""}
    Inverter:
      name: until_done
      child:
        Repeat:
          name: forever
          num_success: -1
          child:
            Sequence:
              name: cycle
              memory: true
              children:
                - Perceive: {name: look, robot: "{robot}"}
                - Selector:
                    name: work_or_wait
                    memory: true
                    children:
                      - Sequence:
                          name: pick
                          memory: true
                          children:
                            - RankTargets: {name: rank, robot: "{robot}", target: "{target}", precedence: physical}
                            - ReserveZone: {name: claim, robot: "{robot}", target: "{target}"}
                            - PlanMove: {name: above, robot: "{robot}", goal: pregrasp, target: "{target}"}
                            - VacuumGrasp: {name: grasp, robot: "{robot}", target: "{target}"}
                            - PlanMove: {name: to_bin, robot: "{robot}", goal: drop, target: "{target}"}
                            - Drop: {name: drop, robot: "{robot}", target: "{target}"}
                            - PlanMove: {name: home, robot: "{robot}", goal: home}
                      - Sequence:
                          name: wait
                          memory: true
                          children:
                            - WorkRemains: {name: work_remains, robot: "{robot}"}
                            - WaitSim: {name: pause, seconds: 0.5}
