trees:
  Main:
    Perceive: {robot: [ur10_1, ur10_2]}  # error: attribute 'robot' must be a single value, not a list or mapping
