main_tree_to_execute: Main
trees:
  Main:
    SubTree: {ID: Loop, name: l}
  Loop:
    Sequence:
      children:
        - WaitSim: {seconds: 1}
        - SubTree: {ID: Loop, name: again}  # error: SubTree recursion: Loop -> Loop
