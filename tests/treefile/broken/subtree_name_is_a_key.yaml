main_tree_to_execute: Main
trees:
  Main:
    Sequence:
      children:
        - SubTree: {ID: Worker, name: "{target}"}  # error: node names are literal text, '{target}' looks like a blackboard key
        - SubTree: {ID: Worker, name: a/b}  # error: SubTree name 'a/b' cannot be a blackboard namespace
  Worker:
    WaitSim: {seconds: 1}
