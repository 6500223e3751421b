# A bracket that holds the module down lies on the floor tight against the module's side: the 44 mm suction cup
# cannot come down on the bracket's centre without hitting the module, and the module cannot go first. The
# planner found no collision-free pick and the run stalled.
name: cup_room
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0}
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, 0.054], covers: [Battery_Module]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.09, 0.064], holds: [Cable_1]}
  # expect: the suction cup has no room to take Plate_1: Battery_Module stands higher within 26 mm
  - {name: Plate_1, class: plate, size: [0.04, 0.06, 0.005], xyz: [0.122, 0.0, 0.0125], holds: [Battery_Module]}
