# A cell a user might write: five UR10s evenly round the pack (72 degrees apart, 0.74 m from its centre), the
# first with the cover, leaf-cell and screw bins of ur10_x4's ur10_1, the others with those of its ur10_3, turned
# with them (bins pushed apart until none overlap). Each home view sees only part of a large cover.
name: pentagon_x5
table_size: [3.6, 3.6, 0.05]
robots:
- name: ur10_1
  base_xyz: [-0.74, 0.0, 0.0]
  base_yaw_deg: 0.0
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [40, 200, 120]
- name: ur10_2
  base_xyz: [-0.229, -0.704, 0.0]
  base_yaw_deg: 72.0
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [80, 170, 120]
- name: ur10_3
  base_xyz: [0.599, -0.435, 0.0]
  base_yaw_deg: 144.0
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [120, 140, 120]
- name: ur10_4
  base_xyz: [0.599, 0.435, 0.0]
  base_yaw_deg: -144.0
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [160, 110, 120]
- name: ur10_5
  base_xyz: [-0.229, 0.704, 0.0]
  base_yaw_deg: -72.0
  home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
  color: [200, 80, 120]
bins:
- name: battery_top_bin_1
  class: battery_top
  robot: ur10_1
  center: [-1.23, 0.7]
  size: [0.7, 0.5, 0.1]
- name: leaf_cell_bin_1
  class: leaf_cell
  robot: ur10_1
  center: [-0.66, 0.62]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_1
  class: screw
  robot: ur10_1
  center: [-1.13, 0.25]
  size: [0.24, 0.24, 0.1]
- name: battery_module_bin_2
  class: battery_module
  robot: ur10_2
  center: [-1.099, -1.115]
  size: [0.46, 0.3, 0.1]
- name: cable_bin_2
  class: cable
  robot: ur10_2
  center: [-0.87, -0.801]
  size: [0.26, 0.26, 0.1]
- name: plate_bin_2
  class: plate
  robot: ur10_2
  center: [-1.194, -0.696]
  size: [0.3, 0.3, 0.1]
- name: leaf_cell_bin_2
  class: leaf_cell
  robot: ur10_2
  center: [-0.794, -0.436]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_2
  class: screw
  robot: ur10_2
  center: [-0.587, -0.998]
  size: [0.24, 0.24, 0.1]
- name: battery_module_bin_3
  class: battery_module
  robot: ur10_3
  center: [0.722, -1.389]
  size: [0.46, 0.3, 0.1]
- name: cable_bin_3
  class: cable
  robot: ur10_3
  center: [0.502, -1.066]
  size: [0.26, 0.26, 0.1]
- name: plate_bin_3
  class: plate
  robot: ur10_3
  center: [0.269, -1.382]
  size: [0.3, 0.3, 0.1]
- name: leaf_cell_bin_3
  class: leaf_cell
  robot: ur10_3
  center: [0.161, -0.885]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_3
  class: screw
  robot: ur10_3
  center: [0.792, -0.848]
  size: [0.24, 0.24, 0.1]
- name: battery_module_bin_4
  class: battery_module
  robot: ur10_4
  center: [1.62, 0.27]
  size: [0.46, 0.3, 0.1]
- name: cable_bin_4
  class: cable
  robot: ur10_4
  center: [1.2, 0.18]
  size: [0.26, 0.26, 0.1]
- name: plate_bin_4
  class: plate
  robot: ur10_4
  center: [1.386, -0.155]
  size: [0.3, 0.3, 0.1]
- name: leaf_cell_bin_4
  class: leaf_cell
  robot: ur10_4
  center: [0.87, -0.1]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_4
  class: screw
  robot: ur10_4
  center: [1.057, 0.471]
  size: [0.24, 0.24, 0.1]
- name: battery_module_bin_5
  class: battery_module
  robot: ur10_5
  center: [0.201, 1.576]
  size: [0.46, 0.3, 0.1]
- name: cable_bin_5
  class: cable
  robot: ur10_5
  center: [0.233, 1.159]
  size: [0.26, 0.26, 0.1]
- name: plate_bin_5
  class: plate
  robot: ur10_5
  center: [0.588, 1.236]
  size: [0.3, 0.3, 0.1]
- name: leaf_cell_bin_5
  class: leaf_cell
  robot: ur10_5
  center: [0.385, 0.82]
  size: [0.34, 0.34, 0.12]
- name: screw_bin_5
  class: screw
  robot: ur10_5
  center: [-0.112, 1.152]
  size: [0.24, 0.24, 0.1]
camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}
