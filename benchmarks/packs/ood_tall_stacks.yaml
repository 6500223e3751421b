# Outside the generator: four stacks of seven cells, two with a plate on top.
name: ood_tall_stacks
origin: [0.0, 0.0, 0.0]
yaw_deg: 0.0
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray:
  outer: [0.62, 0.44, 0.12]
  wall: 0.01
  floor: 0.01
zones:
  pack:
    center: [0.0, 0.0, 0.35]
    size: [0.76, 0.6, 0.7]
objects:
  - {name: Battery_Top, class: battery_top, size: [0.62, 0.44, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, 0.1, 0.075], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, 0.1, 0.065], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_3, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, 0.1, 0.055], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_4, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, 0.1, 0.045], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_5, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, 0.1, 0.035], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_6, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, 0.1, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_7, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, 0.1, 0.015], yaw_deg: 0.0, mass: 0.3}
  - {name: Plate_1, class: plate, size: [0.07, 0.04, 0.005], xyz: [-0.14, 0.1, 0.0828], yaw_deg: 20.0, mass: 0.05, covers: [Leaf_Cell_1_1]}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, 0.1, 0.075], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, 0.1, 0.065], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_3, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, 0.1, 0.055], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_4, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, 0.1, 0.045], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_5, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, 0.1, 0.035], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_6, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, 0.1, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_2_7, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, 0.1, 0.015], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_3_1, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, -0.1, 0.075], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_3_2, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, -0.1, 0.065], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_3_3, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, -0.1, 0.055], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_3_4, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, -0.1, 0.045], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_3_5, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, -0.1, 0.035], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_3_6, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, -0.1, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_3_7, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [-0.14, -0.1, 0.015], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_4_1, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, -0.1, 0.075], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_4_2, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, -0.1, 0.065], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_4_3, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, -0.1, 0.055], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_4_4, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, -0.1, 0.045], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_4_5, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, -0.1, 0.035], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_4_6, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, -0.1, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_4_7, class: leaf_cell, size: [0.13, 0.14, 0.0095], xyz: [0.14, -0.1, 0.015], yaw_deg: 0.0, mass: 0.3}
  - {name: Plate_4, class: plate, size: [0.07, 0.04, 0.005], xyz: [0.14, -0.1, 0.0828], yaw_deg: 20.0, mass: 0.05, covers: [Leaf_Cell_4_1]}
