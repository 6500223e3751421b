# A cell a user might write: the paper's two-robot cell with one leaf-cell bin between the arms that both use
# (robot: a list of names; a bin written without a robot is every robot's), beside the pack where ur10_x2 has
# ur10_1's; ur10_2's own cell bin is gone.
name: shared_cell_bin_x2
robots:
  - name: ur10_1
    base_xyz: [-0.56, 0.0, 0.0]
    base_yaw_deg: 0
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [60, 120, 210]
  - name: ur10_2
    base_xyz: [0.56, 0.0, 0.0]
    base_yaw_deg: 180
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [220, 120, 50]
bins:  # ur10_2's are ur10_1's turned half a turn about the pack centre; the cell bin is theirs together
  - {name: top_bin_1, class: battery_top, robot: ur10_1, center: [-0.90, 0.85], size: [0.70, 0.50, 0.10]}
  - {name: cell_bin, class: leaf_cell, robot: [ur10_1, ur10_2], center: [0.00, 0.45], size: [0.34, 0.34, 0.12]}
  - {name: module_bin_1, class: battery_module, robot: ur10_1, center: [-0.65, -0.55], size: [0.30, 0.46, 0.10]}
  - {name: cable_bin_1, class: cable, robot: ur10_1, center: [-0.32, -0.52], size: [0.26, 0.26, 0.10]}
  - {name: screw_bin_1, class: screw, robot: ur10_1, center: [-0.36, 0.50], size: [0.24, 0.24, 0.10]}
  - {name: plate_bin_1, class: plate, robot: ur10_1, center: [-1.05, 0.25], size: [0.30, 0.30, 0.10]}
  - {name: top_bin_2, class: battery_top, robot: ur10_2, center: [0.90, -0.85], size: [0.70, 0.50, 0.10]}
  - {name: module_bin_2, class: battery_module, robot: ur10_2, center: [0.65, 0.55], size: [0.30, 0.46, 0.10]}
  - {name: cable_bin_2, class: cable, robot: ur10_2, center: [0.32, 0.52], size: [0.26, 0.26, 0.10]}
  - {name: screw_bin_2, class: screw, robot: ur10_2, center: [0.36, -0.50], size: [0.24, 0.24, 0.10]}
  - {name: plate_bin_2, class: plate, robot: ur10_2, center: [1.05, -0.25], size: [0.30, 0.30, 0.10]}
camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}
