main_tree_to_execute: Mian  # error: main tree 'Mian' is not defined (hint: did you mean 'Main'?)
trees:
  Main:
    WaitSim: {seconds: 1}
