# Outside the generator: a 0.46 x 0.33 m tray with one module under three cables and six screws.
name: ood_small_tray
origin: [0.0, 0.0, 0.0]
yaw_deg: 0.0
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray:
  outer: [0.46, 0.33, 0.12]
  wall: 0.01
  floor: 0.01
zones:
  pack:
    center: [0.0, 0.0, 0.35]
    size: [0.6, 0.49, 0.7]
objects:
  - {name: Battery_Top, class: battery_top, size: [0.46, 0.33, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Battery_Module_1, class: battery_module, size: [0.16, 0.22, 0.04], xyz: [-0.09, 0.0, 0.03], yaw_deg: 0.0, mass: 1.0}
  - {name: Cable_1, class: cable, size: [0.13, 0.03, 0.008], xyz: [-0.09, -0.07, 0.054], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_1]}
  - {name: Screw_1_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.13, -0.07, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Screw_1_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.05, -0.07, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Cable_2, class: cable, size: [0.13, 0.03, 0.008], xyz: [-0.09, 0.0, 0.054], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_1]}
  - {name: Screw_2_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.13, 0.0, 0.064], mass: 0.02, holds: [Cable_2]}
  - {name: Screw_2_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.05, 0.0, 0.064], mass: 0.02, holds: [Cable_2]}
  - {name: Cable_3, class: cable, size: [0.13, 0.03, 0.008], xyz: [-0.09, 0.07, 0.054], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_1]}
  - {name: Screw_3_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.13, 0.07, 0.064], mass: 0.02, holds: [Cable_3]}
  - {name: Screw_3_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.05, 0.07, 0.064], mass: 0.02, holds: [Cable_3]}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.11, 0.12, 0.0095], xyz: [0.13, 0.075, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.11, 0.12, 0.0095], xyz: [0.13, 0.075, 0.015], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.11, 0.12, 0.0095], xyz: [0.13, -0.075, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.11, 0.12, 0.0095], xyz: [0.13, -0.075, 0.015], yaw_deg: 0.0, mass: 0.3}
