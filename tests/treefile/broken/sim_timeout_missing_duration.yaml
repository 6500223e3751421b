trees:
  Main:
    SimTimeout:  # error: required input port 'duration' of 'SimTimeout' is not set
      child: {WaitSim: {seconds: 1}}
