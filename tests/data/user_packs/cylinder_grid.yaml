# Cylindrical cells standing upright in a grid (2170-like: 21 mm across, 65 mm tall), under a cover, with
# a busbar plate on four of them held by two screws: a pack the generator does not make (it draws flat cells).
# Learned perception was never trained on cylinders (9 of 28 found): tests run it with the oracle.
name: cylinder_grid
origin: [0.0, 0.0, 0]
classes: [battery_top, screw, plate, leaf_cell]
tray: {outer: [0.50, 0.36, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.50, 0.36, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Cell_1_1, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.15, -0.09, 0.0425], mass: 0.07}
  - {name: Cell_1_2, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.15, -0.03, 0.0425], mass: 0.07}
  - {name: Cell_1_3, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.15, 0.03, 0.0425], mass: 0.07}
  - {name: Cell_1_4, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.15, 0.09, 0.0425], mass: 0.07}
  - {name: Cell_2_1, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.09, -0.09, 0.0425], mass: 0.07}
  - {name: Cell_2_2, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.09, -0.03, 0.0425], mass: 0.07}
  - {name: Cell_2_3, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.09, 0.03, 0.0425], mass: 0.07}
  - {name: Cell_2_4, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.09, 0.09, 0.0425], mass: 0.07}
  - {name: Cell_3_1, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.03, -0.09, 0.0425], mass: 0.07}
  - {name: Cell_3_2, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.03, -0.03, 0.0425], mass: 0.07}
  - {name: Cell_3_3, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.03, 0.03, 0.0425], mass: 0.07}
  - {name: Cell_3_4, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [-0.03, 0.09, 0.0425], mass: 0.07}
  - {name: Cell_4_1, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.03, -0.09, 0.0425], mass: 0.07}
  - {name: Cell_4_2, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.03, -0.03, 0.0425], mass: 0.07}
  - {name: Cell_4_3, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.03, 0.03, 0.0425], mass: 0.07}
  - {name: Cell_4_4, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.03, 0.09, 0.0425], mass: 0.07}
  - {name: Cell_5_1, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.09, -0.09, 0.0425], mass: 0.07}
  - {name: Cell_5_2, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.09, -0.03, 0.0425], mass: 0.07}
  - {name: Cell_5_3, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.09, 0.03, 0.0425], mass: 0.07}
  - {name: Cell_5_4, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.09, 0.09, 0.0425], mass: 0.07}
  - {name: Cell_6_1, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.15, -0.09, 0.0425], mass: 0.07}
  - {name: Cell_6_2, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.15, -0.03, 0.0425], mass: 0.07}
  - {name: Cell_6_3, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.15, 0.03, 0.0425], mass: 0.07}
  - {name: Cell_6_4, class: leaf_cell, shape: cylinder, size: [0.0105, 0.065], xyz: [0.15, 0.09, 0.0425], mass: 0.07}
  - {name: Busbar, class: plate, size: [0.10, 0.10, 0.003], xyz: [-0.12, 0.06, 0.0765], mass: 0.05, covers: [Cell_1_3, Cell_1_4, Cell_2_3, Cell_2_4]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.006, 0.008], xyz: [-0.15, 0.03, 0.082], mass: 0.01, holds: [Busbar]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.006, 0.008], xyz: [-0.09, 0.09, 0.082], mass: 0.01, holds: [Busbar]}
