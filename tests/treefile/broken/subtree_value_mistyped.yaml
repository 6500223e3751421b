main_tree_to_execute: Main
trees:
  Main:
    SubTree: {ID: Worker, name: w, tries: many}  # error: value 'many' passed to port 'tries' of tree 'Worker' is used as argument 'num_failures' of 'Retry': 'many' is not a valid int
  Worker:
    _ports: {tries: 3}
    Retry: {num_failures: "{tries}", child: {WaitSim: {seconds: 1}}}
