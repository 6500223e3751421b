trees:
  Main:
    Drop: {robot: ur10_1, target: "{/target}"}  # error: root blackboard key '{/target}' is not supported
