trees:
  Main:
    WaitSim: {seconds: 1}  # error: YAML syntax error: character U+0001 is not allowed in YAML
