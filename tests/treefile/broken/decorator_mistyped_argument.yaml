trees:
  Main:
    Retry:
      num_failures: three  # error: argument 'num_failures' of 'Retry': 'three' is not a valid int
      child: {WaitSim: {seconds: 1}}
