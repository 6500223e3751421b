# One robot's work loop (instantiated once per robot by PerRobot, in the robot's blackboard namespace).
# Each cycle: look (the paper refreshes vision before every move), pick the best target, claim it, move
# above it, grasp it, carry it to its bin, drop it, then go straight on to a target it already knows
# (straight_on), wait for another robot's look from home if that comes sooner than its own way home, or go home to look
# again. A robot still holding something (its move to the bin failed) picks nothing new: it keeps trying to put the object
# away first. If no target can be taken, give back any
# claim (putting away anything still held), go home, and wait while work remains (another robot may
# uncover more); stop when none is left. A robot with free hands whose known work is only blocked by the others
# waits where it is instead of going home, unless that is over the pack (where it would block them in turn) or its view from
# there misses a place that awaits a look (a lifted object's place, a track to be seen again): the home view takes in the tray.
# Each cycle starts by asking the coordinator whether this robot must yield (its wait-for graph found a cycle
# of waits, or another robot blocked by this one while it rests): then it parks out of the way until released.
# Faults (--faults; docs/trees.md, "Faults and recovery"): a robot that goes down stops its work at once
# (RobotDown, first in a reactive Selector, halts the rest), withdraws to its parking pose out of the others' way if it can,
# and its branch ends there (remove withdraw_if_possible to leave it where it stopped); a grasp whose vacuum did not seal is tried
# again from above (twice); an object that slipped off fails the move to the bin, and the recovery branch
# gives everything back, so the next look finds the object where it fell and someone claims it again.
trees:
  RobotWorker:
    _ports: {robot: "", zones: "", hold: until_exit, precedence: class, straight_on: true}
    Selector:
      name: unless_down
      memory: false
      children:
        - Sequence:
            name: out_of_service
            memory: true
            children:
              - RobotDown: {name: down, robot: "{robot}"}
              - FailureIsSuccess:
                  name: withdraw_if_possible
                  child:
                    Retry:  # another robot in the way waits on it, or is made to yield to it
                      name: retry_withdraw
                      num_failures: 20
                      child:
                        Sequence:
                          name: withdraw
                          memory: true
                          children:
                            - WaitSim: {name: pause, seconds: 0.5}
                            - PlanMove: {name: withdraw_to_park, robot: "{robot}", goal: park, escape: true}
        - Inverter:
            name: until_no_work
            child:
              Repeat:
                name: cycles
                num_success: -1
                child:
                  Sequence:
                    name: cycle
                    memory: true
                    children:
                      - FailureIsSuccess:
                          name: yield_if_asked
                          child:
                            Sequence:
                              name: yield
                              memory: true
                              children:
                                - YieldRequested: {name: asked_to_yield, robot: "{robot}"}
                                - PlanMove: {name: to_park, robot: "{robot}", goal: park}
                                - AwaitRelease: {name: parked, robot: "{robot}"}
                      - Perceive: {name: perceive, robot: "{robot}"}
                      - Selector:
                          name: work_or_wait
                          memory: true
                          children:
                            - Sequence:
                                name: pick_and_place
                                memory: true
                                children:
                                  - Inverter:
                                      name: hands_free
                                      child:
                                        Holding: {name: still_holding, robot: "{robot}"}
                                  - RankTargets: {name: rank, robot: "{robot}", target: "{target}", precedence: "{precedence}"}
                                  - ReserveZone: {name: reserve, robot: "{robot}", target: "{target}", zones: "{zones}", hold: "{hold}"}
                                  - PlanMove: {name: to_pregrasp, robot: "{robot}", goal: pregrasp, target: "{target}"}
                                  - Selector:
                                      name: grasp_or_regrasp
                                      memory: true
                                      children:
                                        - VacuumGrasp: {name: grasp, robot: "{robot}", target: "{target}"}
                                        - Sequence:
                                            name: regrasp_if_not_sealed
                                            memory: true
                                            children:
                                              - GraspSealFailed: {name: not_sealed, robot: "{robot}"}
                                              - Retry:
                                                  name: retry_regrasp
                                                  num_failures: 2
                                                  child:
                                                    VacuumGrasp: {name: regrasp, robot: "{robot}", target: "{target}"}
                                  - Retry:
                                      name: retry_to_bin
                                      num_failures: 3
                                      child:
                                        PlanMove: {name: to_bin, robot: "{robot}", goal: drop, target: "{target}"}
                                  - Drop: {name: drop, robot: "{robot}", target: "{target}"}
                                  - Selector:
                                      name: next_or_home
                                      memory: true
                                      children:
                                        - TargetKnown: {name: straight_on, robot: "{robot}", precedence: "{precedence}", enabled: "{straight_on}"}
                                        - AwaitLook: {name: others_look, robot: "{robot}", precedence: "{precedence}", enabled: "{straight_on}"}
                                        - PlanMove: {name: to_home, robot: "{robot}", goal: home}
                            - Sequence:
                                name: recover_or_wait
                                memory: true
                                children:
                                  - FailureIsSuccess:
                                      name: put_away_held
                                      child:
                                        Sequence:
                                          name: dispose
                                          memory: true
                                          children:
                                            - Holding: {name: holding, robot: "{robot}"}
                                            - Retry:
                                                name: retry_dispose_move
                                                num_failures: 3
                                                child:
                                                  PlanMove: {name: dispose_to_bin, robot: "{robot}", goal: drop, target: "{target}"}
                                            - Drop: {name: dispose_drop, robot: "{robot}", target: "{target}"}
                                  - ReleaseReservations: {name: release, robot: "{robot}"}
                                  - FailureIsSuccess:
                                      name: try_home
                                      child:
                                        Selector:
                                          name: wait_here_or_home
                                          memory: true
                                          children:
                                            - Sequence:
                                                name: hands_free_work_in_sight
                                                memory: true
                                                children:
                                                  - Inverter:
                                                      name: not_holding
                                                      child:
                                                        Holding: {name: holding_still, robot: "{robot}"}
                                                  - ClearOfPack: {name: not_over_the_pack, robot: "{robot}"}
                                                  - SeesAwaited: {name: sees_what_awaits_a_look, robot: "{robot}"}
                                                  - TargetKnown: {name: work_in_sight, robot: "{robot}", precedence: "{precedence}", enabled: "{straight_on}", blocked_count: true}
                                            - PlanMove: {name: back_home, robot: "{robot}", goal: home}
                                  - WorkRemains: {name: work_remains, robot: "{robot}"}
                                  - WaitSim: {name: wait}
