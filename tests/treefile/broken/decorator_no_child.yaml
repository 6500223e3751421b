trees:
  Main:
    Sequence:
      children:
        - Retry: {num_failures: 2}  # error: decorator 'Retry' must have exactly one child, found 0
