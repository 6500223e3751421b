# A faults: block is checked like the rest of the cell: fault names, probabilities, robots the cell has.
name: bad_faults
robots:
  - {name: ur10_1, base_xyz: [-0.56, 0.0, 0.0], home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]}
  - {name: ur10_2, base_xyz: [0.56, 0.0, 0.0], base_yaw_deg: 180, home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]}
bins:
  - {name: top_bin_1, class: battery_top, robot: ur10_1, center: [-0.90, 0.85], size: [0.70, 0.50, 0.10]}
  - {name: cell_bin_1, class: leaf_cell, robot: ur10_1, center: [0.00, 0.45], size: [0.34, 0.34, 0.12]}
  - {name: module_bin_1, class: battery_module, robot: ur10_1, center: [-0.65, -0.55], size: [0.30, 0.46, 0.10]}
  - {name: cable_bin_1, class: cable, robot: ur10_1, center: [-0.32, -0.52], size: [0.26, 0.26, 0.10]}
  - {name: screw_bin_1, class: screw, robot: ur10_1, center: [-0.36, 0.50], size: [0.24, 0.24, 0.10]}
  - {name: cell_bin_2, class: leaf_cell, robot: ur10_2, center: [0.00, -0.45], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_2, class: screw, robot: ur10_2, center: [0.36, -0.50], size: [0.24, 0.24, 0.10]}
faults:
  # expect: grasp should be a probability in [0, 1], got 1.5
  grasp: 1.5
  # expect: unknown key 'detekt' in faults (hint: did you mean 'detect'?)
  detekt: 0.1
  # expect: robot_down names 'ur10_3', which is not a robot of this cell
  robot_down: ur10_3@30
