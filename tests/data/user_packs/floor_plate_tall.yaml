# A tall stack (seven cells; the generator makes at most five), small cells, a plate lying on the tray floor
# beside the stacks (the generator puts plates on cells), a module with one cable and one screw in a corner.
name: floor_plate_tall
origin: [0, 0, 0]
yaw_deg: 4
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.6, 0.44, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Top, class: battery_top, size: [0.6, 0.44, 0.01], xyz: [0, 0, 0.125], mass: 1.5, covers: ['*']}
  - {name: T1, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.18, 0.08, 0.075], mass: 0.3}
  - {name: T2, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.18, 0.08, 0.065], mass: 0.3}
  - {name: T3, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.18, 0.08, 0.055], mass: 0.3}
  - {name: T4, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.18, 0.08, 0.045], mass: 0.3}
  - {name: T5, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.18, 0.08, 0.035], mass: 0.3}
  - {name: T6, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.18, 0.08, 0.025], mass: 0.3}
  - {name: T7, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.18, 0.08, 0.015], mass: 0.3}
  - {name: S1, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.05, 0.08, 0.025], mass: 0.3}
  - {name: S2, class: leaf_cell, size: [0.1, 0.13, 0.0095], xyz: [-0.05, 0.08, 0.015], mass: 0.3}
  - {name: FloorPlate, class: plate, size: [0.09, 0.05, 0.005], xyz: [-0.1, -0.1, 0.0125], yaw_deg: 20, mass: 0.05}
  - {name: Module, class: battery_module, size: [0.16, 0.14, 0.04], xyz: [0.17, -0.06, 0.03], mass: 1.0}
  - {name: Cable, class: cable, size: [0.13, 0.025, 0.008], xyz: [0.17, -0.06, 0.054], yaw_deg: 15, mass: 0.05, covers: [Module]}
  - {name: Screw, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.22, -0.047, 0.064], mass: 0.02, holds: [Cable]}
