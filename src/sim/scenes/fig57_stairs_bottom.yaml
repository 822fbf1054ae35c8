name: fig57_stairs_bottom
description: >
  Thesis fig. 57: the robot at the bottom of a flight of stairs going up (8 steps of 17 x 28 cm). Risers and
  treads are obstacles here (no tread is reachable); the thesis's classifier marks treads level floor with
  obstacle edges, which `tread_class: floor` would score.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: stairs, name: stairs_up, direction: up, at_m: [1.4, 0.0], rise_m: 0.17, tread_m: 0.28, count: 8,
     width_m: 1.6, landing_m: 1.5}
expect: [floor, obstacle]
forbid: [ramp, bump]
