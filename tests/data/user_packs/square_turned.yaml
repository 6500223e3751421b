# A square pack turned 12 deg: two modules side by side, each with two cables of two screws, four corner stacks of three small cells.
name: square_turned
origin: [0, 0, 0]
yaw_deg: 12
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.42, 0.42, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.42, 0.42, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Module_1, class: battery_module, size: [0.11, 0.17, 0.04], xyz: [-0.07, 0, 0.03], mass: 1.0}
  - {name: Cable_1_1, class: cable, size: [0.09, 0.022, 0.008], xyz: [-0.07, -0.05, 0.054], mass: 0.05, covers: [Module_1]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.1, -0.05, 0.064], mass: 0.02, holds: [Cable_1_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.04, -0.05, 0.064], mass: 0.02, holds: [Cable_1_1]}
  - {name: Cable_1_2, class: cable, size: [0.09, 0.022, 0.008], xyz: [-0.07, 0.05, 0.054], mass: 0.05, covers: [Module_1]}
  - {name: Screw_3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.1, 0.05, 0.064], mass: 0.02, holds: [Cable_1_2]}
  - {name: Screw_4, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.04, 0.05, 0.064], mass: 0.02, holds: [Cable_1_2]}
  - {name: Module_2, class: battery_module, size: [0.11, 0.17, 0.04], xyz: [0.07, 0, 0.03], mass: 1.0}
  - {name: Cable_2_1, class: cable, size: [0.09, 0.022, 0.008], xyz: [0.07, -0.05, 0.054], mass: 0.05, covers: [Module_2]}
  - {name: Screw_5, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.04, -0.05, 0.064], mass: 0.02, holds: [Cable_2_1]}
  - {name: Screw_6, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1, -0.05, 0.064], mass: 0.02, holds: [Cable_2_1]}
  - {name: Cable_2_2, class: cable, size: [0.09, 0.022, 0.008], xyz: [0.07, 0.05, 0.054], mass: 0.05, covers: [Module_2]}
  - {name: Screw_7, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.04, 0.05, 0.064], mass: 0.02, holds: [Cable_2_2]}
  - {name: Screw_8, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1, 0.05, 0.064], mass: 0.02, holds: [Cable_2_2]}
  - {name: Leaf_1_1, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [-0.15, -0.15, 0.035], mass: 0.3}
  - {name: Leaf_1_2, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [-0.15, -0.15, 0.025], mass: 0.3}
  - {name: Leaf_1_3, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [-0.15, -0.15, 0.015], mass: 0.3}
  - {name: Leaf_2_1, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [-0.15, 0.15, 0.035], mass: 0.3}
  - {name: Leaf_2_2, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [-0.15, 0.15, 0.025], mass: 0.3}
  - {name: Leaf_2_3, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [-0.15, 0.15, 0.015], mass: 0.3}
  - {name: Leaf_3_1, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [0.15, -0.15, 0.035], mass: 0.3}
  - {name: Leaf_3_2, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [0.15, -0.15, 0.025], mass: 0.3}
  - {name: Leaf_3_3, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [0.15, -0.15, 0.015], mass: 0.3}
  - {name: Leaf_4_1, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [0.15, 0.15, 0.035], mass: 0.3}
  - {name: Leaf_4_2, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [0.15, 0.15, 0.025], mass: 0.3}
  - {name: Leaf_4_3, class: leaf_cell, size: [0.09, 0.09, 0.0095], xyz: [0.15, 0.15, 0.015], mass: 0.3}
