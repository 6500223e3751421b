trees:
  Main:
    Inverter:  # error: decorator 'Inverter' must have exactly one child, found 2
      children:
        - WaitSim: {seconds: 1}
        - WaitSim: {seconds: 2}
