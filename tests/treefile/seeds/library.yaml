trees:
  Worker:
    _ports: {robot: "", pause: 1}
    Sequence:
      name: work
      children:
        - Perceive: {name: look, robot: "{robot}"}
        - Selector:
            name: choose
            children:
              - RankTargets: {name: rank, robot: "{robot}", target: "{target}"}
              - Inverter: {name: no, child: {WaitSim: {name: wait, seconds: "{pause}"}}}
        - SubTree: {ID: Move, name: move, who: "{robot}", where: "{target}"}
  Move:
    _ports: {who: "", where: 0}
    PlanMove: {name: go, robot: "{who}", goal: pregrasp, target: "{where}"}
