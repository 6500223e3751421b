trees:
  Main:
    Compare: {value: "{objects}", op: "=>", expected: 1}  # error: argument 'op' of 'Compare': '=>' is not a valid Comparison
