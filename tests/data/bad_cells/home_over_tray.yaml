# An arm whose home pose reaches over the pack: it would hit the cover the moment the run starts.
name: home_over_tray
robots:
  # expect: home_over_tray's ur10_1 at home comes within 2 cm of the tray or the cover
  - {name: ur10_1, base_xyz: [-0.56, 0.0, 0.0], base_yaw_deg: 0, home_q: [1.57, -0.2, 0.3, -1.0, -1.57, 0.0]}
  - {name: ur10_2, base_xyz: [0.56, 0.0, 0.0], base_yaw_deg: 180, home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]}
bins:
  - {name: top_bin_1, class: battery_top, robot: ur10_1, center: [-0.90, 0.85], size: [0.70, 0.50, 0.10]}
  - {name: cell_bin_1, class: leaf_cell, robot: ur10_1, center: [0.00, 0.45], size: [0.34, 0.34, 0.12]}
  - {name: module_bin_1, class: battery_module, robot: ur10_1, center: [-0.65, -0.55], size: [0.30, 0.46, 0.10]}
  - {name: cable_bin_1, class: cable, robot: ur10_1, center: [-0.32, -0.52], size: [0.26, 0.26, 0.10]}
  - {name: screw_bin_1, class: screw, robot: ur10_1, center: [-0.36, 0.50], size: [0.24, 0.24, 0.10]}
  - {name: cell_bin_2, class: leaf_cell, robot: ur10_2, center: [0.00, -0.45], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_2, class: screw, robot: ur10_2, center: [0.36, -0.50], size: [0.24, 0.24, 0.10]}
