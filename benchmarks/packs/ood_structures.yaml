# Outside the generator: screws holding a plate on a module, a cable across two modules, a plate on
# the tray floor.
name: ood_structures
origin: [0.0, 0.0, 0.0]
yaw_deg: 0.0
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray:
  outer: [0.62, 0.4, 0.12]
  wall: 0.01
  floor: 0.01
zones:
  pack:
    center: [0.0, 0.0, 0.35]
    size: [0.76, 0.56, 0.7]
objects:
  - {name: Battery_Top, class: battery_top, size: [0.62, 0.4, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Battery_Module_1, class: battery_module, size: [0.16, 0.24, 0.04], xyz: [-0.15, 0.0, 0.03], yaw_deg: 0.0, mass: 1.0}
  - {name: Battery_Module_2, class: battery_module, size: [0.16, 0.24, 0.04], xyz: [0.05, 0.0, 0.03], yaw_deg: 0.0, mass: 1.0}
  - {name: Plate_1, class: plate, size: [0.1, 0.08, 0.005], xyz: [-0.15, 0.06, 0.0525], mass: 0.05, covers: [Battery_Module_1]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.185, 0.06, 0.061], mass: 0.02, holds: [Plate_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.115, 0.06, 0.061], mass: 0.02, holds: [Plate_1]}
  - {name: Cable_1, class: cable, size: [0.26, 0.03, 0.008], xyz: [-0.05, -0.06, 0.054], mass: 0.05, covers: [Battery_Module_1, Battery_Module_2]}
  - {name: Screw_3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.15, -0.06, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Screw_4, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.05, -0.06, 0.064], mass: 0.02, holds: [Cable_1]}
  - {name: Plate_2, class: plate, size: [0.08, 0.06, 0.005], xyz: [0.22, 0.1, 0.0125], yaw_deg: 30.0, mass: 0.05}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.11, 0.12, 0.0095], xyz: [0.22, -0.07, 0.025], yaw_deg: 0.0, mass: 0.3}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.11, 0.12, 0.0095], xyz: [0.22, -0.07, 0.015], yaw_deg: 0.0, mass: 0.3}
