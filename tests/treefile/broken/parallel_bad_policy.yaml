trees:
  Main:
    Parallel:
      policy: success_on_al  # error: Parallel policy must be one of success_on_all, success_on_one, not 'success_on_al' (hint: did you mean 'success_on_all'
      children: [{WaitSim: {seconds: 1}}]
