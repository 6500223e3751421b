include: [lib/no_such_file.yaml]  # error: cannot read
trees:
  Main:
    WaitSim: {seconds: 1}
