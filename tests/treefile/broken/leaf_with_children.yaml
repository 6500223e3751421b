trees:
  Main:
    WaitSim:  # error: leaf 'WaitSim' cannot have children, found 1
      seconds: 1
      child: {WaitSim: {seconds: 2}}
