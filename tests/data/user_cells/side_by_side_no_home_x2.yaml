# side_by_side_x2 as a user would first write it: where the robots stand and their bins, no joint angles. Each
# robot's home is then the shipped home posture turned towards the cell's origin (bt_disasm.config.default_home_q):
# shoulder pans 1.934 and 2.985 rad, where the shipped posture as it is (2.4593) saw only strips of the pack.
name: side_by_side_no_home_x2
table_size: [3.4, 3.4, 0.05]
robots:
  - name: ur10_1
    base_xyz: [-0.62, 0.36, 0.0]
    base_yaw_deg: 0
    color: [60, 120, 210]
  - name: ur10_2
    base_xyz: [-0.62, -0.36, 0.0]
    base_yaw_deg: 0
    color: [220, 120, 50]
bins:
  - {name: top_bin_1, class: battery_top, robot: ur10_1, center: [-1.30, 0.30], size: [0.70, 0.50, 0.10]}
  - {name: cell_bin_1, class: leaf_cell, robot: ur10_1, center: [0.00, 0.74], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_1, class: screw, robot: ur10_1, center: [-0.36, 0.80], size: [0.24, 0.24, 0.10]}
  - {name: cable_bin_1, class: cable, robot: ur10_1, center: [-0.64, 0.92], size: [0.26, 0.26, 0.10]}
  - {name: module_bin_1, class: battery_module, robot: ur10_1, center: [-0.97, 0.87], size: [0.30, 0.46, 0.10]}
  - {name: plate_bin_1, class: plate, robot: ur10_1, center: [0.38, 0.74], size: [0.30, 0.30, 0.10]}
  - {name: top_bin_2, class: battery_top, robot: ur10_2, center: [-1.30, -0.30], size: [0.70, 0.50, 0.10]}
  - {name: cell_bin_2, class: leaf_cell, robot: ur10_2, center: [0.00, -0.74], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_2, class: screw, robot: ur10_2, center: [-0.36, -0.80], size: [0.24, 0.24, 0.10]}
  - {name: cable_bin_2, class: cable, robot: ur10_2, center: [-0.64, -0.92], size: [0.26, 0.26, 0.10]}
  - {name: module_bin_2, class: battery_module, robot: ur10_2, center: [-0.97, -0.87], size: [0.30, 0.46, 0.10]}
  - {name: plate_bin_2, class: plate, robot: ur10_2, center: [0.38, -0.74], size: [0.30, 0.30, 0.10]}
camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}
