# Three UR10s evenly around the pack (west, north-east, south-east: 120 degrees apart), so each faces its own
# part of it: ur10_1 the two western leaf-cell stacks, ur10_2 and ur10_3 one eastern stack each.
# Each robot's bins lie in its own left-rear sector (where its home posture already points): ur10_1's layout
# turned with the robot, every bin axis-aligned, pushed apart until none overlap, within 1 m of its robot.
# A robot takes only objects it has a bin for: ur10_2 has the one cover bin (ur10_1 alone works the two western
# stacks, so the cover goes to one of the pair in the east), ur10_1 has leaf-cell and screw bins, ur10_2 and
# ur10_3 module, cable, plate, leaf-cell and screw bins.
# The cover bin lies east of ur10_2, not north: the cover (0.66 x 0.46 m) swung from the pack to the north passes
# over ur10_1's shoulder, so the straight move was blocked and the way round took 4.9 s instead of 1.9 s (with
# the 2 s the detour guard waits first). Turned towards ur10_3's side instead, it passes clear of both.
name: ur10_x3
table_size: [3.4, 3.4, 0.05]
robots:
  - name: ur10_1
    base_xyz: [-0.56, 0.0, 0.0]
    base_yaw_deg: 0
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [60, 120, 210]
  - name: ur10_2
    base_xyz: [0.32, 0.554, 0.0]
    base_yaw_deg: -120
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [220, 120, 50]
  - name: ur10_3
    base_xyz: [0.32, -0.554, 0.0]
    base_yaw_deg: 120
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [90, 180, 90]
bins:
  - {name: leaf_cell_bin_1, class: leaf_cell, robot: ur10_1, center: [-0.48, 0.62], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_1, class: screw, robot: ur10_1, center: [-0.95, 0.25], size: [0.24, 0.24, 0.10]}
  - {name: battery_top_bin_2, class: battery_top, robot: ur10_2, center: [1.35, 0.24], size: [0.70, 0.50, 0.10]}
  - {name: battery_module_bin_2, class: battery_module, robot: ur10_2, center: [1.26, 0.84], size: [0.46, 0.30, 0.10]}
  - {name: cable_bin_2, class: cable, robot: ur10_2, center: [0.85, 0.55], size: [0.26, 0.26, 0.10]}
  - {name: plate_bin_2, class: plate, robot: ur10_2, center: [0.45, 1.30], size: [0.30, 0.30, 0.10]}
  - {name: leaf_cell_bin_2, class: leaf_cell, robot: ur10_2, center: [0.80, 0.08], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_2, class: screw, robot: ur10_2, center: [0.73, 0.81], size: [0.24, 0.24, 0.10]}
  - {name: battery_module_bin_3, class: battery_module, robot: ur10_3, center: [0.09, -1.49], size: [0.46, 0.30, 0.10]}
  - {name: cable_bin_3, class: cable, robot: ur10_3, center: [-0.02, -1.13], size: [0.26, 0.26, 0.10]}
  - {name: plate_bin_3, class: plate, robot: ur10_3, center: [-0.38, -1.24], size: [0.30, 0.30, 0.10]}
  - {name: leaf_cell_bin_3, class: leaf_cell, robot: ur10_3, center: [-0.26, -0.75], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_3, class: screw, robot: ur10_3, center: [0.31, -1.02], size: [0.24, 0.24, 0.10]}
camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}
