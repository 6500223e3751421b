main_tree_to_execute: Main
trees:
  Main:
    SubTree: {ID: Worker, name: w, robt: ur10_1}  # error: SubTree attribute 'robt' is not a port of tree 'Worker'
  Worker:
    _ports: {robot: ""}
    Perceive: {robot: "{robot}"}
