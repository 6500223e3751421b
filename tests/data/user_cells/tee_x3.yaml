# A cell a user might write: three robots in a T (west, east, south), the ur10_x4 cell without ur10_4
name: tee_x3
table_size: [3.4, 3.4, 0.05]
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
- name: ur10_3
  base_xyz: [0.0, -0.56, 0.0]
  base_yaw_deg: 90
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [90, 180, 90]
bins:
- name: battery_top_bin_1
  class: battery_top
  robot: ur10_1
  center: [-1.05, 0.7]
  size: [0.7, 0.5, 0.1]
- name: leaf_cell_bin_1
  class: leaf_cell
  robot: ur10_1
  center: [-0.48, 0.62]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_1
  class: screw
  robot: ur10_1
  center: [-0.95, 0.25]
  size: [0.24, 0.24, 0.1]
- name: battery_module_bin_2
  class: battery_module
  robot: ur10_2
  center: [1.22, -0.7]
  size: [0.3, 0.46, 0.1]
- name: cable_bin_2
  class: cable
  robot: ur10_2
  center: [0.85, -0.58]
  size: [0.26, 0.26, 0.1]
- name: plate_bin_2
  class: plate
  robot: ur10_2
  center: [0.85, -0.92]
  size: [0.3, 0.3, 0.1]
- name: leaf_cell_bin_2
  class: leaf_cell
  robot: ur10_2
  center: [0.48, -0.62]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_2
  class: screw
  robot: ur10_2
  center: [0.95, -0.25]
  size: [0.24, 0.24, 0.1]
- name: battery_module_bin_3
  class: battery_module
  robot: ur10_3
  center: [-0.7, -1.22]
  size: [0.46, 0.3, 0.1]
- name: cable_bin_3
  class: cable
  robot: ur10_3
  center: [-0.58, -0.85]
  size: [0.26, 0.26, 0.1]
- name: plate_bin_3
  class: plate
  robot: ur10_3
  center: [-0.92, -0.85]
  size: [0.3, 0.3, 0.1]
- name: leaf_cell_bin_3
  class: leaf_cell
  robot: ur10_3
  center: [-0.62, -0.48]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_3
  class: screw
  robot: ur10_3
  center: [-0.25, -0.95]
  size: [0.24, 0.24, 0.1]
camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}
