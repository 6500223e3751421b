# A child indented less than its siblings: YAML cannot parse the file.
trees:
  Main:
    Sequence:
      children:
        - WaitSim: {seconds: 1}
       - WaitSim: {seconds: 2}  # error: YAML syntax error
