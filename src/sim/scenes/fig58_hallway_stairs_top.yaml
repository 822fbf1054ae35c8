name: fig58_hallway_stairs_top
description: >
  Thesis fig. 58: the robot in a 1.8 m wide hallway close to the top of a flight of stairs going down across
  the hallway.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: wall, name: left_wall, from_m: [-1.0, 0.95], to_m: [6.0, 0.95], thickness_m: 0.1, height_m: 2.5}
  - {type: wall, name: right_wall, from_m: [-1.0, -0.95], to_m: [6.0, -0.95], thickness_m: 0.1, height_m: 2.5}
  - {type: stairs, name: stairs_down, direction: down, at_m: [1.9, 0.0], rise_m: 0.18, tread_m: 0.28, count: 10,
     width_m: 1.8, landing_m: 2.0}
expect: [floor, obstacle]
forbid: [ramp, bump]
