trees:
  Main:
    Sequence:
      children:
        - perceive: {robot: ur10_1}  # error: unknown node type 'perceive' (hint: did you mean 'Perceive'?)
