trees:
  Main:
    Sequence:
      name: main
      children:
        - WaitSim: {name: wait, seconds: 1}
        - WaitSim: {name: wait, seconds: 2}  # error: duplicate node name 'main.wait'
