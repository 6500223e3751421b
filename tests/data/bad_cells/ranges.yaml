# Values that are numbers but cannot be meant: each one ran (or crashed) without a word.
name: ranges
robots:
  - {name: ur10_1, base_xyz: [-0.56, 0.0, 0.0], base_yaw_deg: 0, home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]}
  - {name: ur10_2, base_xyz: [0.56, 0.0, 0.0], base_yaw_deg: 180, home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]}
bins:
  - {name: top_bin_1, class: battery_top, robot: ur10_1, center: [-0.90, 0.85], size: [0.70, 0.50, 0.10]}
  - {name: cell_bin_1, class: leaf_cell, robot: ur10_1, center: [0.00, 0.45], size: [0.34, 0.34, 0.12]}
  - {name: module_bin_1, class: battery_module, robot: ur10_1, center: [-0.65, -0.55], size: [0.30, 0.46, 0.10]}
  - {name: cable_bin_1, class: cable, robot: ur10_1, center: [-0.32, -0.52], size: [0.26, 0.26, 0.10]}
  - {name: screw_bin_1, class: screw, robot: ur10_1, center: [-0.36, 0.50], size: [0.24, 0.24, 0.10]}
  - {name: cell_bin_2, class: leaf_cell, robot: ur10_2, center: [0.00, -0.45], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_2, class: screw, robot: ur10_2, center: [0.36, -0.50], size: [0.24, 0.24, 0.10]}
# expect: safety_distance_m should be > 0 m and <= 2 m, got -0.03 m
safety_distance_m: -0.03
# expect: tick_hz should be > 0 Hz and <= 10000 Hz, got 0 Hz
tick_hz: 0
# expect: physics_hz should be a finite number, got nan
physics_hz: .nan
# expect: velocity_scaling should be > 0 and <= 1, got 2.0
velocity_scaling: 2.0
# expect: acceleration_scaling should be > 0 and <= 1, got 0
acceleration_scaling: 0
# expect: lift_height_m should be a finite number, got inf
lift_height_m: .inf
# expect: table_size[2] should be > 0 m, got 0 m
table_size: [2.8, 2.4, 0]
camera:
  # expect: camera.width should be > 0 px and <= 4096 px, got -320 px
  width: -320
  # expect: camera.fov_v_deg should be > 0 deg and < 180 deg, got 200 deg
  fov_v_deg: 200
  near: 0.05
  # expect: camera.near (0.05 m) should be less than camera.far (0.01 m)
  far: 0.01
