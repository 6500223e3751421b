main_tree_to_execute: Main
trees:
  Main:
    SubTree: {ID: Wroker, name: w}  # error: unknown SubTree ID 'Wroker' (hint: did you mean 'Worker'?)
  Worker:
    WaitSim: {seconds: 1}
