trees:
  Main:
    Compare: {value: 3, op: ">", expected: 1}  # error: input port 'value' of 'Compare': a value of type object cannot be written as a literal
