# Two bus bars 36 cm long lying on the tray floor beside two stacks of leaf cells. Every plate bin of the shipped
# cells is 30 x 30 cm: a bar goes in only along the bin's diagonal. The generator's plates are at most 11 cm.
name: long_bars
origin: [0, 0, 0]
yaw_deg: 0
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.56, 0.42, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.56, 0.42, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Bus_1, class: plate, size: [0.36, 0.025, 0.005], xyz: [0.0, -0.13, 0.0125], mass: 0.1}
  - {name: Bus_2, class: plate, size: [0.36, 0.025, 0.005], xyz: [0.0, 0.13, 0.0125], mass: 0.1}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.14, 0.15, 0.0095], xyz: [-0.09, 0.0, 0.025], mass: 0.3}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.14, 0.15, 0.0095], xyz: [-0.09, 0.0, 0.015], mass: 0.3}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.14, 0.15, 0.0095], xyz: [0.09, 0.0, 0.025], mass: 0.3}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.14, 0.15, 0.0095], xyz: [0.09, 0.0, 0.015], mass: 0.3}
