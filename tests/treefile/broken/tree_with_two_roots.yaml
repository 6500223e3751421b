trees:
  Main:  # error: tree 'Main' must have exactly one root node, found 2 (WaitSim, Perceive)
    WaitSim: {seconds: 1}
    Perceive: {robot: ur10_1}
