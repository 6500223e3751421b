# Pouch cells standing upright in two rows of eight (35 mm faces, narrower than the cup), a bus-bar plate on
# each row held by two screws; a tall tray. The generator lays cells flat in stacks.
name: upright_rows
origin: [0, 0, 0]
yaw_deg: 0
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.50, 0.40, 0.14], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.50, 0.40, 0.01], xyz: [0, 0, 0.145], mass: 1.5, covers: ['*']}
  - {name: C1_1, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.1400, -0.085, 0.06], mass: 0.4}
  - {name: C1_2, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.1000, -0.085, 0.06], mass: 0.4}
  - {name: C1_3, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.0600, -0.085, 0.06], mass: 0.4}
  - {name: C1_4, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.0200, -0.085, 0.06], mass: 0.4}
  - {name: C1_5, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.0200, -0.085, 0.06], mass: 0.4}
  - {name: C1_6, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.0600, -0.085, 0.06], mass: 0.4}
  - {name: C1_7, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.1000, -0.085, 0.06], mass: 0.4}
  - {name: C1_8, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.1400, -0.085, 0.06], mass: 0.4}
  - {name: Bus_1, class: plate, size: [0.32, 0.05, 0.004], xyz: [0, -0.085, 0.112], mass: 0.05, covers: [C1_1, C1_2, C1_3, C1_4, C1_5, C1_6, C1_7, C1_8]}
  - {name: Screw_1_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.13, -0.085, 0.120], mass: 0.02, holds: [Bus_1]}
  - {name: Screw_1_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.13, -0.085, 0.120], mass: 0.02, holds: [Bus_1]}
  - {name: C2_1, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.1400, 0.085, 0.06], mass: 0.4}
  - {name: C2_2, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.1000, 0.085, 0.06], mass: 0.4}
  - {name: C2_3, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.0600, 0.085, 0.06], mass: 0.4}
  - {name: C2_4, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [-0.0200, 0.085, 0.06], mass: 0.4}
  - {name: C2_5, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.0200, 0.085, 0.06], mass: 0.4}
  - {name: C2_6, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.0600, 0.085, 0.06], mass: 0.4}
  - {name: C2_7, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.1000, 0.085, 0.06], mass: 0.4}
  - {name: C2_8, class: leaf_cell, size: [0.035, 0.15, 0.10], xyz: [0.1400, 0.085, 0.06], mass: 0.4}
  - {name: Bus_2, class: plate, size: [0.32, 0.05, 0.004], xyz: [0, 0.085, 0.112], mass: 0.05, covers: [C2_1, C2_2, C2_3, C2_4, C2_5, C2_6, C2_7, C2_8]}
  - {name: Screw_2_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.13, 0.085, 0.120], mass: 0.02, holds: [Bus_2]}
  - {name: Screw_2_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.13, 0.085, 0.120], mass: 0.02, holds: [Bus_2]}
