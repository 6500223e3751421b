trees:
  Main:
    _ports: {pause: soon}  # error: default 'soon' of parameter 'pause' of tree 'Main' is used as input port 'seconds' of 'WaitSim': 'soon' is not a valid float
    WaitSim: {seconds: "{pause}"}
