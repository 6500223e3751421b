# A user's pack: two leaf cells lie on the module (not on the floor), a cable with two screws runs beside them
# on the module, a plate lies turned 45 degrees on a floor stack, and a floor stack is turned 90 degrees.
name: cells_on_module
origin: [0.0, 0.0, 0.0]
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.66, 0.46, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, color: [0.25, 0.55, 0.85, 1], covers: ['*']}
  - {name: Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0, color: [0.3, 0.3, 0.3, 1]}
  - {name: Top_Cell_1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.09, 0.0548], mass: 0.3, color: [0.55, 0.55, 0.6, 1], covers: [Module]}
  - {name: Top_Cell_2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.09, 0.0643], mass: 0.3, color: [0.55, 0.55, 0.6, 1], covers: [Top_Cell_1]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, -0.09, 0.064], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, -0.09, 0.064], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_1]}
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, -0.09, 0.054], mass: 0.05, color: [0.85, 0.25, 0.2, 1], covers: [Module]}
  - {name: Cell_A1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.22, 0.08, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_A2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.22, 0.08, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_A3, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.22, 0.08, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Plate_A, class: plate, size: [0.08, 0.05, 0.005], xyz: [-0.22, 0.08, 0.0425], yaw_deg: 45, mass: 0.05, color: [0.5, 0.35, 0.65, 1], covers: [Cell_A1]}
  - {name: Cell_B1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.23, -0.02, 0.0250], yaw_deg: 90, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_B2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.23, -0.02, 0.0150], yaw_deg: 90, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
