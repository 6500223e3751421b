# A holds cycle: the screw holds the cable, and the cable covers the screw. The run idled to the time limit.
name: cycle
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0}
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, 0.054], covers: [Battery_Module, Screw_1]}
  # expect: covers/holds form a cycle
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.09, 0.064], holds: [Cable_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, 0.09, 0.064], holds: [Cable_1]}
