# Objects below the floor, floating, overlapping and outside the tray.
name: placement
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  # expect: Battery_Module reaches below the tray floor
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.01], mass: 1.0}
  # expect: Cable_1 floats: its bottom (z = 0.1460 m) is 116 mm above
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, 0.15], covers: [Battery_Module]}
  # expect: Screw_1 is not inside the tray
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.40, 0.09, 0.016], holds: [Cable_1]}
  - {name: Screw_3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.2, 0.0, 0.016]}
  # expect: Screw_3 and Screw_2 overlap
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.205, 0.0, 0.016]}
