trees:
  Main:
    Retry:
      num_failure: 3  # error: 'Retry' has no argument 'num_failure' (hint: did you mean 'num_failures'?)
      child: {WaitSim: {seconds: 1}}
# error-at: 3: 'Retry' needs the argument 'num_failures'
