trees:
  Main:
    Sequence:
      children:
        - Perceiv: {robot: ur10_1}  # error: unknown node type 'Perceiv' (hint: did you mean 'Perceive'?)
