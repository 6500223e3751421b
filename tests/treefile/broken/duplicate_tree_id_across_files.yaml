main_tree_to_execute: Main
include: [lib/worker.yaml]
trees:
  Main:
    SubTree: {ID: Worker, name: w}
  Worker:
    WaitSim: {seconds: 1}
# error-at: lib/worker.yaml:2: tree 'Worker' is defined twice (hint: first defined at
