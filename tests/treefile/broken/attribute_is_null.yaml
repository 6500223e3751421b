trees:
  Main:
    Perceive: {robot: }  # error: attribute 'robot' has no value (hint: write '' for an empty string)
