trees:
  Worker:
    WaitSim: {seconds: 3}
