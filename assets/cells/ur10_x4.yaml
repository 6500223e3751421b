# Four UR10s around the pack, one per side; each robot's bins lie in its left-rear quadrant.
name: ur10_x4
table_size: [3.4, 3.4, 0.05]
robots:
  - name: ur10_1
    base_xyz: [-0.6, 0.0, 0.0]
    base_yaw_deg: 0
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [60, 120, 210]
  - name: ur10_2
    base_xyz: [0.6, 0.0, 0.0]
    base_yaw_deg: 180
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [220, 120, 50]
  - name: ur10_3
    base_xyz: [0.0, -0.56, 0.0]
    base_yaw_deg: 90
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [90, 180, 90]
  - name: ur10_4
    base_xyz: [0.0, 0.56, 0.0]
    base_yaw_deg: -90
    home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]
    color: [180, 80, 180]
bins:
  - {name: leaf_cell_bin_1, class: leaf_cell, robot: ur10_1, center: [-0.580, 0.580], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_1, class: screw, robot: ur10_1, center: [-0.960, 0.400], size: [0.24, 0.24, 0.1]}
  - {name: cable_bin_1, class: cable, robot: ur10_1, center: [-0.900, 0.760], size: [0.26, 0.26, 0.1]}
  - {name: battery_module_bin_1, class: battery_module, robot: ur10_1, center: [-1.300, 0.620], size: [0.3, 0.46, 0.1]}
  - {name: plate_bin_1, class: plate, robot: ur10_1, center: [-1.320, 0.180], size: [0.3, 0.3, 0.1]}
  - {name: battery_top_bin_1, class: battery_top, robot: ur10_1, center: [-1.020, -0.620], size: [0.5, 0.7, 0.1]}
  - {name: leaf_cell_bin_2, class: leaf_cell, robot: ur10_2, center: [0.580, -0.580], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_2, class: screw, robot: ur10_2, center: [0.960, -0.400], size: [0.24, 0.24, 0.1]}
  - {name: cable_bin_2, class: cable, robot: ur10_2, center: [0.900, -0.760], size: [0.26, 0.26, 0.1]}
  - {name: battery_module_bin_2, class: battery_module, robot: ur10_2, center: [1.300, -0.620], size: [0.3, 0.46, 0.1]}
  - {name: plate_bin_2, class: plate, robot: ur10_2, center: [1.320, -0.180], size: [0.3, 0.3, 0.1]}
  - {name: battery_top_bin_2, class: battery_top, robot: ur10_2, center: [1.020, 0.620], size: [0.5, 0.7, 0.1]}
  - {name: leaf_cell_bin_3, class: leaf_cell, robot: ur10_3, center: [-0.580, -0.540], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_3, class: screw, robot: ur10_3, center: [-0.400, -0.920], size: [0.24, 0.24, 0.1]}
  - {name: cable_bin_3, class: cable, robot: ur10_3, center: [-0.760, -0.860], size: [0.26, 0.26, 0.1]}
  - {name: battery_module_bin_3, class: battery_module, robot: ur10_3, center: [-0.620, -1.260], size: [0.46, 0.3, 0.1]}
  - {name: plate_bin_3, class: plate, robot: ur10_3, center: [-0.180, -1.280], size: [0.3, 0.3, 0.1]}
  - {name: battery_top_bin_3, class: battery_top, robot: ur10_3, center: [0.620, -0.980], size: [0.7, 0.5, 0.1]}
  - {name: leaf_cell_bin_4, class: leaf_cell, robot: ur10_4, center: [0.580, 0.540], size: [0.34, 0.34, 0.12]}
  - {name: screw_bin_4, class: screw, robot: ur10_4, center: [0.400, 0.920], size: [0.24, 0.24, 0.1]}
  - {name: cable_bin_4, class: cable, robot: ur10_4, center: [0.760, 0.860], size: [0.26, 0.26, 0.1]}
  - {name: battery_module_bin_4, class: battery_module, robot: ur10_4, center: [0.620, 1.260], size: [0.46, 0.3, 0.1]}
  - {name: plate_bin_4, class: plate, robot: ur10_4, center: [0.180, 1.280], size: [0.3, 0.3, 0.1]}
  - {name: battery_top_bin_4, class: battery_top, robot: ur10_4, center: [-0.620, 0.980], size: [0.7, 0.5, 0.1]}
camera: {width: 320, height: 240, fov_v_deg: 43, near: 0.05, far: 4.0}
