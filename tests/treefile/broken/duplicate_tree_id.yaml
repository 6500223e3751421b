main_tree_to_execute: Main
trees:
  Main:
    SubTree: {ID: Worker, name: w}
  Worker:
    WaitSim: {seconds: 1}
  Worker:  # error: duplicate key 'Worker' (hint: first given at line 5)
    WaitSim: {seconds: 2}
