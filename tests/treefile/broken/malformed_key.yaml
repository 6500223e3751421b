trees:
  Main:
    Drop: {robot: ur10_1, target: "{target"}  # error: malformed blackboard reference '{target'
