# Leaf-cell stacks turned 35-50 degrees in the tray (the generator jitters yaw by a few degrees only),
# plates turned on them, no module, no colours (each object takes its class's colour).
name: turned_cells
origin: [0.02, -0.01, 0]
yaw_deg: -4
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.62, 0.44, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.62, 0.44, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: A1, class: leaf_cell, size: [0.15, 0.11, 0.0095], xyz: [-0.17, -0.08, 0.035], yaw_deg: 40, mass: 0.3}
  - {name: A2, class: leaf_cell, size: [0.15, 0.11, 0.0095], xyz: [-0.17, -0.08, 0.025], yaw_deg: 40, mass: 0.3}
  - {name: A3, class: leaf_cell, size: [0.15, 0.11, 0.0095], xyz: [-0.17, -0.08, 0.015], yaw_deg: 40, mass: 0.3}
  - {name: B1, class: leaf_cell, size: [0.15, 0.11, 0.0095], xyz: [0.02, 0.09, 0.025], yaw_deg: -50, mass: 0.3}
  - {name: B2, class: leaf_cell, size: [0.15, 0.11, 0.0095], xyz: [0.02, 0.09, 0.015], yaw_deg: -50, mass: 0.3}
  - {name: C1, class: leaf_cell, size: [0.15, 0.11, 0.0095], xyz: [0.19, -0.07, 0.015], yaw_deg: 35, mass: 0.3}
  - {name: P1, class: plate, size: [0.07, 0.05, 0.005], xyz: [-0.17, -0.08, 0.0423], yaw_deg: 10, mass: 0.05, covers: [A1]}
  - {name: P2, class: plate, size: [0.08, 0.045, 0.005], xyz: [0.19, -0.07, 0.0223], yaw_deg: -30, mass: 0.05, covers: [C1]}
