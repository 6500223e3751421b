trees:
  Main:
    _ports: [robot]  # error: `_ports` of tree 'Main' must be a mapping of port -> default value
    WaitSim: {seconds: 1}
