# Simplified Nissan e-NV200 pack, sized so both UR10s of the paper's cell reach every object (85% of 1.3 m).
# Object names follow the paper's Table 1. Pack frame: origin at the centre of the tray bottom, x towards ur10_2.
# xyz is each object's centre in the pack frame; sizes are full extents (box) or [radius, height] (cylinder).
name: nissan_env200
origin: [0.0, 0.0, 0.0]
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]   # removal priority, highest first
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
zones:
  pack: {center: [0.0, 0.0, 0.35], size: [0.80, 0.62, 0.70]}   # the space over the pack: one robot at a time in paper_alternating
objects:
  - {name: Battery_Top, class: battery_top, size: [0.66, 0.46, 0.01], xyz: [0.0, 0.0, 0.125], mass: 1.5, color: [0.25, 0.55, 0.85, 1], covers: ['*']}
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.09, 0.064], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, 0.09, 0.064], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_1]}
  - {name: Screw_3, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, -0.09, 0.064], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_2]}
  - {name: Screw_4, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, -0.09, 0.064], mass: 0.02, color: [0.8, 0.8, 0.2, 1], holds: [Cable_2]}
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, 0.054], mass: 0.05, color: [0.85, 0.25, 0.2, 1], covers: [Battery_Module]}
  - {name: Cable_2, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, -0.09, 0.054], mass: 0.05, color: [0.85, 0.25, 0.2, 1], covers: [Battery_Module]}
  - {name: Leaf_Cell_1_1, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, 0.1, 0.0450], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_2, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, 0.1, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_3, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, 0.1, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_4, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, 0.1, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_5, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, -0.1, 0.0450], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_6, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, -0.1, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_7, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, -0.1, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_1_8, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [-0.22, -0.1, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0, color: [0.3, 0.3, 0.3, 1]}
  - {name: Leaf_Cell_2_1, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, 0.1, 0.0450], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_2, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, 0.1, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_3, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, 0.1, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_4, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, 0.1, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_5, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, -0.1, 0.0450], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_6, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, -0.1, 0.0350], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_7, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, -0.1, 0.0250], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
  - {name: Leaf_Cell_2_8, class: leaf_cell, size: [0.16, 0.18, 0.0095], xyz: [0.22, -0.1, 0.0150], mass: 0.3, color: [0.55, 0.55, 0.6, 1]}
