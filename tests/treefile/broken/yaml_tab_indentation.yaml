# Tabs are not YAML indentation.
trees:
  Main:
	WaitSim: {seconds: 1}  # error: YAML syntax error
