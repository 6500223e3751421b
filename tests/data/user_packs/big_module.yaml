name: big_module
origin: [0, 0, 0]
yaw_deg: 5
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.44, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.66, 0.44, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Module, class: battery_module, size: [0.3, 0.38, 0.05], xyz: [0, 0, 0.035], mass: 1.2}
  - {name: Cable_1, class: cable, size: [0.22, 0.03, 0.008], xyz: [0, -0.15, 0.064], mass: 0.05, covers: [Module]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.08, -0.15, 0.074], mass: 0.02, holds: [Cable_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.08, -0.15, 0.074], mass: 0.02, holds: [Cable_1]}
  - {name: Cable_2, class: cable, size: [0.22, 0.03, 0.008], xyz: [0, -0.105, 0.064], mass: 0.05, covers: [Module]}
  - {name: Screw_3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.08, -0.105, 0.074], mass: 0.02, holds: [Cable_2]}
  - {name: Screw_4, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.08, -0.105, 0.074], mass: 0.02, holds: [Cable_2]}
  - {name: Cable_3, class: cable, size: [0.22, 0.03, 0.008], xyz: [0, -0.06, 0.064], mass: 0.05, covers: [Module]}
  - {name: Screw_5, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.08, -0.06, 0.074], mass: 0.02, holds: [Cable_3]}
  - {name: Screw_6, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.08, -0.06, 0.074], mass: 0.02, holds: [Cable_3]}
  - {name: Cable_4, class: cable, size: [0.22, 0.03, 0.008], xyz: [0, -0.015, 0.064], mass: 0.05, covers: [Module]}
  - {name: Screw_7, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.08, -0.015, 0.074], mass: 0.02, holds: [Cable_4]}
  - {name: Screw_8, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.08, -0.015, 0.074], mass: 0.02, holds: [Cable_4]}
  - {name: Cable_5, class: cable, size: [0.22, 0.03, 0.008], xyz: [0, 0.03, 0.064], mass: 0.05, covers: [Module]}
  - {name: Screw_9, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.08, 0.03, 0.074], mass: 0.02, holds: [Cable_5]}
  - {name: Screw_10, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.08, 0.03, 0.074], mass: 0.02, holds: [Cable_5]}
  - {name: Cable_6, class: cable, size: [0.22, 0.03, 0.008], xyz: [0, 0.075, 0.064], mass: 0.05, covers: [Module]}
  - {name: Screw_11, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.08, 0.075, 0.074], mass: 0.02, holds: [Cable_6]}
  - {name: Screw_12, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.08, 0.075, 0.074], mass: 0.02, holds: [Cable_6]}
  - {name: Cable_7, class: cable, size: [0.22, 0.03, 0.008], xyz: [0, 0.12, 0.064], mass: 0.05, covers: [Module]}
  - {name: Screw_13, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.08, 0.12, 0.074], mass: 0.02, holds: [Cable_7]}
  - {name: Screw_14, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.08, 0.12, 0.074], mass: 0.02, holds: [Cable_7]}
  - {name: Leaf_1_1, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [-0.24, 0, 0.055], mass: 0.3}
  - {name: Leaf_1_2, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [-0.24, 0, 0.045], mass: 0.3}
  - {name: Leaf_1_3, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [-0.24, 0, 0.035], mass: 0.3}
  - {name: Leaf_1_4, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [-0.24, 0, 0.025], mass: 0.3}
  - {name: Leaf_1_5, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [-0.24, 0, 0.015], mass: 0.3}
  - {name: Leaf_2_1, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [0.24, 0, 0.055], mass: 0.3}
  - {name: Leaf_2_2, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [0.24, 0, 0.045], mass: 0.3}
  - {name: Leaf_2_3, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [0.24, 0, 0.035], mass: 0.3}
  - {name: Leaf_2_4, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [0.24, 0, 0.025], mass: 0.3}
  - {name: Leaf_2_5, class: leaf_cell, size: [0.12, 0.16, 0.0095], xyz: [0.24, 0, 0.015], mass: 0.3}
