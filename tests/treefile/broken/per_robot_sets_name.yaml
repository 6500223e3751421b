main_tree_to_execute: Main
trees:
  Main:
    Parallel:
      children:
        - PerRobot: {ID: Worker, name: arm}  # error: PerRobot sets `name` itself
  Worker:
    _ports: {robot: ""}
    Perceive: {robot: "{robot}"}
