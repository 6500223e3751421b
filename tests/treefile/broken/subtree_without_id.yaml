trees:
  Main:
    SubTree: {name: w}  # error: a SubTree needs an ID
