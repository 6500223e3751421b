# Negative, zero, NaN and infinite sizes and positions were accepted.
name: sizes_and_positions
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
# expect: tray.outer[2] should be > 0 m, got -0.12 m
tray: {outer: [0.66, 0.46, -0.12], wall: 0.01, floor: 0.01}
# expect: origin[0] should be a finite number, got nan
origin: [.nan, 0.0, 0.0]
objects:
  # expect: objects[0].size[0] should be > 0 m and <= 5 m, got -0.2 m
  # expect: objects[0].size[1] should be > 0 m and <= 5 m, got 0 m
  - {name: Battery_Module, class: battery_module, size: [-0.20, 0, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0}
  # expect: objects[1].xyz[2] should be a finite number, got inf
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, .inf], covers: [Battery_Module]}
  # expect: objects[2].mass should be > 0 kg and <= 100 kg, got 0 kg
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.09, 0.064], holds: [Cable_1], mass: 0}
  # expect: objects[3].size should be a list of 2 sizes (radius, height, m), got a list of 3
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012, 0.01], xyz: [0.07, 0.09, 0.064], holds: [Cable_1]}
