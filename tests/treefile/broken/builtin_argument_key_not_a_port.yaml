trees:
  Main:
    Retry: {num_failures: "{tries}", child: {WaitSim: {seconds: 1}}}  # error: argument 'num_failures' of 'Retry' is the key '{tries}', which is not a port of tree 'Main'
