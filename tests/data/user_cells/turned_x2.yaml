# A cell a user might write: ur10_x2 turned a quarter turn, the robots across the pack's long side (its leaf-cell bins moved off the tray)
name: turned_x2
robots:
- name: ur10_1
  base_xyz: [-0.0, -0.56, 0.0]
  base_yaw_deg: 90
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [60, 120, 210]
- name: ur10_2
  base_xyz: [-0.0, 0.56, 0.0]
  base_yaw_deg: 270
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [220, 120, 50]
bins:
- name: top_bin_1
  class: battery_top
  robot: ur10_1
  center: [-0.85, -0.9]
  size: [0.5, 0.7, 0.1]
- name: cell_bin_1
  class: leaf_cell
  robot: ur10_1
  center: [-0.56, 0.0]
  size: [0.34, 0.34, 0.12]
- name: module_bin_1
  class: battery_module
  robot: ur10_1
  center: [0.55, -0.65]
  size: [0.46, 0.3, 0.1]
- name: cable_bin_1
  class: cable
  robot: ur10_1
  center: [0.52, -0.32]
  size: [0.26, 0.26, 0.1]
- name: screw_bin_1
  class: screw
  robot: ur10_1
  center: [-0.5, -0.36]
  size: [0.24, 0.24, 0.1]
- name: plate_bin_1
  class: plate
  robot: ur10_1
  center: [-0.25, -1.05]
  size: [0.3, 0.3, 0.1]
- name: top_bin_2
  class: battery_top
  robot: ur10_2
  center: [0.85, 0.9]
  size: [0.5, 0.7, 0.1]
- name: cell_bin_2
  class: leaf_cell
  robot: ur10_2
  center: [0.56, 0.0]
  size: [0.34, 0.34, 0.12]
- name: module_bin_2
  class: battery_module
  robot: ur10_2
  center: [-0.55, 0.65]
  size: [0.46, 0.3, 0.1]
- name: cable_bin_2
  class: cable
  robot: ur10_2
  center: [-0.52, 0.32]
  size: [0.26, 0.26, 0.1]
- name: screw_bin_2
  class: screw
  robot: ur10_2
  center: [0.5, 0.36]
  size: [0.24, 0.24, 0.1]
- name: plate_bin_2
  class: plate
  robot: ur10_2
  center: [0.25, 1.05]
  size: [0.3, 0.3, 0.1]
camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}
