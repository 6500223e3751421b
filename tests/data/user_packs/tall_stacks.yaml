# A user's pack: three stacks of ten leaf cells, the top ones 1 cm under the cover; a cable bridges two stacks
name: tall_stacks
origin: [0.0, 0.0, 0.0]
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.66, 0.46, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, color: [0.25, 0.55, 0.85, 1], covers: ['*']}
  - {name: Cell_1_1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.1050], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0950], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_3, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0850], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_4, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0750], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_5, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0650], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_6, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0550], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_7, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0450], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_8, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_9, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_1_10, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [-0.2, 0.08, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.1050], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0950], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_3, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0850], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_4, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0750], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_5, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0650], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_6, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0550], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_7, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0450], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_8, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_9, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_2_10, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.0, 0.08, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_1, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.1050], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_2, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0950], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_3, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0850], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_4, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0750], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_5, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0650], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_6, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0550], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_7, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0450], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_8, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_9, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Cell_3_10, class: leaf_cell, size: [0.16, 0.13, 0.0095], xyz: [0.2, -0.08, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
