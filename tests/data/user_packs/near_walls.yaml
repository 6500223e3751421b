# Objects close to the tray walls, a module turned 90 degrees with cables along x, long thin cells. L6, 7 cm wide,
# lies 5 mm from a wall: over its centre no IK solution leaves the wrist clear of the wall; the pick goes off centre
# (planning.pick.pregrasp_points).
name: near_walls
origin: [0.0, 0.0, 0]
yaw_deg: -3
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.48, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Top, class: battery_top, size: [0.66, 0.48, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: M, class: battery_module, size: [0.30, 0.16, 0.04], xyz: [0.10, 0.13, 0.03], mass: 2.0}
  - {name: C1, class: cable, size: [0.03, 0.13, 0.008], xyz: [0.02, 0.13, 0.054], mass: 0.1, covers: [M]}
  - {name: C2, class: cable, size: [0.03, 0.13, 0.008], xyz: [0.18, 0.13, 0.054], mass: 0.1, covers: [M]}
  - {name: S1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.02, 0.09, 0.064], mass: 0.01, holds: [C1]}
  - {name: S2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.02, 0.17, 0.064], mass: 0.01, holds: [C1]}
  - {name: S3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.18, 0.17, 0.064], mass: 0.01, holds: [C2]}
  - {name: L1, class: leaf_cell, size: [0.26, 0.07, 0.0095], xyz: [-0.17, -0.18, 0.025], mass: 0.2}
  - {name: L2, class: leaf_cell, size: [0.26, 0.07, 0.0095], xyz: [-0.17, -0.18, 0.015], mass: 0.2}
  - {name: L3, class: leaf_cell, size: [0.26, 0.07, 0.0095], xyz: [0.14, -0.18, 0.035], mass: 0.2}
  - {name: L4, class: leaf_cell, size: [0.26, 0.07, 0.0095], xyz: [0.14, -0.18, 0.025], mass: 0.2}
  - {name: L5, class: leaf_cell, size: [0.26, 0.07, 0.0095], xyz: [0.14, -0.18, 0.015], mass: 0.2}
  - {name: L6, class: leaf_cell, size: [0.07, 0.26, 0.0095], xyz: [-0.28, 0.08, 0.015], mass: 0.2}
  - {name: P1, class: plate, size: [0.06, 0.06, 0.005], xyz: [-0.17, -0.18, 0.0323], mass: 0.05, covers: [L1]}
  - {name: L7, class: leaf_cell, size: [0.12, 0.12, 0.0095], xyz: [-0.125, 0.05, 0.025], mass: 0.2}
  - {name: L8, class: leaf_cell, size: [0.12, 0.12, 0.0095], xyz: [-0.125, 0.05, 0.015], mass: 0.2}
