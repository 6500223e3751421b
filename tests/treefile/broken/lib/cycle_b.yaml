include: [../include_cycle.yaml]
trees:
  B:
    WaitSim: {seconds: 1}
