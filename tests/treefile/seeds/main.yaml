main_tree_to_execute: Main
include: [library.yaml]
trees:
  Main:
    _ports: {pause: 0.5, tries: 2}
    Parallel:
      name: robots
      policy: success_on_all
      children:
        - PerRobot: {ID: Worker, pause: "{pause}"}
        - Retry:
            name: again
            num_failures: "{tries}"
            child:
              Sequence:
                name: check
                memory: false
                children:
                  - Compare: {name: some, value: "{objects}", op: ">=", expected: 1}
                  - SimTimeout: {name: limit, duration: 2, child: {WaitSim: {seconds: "{pause}"}}}
