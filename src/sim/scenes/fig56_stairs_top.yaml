name: fig56_stairs_top
description: >
  Thesis fig. 56: the robot at the top of a flight of stairs going down in front of it (12 steps of 18 x 28 cm),
  the stairwell 1.4 m wide in an open floor.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: stairs, name: stairs_down, direction: down, at_m: [1.5, 0.0], rise_m: 0.18, tread_m: 0.28, count: 12,
     width_m: 1.4, landing_m: 2.0}
expect: [floor, obstacle]
forbid: [ramp, bump]
