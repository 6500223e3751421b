trees:
  Main:
    VacuumGrasp: {robot: ur10_1, target: first}  # error: input port 'target' of 'VacuumGrasp': 'first' is not a valid int
