# Outside the generator: a 0.50 x 0.34 m pack turned 25 degrees and 8 cm off the cell's centre.
name: ood_rotated_25
origin: [0.08, 0.0, 0.0]
yaw_deg: 25.0
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray:
  outer: [0.5, 0.34, 0.12]
  wall: 0.01
  floor: 0.01
zones:
  pack:
    center: [0.0, 0.0, 0.35]
    size: [0.64, 0.5, 0.7]
objects:
  - {name: Battery_Top, class: battery_top, size: [0.5, 0.34, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Battery_Module_1, class: battery_module, size: [0.16, 0.24, 0.04], xyz: [-0.12, 0.0, 0.03], yaw_deg: 0.0, mass: 1.0}
  - {name: Cable_1, class: cable, size: [0.13, 0.03, 0.008], xyz: [-0.12, 0.06, 0.054], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_1]}
  - {name: Screw_1_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.165, 0.06, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Screw_1_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.075, 0.06, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Cable_2, class: cable, size: [0.13, 0.03, 0.008], xyz: [-0.12, -0.06, 0.054], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_1]}
  - {name: Screw_2_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.165, -0.06, 0.064], mass: 0.02, holds: [Cable_2]}
  - {name: Screw_2_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.075, -0.06, 0.064], mass: 0.02, holds: [Cable_2]}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.125, 0.08, 0.035], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.125, 0.08, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_3, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.125, 0.08, 0.015], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.125, -0.08, 0.035], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.125, -0.08, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_3, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.125, -0.08, 0.015], yaw_deg: 0.0, mass: 0.3}
