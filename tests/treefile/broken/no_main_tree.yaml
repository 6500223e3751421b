# error: no main tree: this file defines 2 trees (A, B)
trees:
  A:
    WaitSim: {seconds: 1}
  B:
    WaitSim: {seconds: 2}
