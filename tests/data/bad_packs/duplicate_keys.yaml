# A key given twice was silently the second one; an object name given twice.
name: duplicate_keys
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  # expect: duplicate key 'xyz' (hint: first given at line 7)
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], xyz: [0.1, 0.0, 0.03]}
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, 0.054], covers: [Battery_Module]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.09, 0.064], holds: [Cable_1]}
  # expect: object name 'Screw_1' is given twice
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, 0.09, 0.064], holds: [Cable_1]}
