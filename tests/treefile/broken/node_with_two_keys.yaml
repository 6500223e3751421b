trees:
  Main:
    Sequence:
      children:
        - WaitSim:  # error: a node must have exactly one key (its type), found 2: WaitSim, seconds
          seconds: 1
