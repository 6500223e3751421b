# A bin for a robot the cell lacks, a negative bin size, a shared bin naming a robot the cell lacks, and one for an
# empty list of robots.
name: bin_fields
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
  # expect: bins[7].robot 'ur10_3' is not one of: ur10_1, ur10_2
  - {name: screw_bin_3, class: screw, robot: ur10_3, center: [0.36, -0.50], size: [0.24, 0.24, 0.10]}
  # expect: bins[8].size[0] should be > 0 m, got -0.24 m
  - {name: plate_bin_2, class: plate, robot: ur10_2, center: [1.05, -0.25], size: [-0.24, 0.24, 0.10]}
  # expect: bins[9].robot[1] 'ur10_4' is not one of: ur10_1, ur10_2
  - {name: plate_bin_3, class: plate, robot: [ur10_1, ur10_4], center: [-1.05, 0.25], size: [0.30, 0.30, 0.10]}
  # expect: bins[10].robot is an empty list
  - {name: cable_bin_2, class: cable, robot: [], center: [0.32, 0.52], size: [0.26, 0.26, 0.10]}
