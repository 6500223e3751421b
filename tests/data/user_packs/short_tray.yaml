# generated:101 in a tray 9 cm tall instead of 12 (the cover 3 cm lower, the contents where they were). The learned
# perception's lowest plausible cover was a world height measured on 12 cm trays: every look dropped the cover and
# the run ended at t = 0 with nothing removed. The limits now follow the tray (bt_disasm.perception.levels).
name: short_tray
origin: [-0.0512, 0.0016, 0.0]
yaw_deg: 0.08
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray:
  outer: [0.5821, 0.5043, 0.09]
  wall: 0.01
  floor: 0.01
zones:
  pack:
    center: [0.0, 0.0, 0.35]
    size: [0.722, 0.664, 0.7]
objects:
  - {name: Battery_Top, class: battery_top, size: [0.5821, 0.5043, 0.01], xyz: [0.0, 0.0, 0.095], mass: 1.5, color: [0.25, 0.55, 0.85, 1], covers: ['*']}
  - {name: Battery_Module, class: battery_module, size: [0.158, 0.294, 0.0373], xyz: [0.1562, -0.0358, 0.0287], yaw_deg: 2.84, mass: 1.0, color: [0.3, 0.3, 0.3, 1]}
  - {name: Cable_1, class: cable, size: [0.1303, 0.0299, 0.008], xyz: [0.1599, -0.1092, 0.0513], yaw_deg: 2.84, mass: 0.05, color: [0.85, 0.25, 0.2, 1], covers: [Battery_Module]}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1382, -0.1103, 0.0613], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1816, -0.1081, 0.0613], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_1]}
  - {name: Cable_2, class: cable, size: [0.1271, 0.0286, 0.008], xyz: [0.1562, -0.0358, 0.0513], yaw_deg: 2.84, mass: 0.05, color: [0.85, 0.25, 0.2, 1], covers: [Battery_Module]}
  - {name: Screw_3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1351, -0.0368, 0.0613], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_2]}
  - {name: Screw_4, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1774, -0.0347, 0.0613], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_2]}
  - {name: Cable_3, class: cable, size: [0.111, 0.0304, 0.008], xyz: [0.1526, 0.0376, 0.0513], yaw_deg: 2.84, mass: 0.05, color: [0.85, 0.25, 0.2, 1], covers: [Battery_Module]}
  - {name: Screw_5, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1249, 0.0363, 0.0613], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_3]}
  - {name: Screw_6, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1526, 0.0376, 0.0613], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_3]}
  - {name: Screw_7, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.1803, 0.039, 0.0613], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_3]}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.12, 0.1938, 0.0095], xyz: [-0.0843, 0.1147, 0.035], yaw_deg: -1.52, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.12, 0.1938, 0.0095], xyz: [-0.0843, 0.1147, 0.025], yaw_deg: -1.52, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_3, class: leaf_cell, size: [0.12, 0.1938, 0.0095], xyz: [-0.0843, 0.1147, 0.015], yaw_deg: -1.52, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.12, 0.1938, 0.0095], xyz: [-0.0968, -0.1089, 0.035], yaw_deg: -0.86, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.12, 0.1938, 0.0095], xyz: [-0.0968, -0.1089, 0.025], yaw_deg: -0.86, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_3, class: leaf_cell, size: [0.12, 0.1938, 0.0095], xyz: [-0.0968, -0.1089, 0.015], yaw_deg: -0.86, mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
