# A 5 cm wide cell 1 mm from a tray wall: the cup (44 mm) fits on it only over its centre, and there the wrist
# meets the wall, so no robot can pick it. The run must say so: the object is "given up", not "tree ended".
name: cell_against_wall
origin: [0.0, 0.0, 0]
classes: [battery_top, leaf_cell]
tray: {outer: [0.60, 0.44, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Top, class: battery_top, size: [0.60, 0.44, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: Free, class: leaf_cell, size: [0.12, 0.12, 0.0095], xyz: [0.05, 0.0, 0.015], mass: 0.2}
  - {name: Stuck, class: leaf_cell, size: [0.05, 0.20, 0.0095], xyz: [-0.264, 0.0, 0.015], mass: 0.2}
