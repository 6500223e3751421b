trees:
  Main:
    PlanMove: {robot: ur10_1, gaol: home}  # error: 'PlanMove' has no port or argument 'gaol' (hint: did you mean 'goal'?)
# error-at: 3: required input port 'goal' of 'PlanMove' is not set (hint: is 'gaol' meant to be 'goal'?)
