trees:
  Main:
    Selector: {memory: true}  # error: composite 'Selector' has no children
