main_tree_to_execute: Main
trees:
  Main:
    Sequence:
      children:
        - SubTree: {ID: Worker, name: w}
        - SubTree: {ID: Worker, name: w}  # error: two SubTrees use the blackboard namespace '/w'
  Worker:
    WaitSim: {seconds: 1}
