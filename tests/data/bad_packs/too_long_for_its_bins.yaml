# A bus bar too long for a plate bin square on and too wide for its diagonal (a narrower one goes in along the
# diagonal: tests/data/user_packs/long_bars.yaml). Before the diagonal was allowed, a 36 x 2.5 cm bar was
# refused here too.
name: too_long_for_its_bins
classes: [battery_top, screw, cable, plate, battery_module, leaf_cell]
tray: {outer: [0.66, 0.46, 0.12], wall: 0.01, floor: 0.01}
objects:
  - {name: Battery_Module, class: battery_module, size: [0.20, 0.30, 0.04], xyz: [0.1, 0.0, 0.03], mass: 1.0}
  # expect: Bus_1 (0.40 x 0.05 m) does not fit ur10_x2's bin plate_bin_1
  # expect: Bus_1 (0.40 x 0.05 m) does not fit ur10_x2's bin plate_bin_2
  - {name: Bus_1, class: plate, size: [0.40, 0.05, 0.005], xyz: [-0.08, 0.0, 0.0125], yaw_deg: 90, mass: 0.1}
