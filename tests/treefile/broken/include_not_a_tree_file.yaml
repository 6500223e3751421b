include: [lib/notes.txt]  # error: is not a tree file (hint: use a .yaml, .yml or .xml file)
trees:
  Main:
    WaitSim: {seconds: 1}
