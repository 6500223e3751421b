# All errors of a file are reported, not just the first.
trees:
  Main:
    Sequence:
      children:
        - Perceiv: {robot: ur10_1}  # error: unknown node type 'Perceiv'
        - Drop: {robot: ur10_1}  # error: required input port 'target' of 'Drop' is not set
        - Inverter: {}  # error: decorator 'Inverter' must have exactly one child, found 0
