# An object the cell has no bin for (and of a class learned perception cannot tell), and a pack lifted out of every
# robot's reach: the run ended SUCCESS at 3/4 or idled to the time limit without a word.
name: reach_and_bins
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell, fuse]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
origin: [0.0, 0.0, 1.2]
objects:
  # expect: in ur10_x2 no robot reaches Battery_Module: its top is 1.25 m from the nearest shoulder (ur10_1), over 85%
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0}
  # expect: in ur10_x2 no robot has a bin for class 'fuse' (1 object: Fuse_1)
  # expect: learned perception knows no class 'fuse' (1 object: Fuse_1)
  - {name: Fuse_1, class: fuse, size: [0.04, 0.02, 0.02], xyz: [0.2, 0.1, 0.02]}
