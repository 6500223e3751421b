# expect: a pack file is missing the required key 'tray'
name: missing_keys
objects:
  # expect: objects[0] is missing the required key 'xyz'
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04]}
