trees:
  Main:
    RankTargets: {robot: ur10_1, target: 3}  # error: output port 'target' of 'RankTargets' must be bound to a blackboard key
