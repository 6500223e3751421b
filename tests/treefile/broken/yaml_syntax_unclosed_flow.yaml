# A flow mapping that is never closed.
trees:
  Main:
    WaitSim: {seconds: 1
  Other:  # error: YAML syntax error
    WaitSim: {seconds: 1}
