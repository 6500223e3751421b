include: [lib/cycle_b.yaml]
trees:
  Main:
    WaitSim: {seconds: 1}
# error-at: lib/cycle_b.yaml:1: include cycle: include_cycle.yaml -> lib/cycle_b.yaml -> include_cycle.yaml
