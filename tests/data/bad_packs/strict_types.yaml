# A bool is not a size (true was 1.0 m), a colour is numbers, a wall is a number.
name: strict_types
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
# expect: tray.wall should be a number, got the text 'thin'
tray: {outer: [0.66, 0.46, 0.12], wall: thin, floor: 0.01}
objects:
  # expect: objects[0].size[2] should be a number, got a boolean (true)
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, true], xyz: [0.0, 0.0, 0.03], mass: 1.0}
  # expect: objects[1].color should be a list of 4 numbers 0-1 (RGBA), got the text 'red'
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, 0.054], covers: [Battery_Module], color: red}
  # expect: objects[2].shape 'cylindre' is not one of: box, cylinder (hint: did you mean 'cylinder'?)
  - {name: Screw_1, class: screw, shape: cylindre, size: [0.009, 0.012], xyz: [-0.07, 0.09, 0.064], holds: [Cable_1]}
  # expect: objects[3].class 'screws' is not one of
  - {name: Screw_2, class: screws, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, 0.09, 0.064], holds: [Cable_1]}
