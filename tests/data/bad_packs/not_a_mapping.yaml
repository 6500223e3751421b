# A list where a pack file is a mapping.
# expect: a pack file should be a mapping, got a list of 2
- tray
- objects
