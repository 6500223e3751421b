trees:
  Main:
    Sequence:
      children:
        - Drop: {robot: ur10_1}  # error: required input port 'target' of 'Drop' is not set
