trees:
  Main:
    Parallel:
      children:
        - PerRobot: {zones: ""}  # error: PerRobot needs `ID`
