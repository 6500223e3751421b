trees:
  Main:
    Sequence:
      memory: sometimes  # error: memory of 'Sequence' must be true or false, not 'sometimes'
      children: [{WaitSim: {seconds: 1}}]
