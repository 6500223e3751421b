# A long narrow tray turned -8 deg: two rows of four stacks of two, plates on two of them, no module.
name: long_narrow
origin: [0, 0, 0]
yaw_deg: -8
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.68, 0.34, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.68, 0.34, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Leaf_1_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, -0.075, 0.025], mass: 0.3}
  - {name: Leaf_1_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, -0.075, 0.015], mass: 0.3}
  - {name: Leaf_2_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, 0.075, 0.025], mass: 0.3}
  - {name: Leaf_2_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, 0.075, 0.015], mass: 0.3}
  - {name: Leaf_3_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.08, -0.075, 0.025], mass: 0.3}
  - {name: Leaf_3_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.08, -0.075, 0.015], mass: 0.3}
  - {name: Leaf_4_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.08, 0.075, 0.025], mass: 0.3}
  - {name: Leaf_4_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.08, 0.075, 0.015], mass: 0.3}
  - {name: Leaf_5_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.08, -0.075, 0.025], mass: 0.3}
  - {name: Leaf_5_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.08, -0.075, 0.015], mass: 0.3}
  - {name: Leaf_6_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.08, 0.075, 0.025], mass: 0.3}
  - {name: Leaf_6_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.08, 0.075, 0.015], mass: 0.3}
  - {name: Leaf_7_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, -0.075, 0.025], mass: 0.3}
  - {name: Leaf_7_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, -0.075, 0.015], mass: 0.3}
  - {name: Leaf_8_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, 0.075, 0.025], mass: 0.3}
  - {name: Leaf_8_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, 0.075, 0.015], mass: 0.3}
  - {name: Plate_1, class: plate, size: [0.08, 0.05, 0.005], xyz: [-0.24, 0.075, 0.033], mass: 0.05, covers: [Leaf_2_1]}
  - {name: Plate_2, class: plate, size: [0.08, 0.05, 0.005], xyz: [0.08, -0.075, 0.033], mass: 0.05, covers: [Leaf_5_1]}
