# covers/holds naming objects the pack does not have, or the object itself.
name: references
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.40, 0.04], xyz: [0.0, 0.0, 0.03], mass: 1.0}
  # expect: object 'Cable_1' covers 'Battery_Modul', which is not an object of the pack (hint: did you mean 'Battery_Module'?)
  - {name: Cable_1, class: cable, size: [0.18, 0.03, 0.008], xyz: [0.0, 0.09, 0.054], covers: [Battery_Modul]}
  # expect: object 'Screw_1' holds itself
  - {name: Screw_1, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [-0.07, 0.09, 0.064], holds: [Screw_1]}
  - {name: Screw_2, class: screw, shape: cylinder, size: [0.009, 0.012], xyz: [0.07, 0.09, 0.064], holds: [Cable_1]}
