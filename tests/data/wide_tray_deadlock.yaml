# The pack that stopped the two-robot cell dead before the wait-for graph (issue 13): a 0.70 x 0.48 m tray
# and cover, six screws over three cables on one module, six stacks of two 0.14 x 0.13 m leaf cells.
name: wide_tray_deadlock
origin: [0.0, 0.0, 0.0]
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.70, 0.48, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.70, 0.48, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0}
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, -0.12, 0.054], mass: 0.05, covers: [Battery_Module]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, -0.12, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, -0.12, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Cable_2, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.0, 0.054], mass: 0.05, covers: [Battery_Module]}
  - {name: Screw_3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.0, 0.064], mass: 0.02, holds: [Cable_2]}
  - {name: Screw_4, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, 0.0, 0.064], mass: 0.02, holds: [Cable_2]}
  - {name: Cable_3, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.12, 0.054], mass: 0.05, covers: [Battery_Module]}
  - {name: Screw_5, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.12, 0.064], mass: 0.02, holds: [Cable_3]}
  - {name: Screw_6, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, 0.12, 0.064], mass: 0.02, holds: [Cable_3]}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, -0.15, 0.025], mass: 0.3}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, -0.15, 0.015], mass: 0.3}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, 0.0, 0.025], mass: 0.3}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, 0.0, 0.015], mass: 0.3}
  - {name: Leaf_Cell_3_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, 0.15, 0.025], mass: 0.3}
  - {name: Leaf_Cell_3_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [-0.24, 0.15, 0.015], mass: 0.3}
  - {name: Leaf_Cell_4_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, -0.15, 0.025], mass: 0.3}
  - {name: Leaf_Cell_4_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, -0.15, 0.015], mass: 0.3}
  - {name: Leaf_Cell_5_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, 0.0, 0.025], mass: 0.3}
  - {name: Leaf_Cell_5_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, 0.0, 0.015], mass: 0.3}
  - {name: Leaf_Cell_6_1, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, 0.15, 0.025], mass: 0.3}
  - {name: Leaf_Cell_6_2, class: leaf_cell, size: [0.14, 0.13, 0.0095], xyz: [0.24, 0.15, 0.015], mass: 0.3}
