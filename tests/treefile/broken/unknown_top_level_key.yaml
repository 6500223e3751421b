main_tree: Main  # error: unknown top-level key 'main_tree' (hint: did you mean 'main_tree_to_execute'?)
trees:
  Main:
    WaitSim: {seconds: 1}
