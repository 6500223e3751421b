# Outside the generator: three modules, and cells smaller than any it makes (0.12 x 0.10 m).
name: ood_three_modules
origin: [0.0, 0.0, 0.0]
yaw_deg: 0.0
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray:
  outer: [0.7, 0.5, 0.12]
  wall: 0.01
  floor: 0.01
zones:
  pack:
    center: [0.0, 0.0, 0.35]
    size: [0.84, 0.66, 0.7]
objects:
  - {name: Battery_Top, class: battery_top, size: [0.7, 0.5, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Battery_Module_1, class: battery_module, size: [0.14, 0.2, 0.035], xyz: [-0.22, -0.04, 0.0275], yaw_deg: 0.0, mass: 1.0}
  - {name: Cable_1, class: cable, size: [0.1, 0.03, 0.008], xyz: [-0.22, -0.04, 0.049], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_1]}
  - {name: Screw_1_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.25, -0.04, 0.059], mass: 0.02, holds: [Cable_1]}
  - {name: Screw_1_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.19, -0.04, 0.059], mass: 0.02, holds: [Cable_1]}
  - {name: Battery_Module_2, class: battery_module, size: [0.14, 0.2, 0.035], xyz: [0.0, -0.04, 0.0275], yaw_deg: 0.0, mass: 1.0}
  - {name: Cable_2, class: cable, size: [0.1, 0.03, 0.008], xyz: [0.0, -0.04, 0.049], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_2]}
  - {name: Screw_2_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.03, -0.04, 0.059], mass: 0.02, holds: [Cable_2]}
  - {name: Screw_2_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.03, -0.04, 0.059], mass: 0.02, holds: [Cable_2]}
  - {name: Battery_Module_3, class: battery_module, size: [0.14, 0.2, 0.035], xyz: [0.22, -0.04, 0.0275], yaw_deg: 0.0, mass: 1.0}
  - {name: Cable_3, class: cable, size: [0.1, 0.03, 0.008], xyz: [0.22, -0.04, 0.049], yaw_deg: 0.0, mass: 0.05, covers: [Battery_Module_3]}
  - {name: Screw_3_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.19, -0.04, 0.059], mass: 0.02, holds: [Cable_3]}
  - {name: Screw_3_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.25, -0.04, 0.059], mass: 0.02, holds: [Cable_3]}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.12, 0.1, 0.0095], xyz: [-0.2, 0.175, 0.015], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.12, 0.1, 0.0095], xyz: [0.2, 0.175, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.12, 0.1, 0.0095], xyz: [0.2, 0.175, 0.015], yaw_deg: 0.0, mass: 0.3}
