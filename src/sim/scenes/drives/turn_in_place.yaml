name: turn_in_place
description: >
  The robot turns 90 deg left in place at 30 deg/s among obstacles: a box ahead, a barrel ahead-left,
  a box on the left, a wall behind-left and a 2 cm mat on the right, each coming into view or leaving it.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: box, name: box_ahead, at_m: [1.8, -0.4], size_m: [0.4, 0.4, 0.5]}
  - {type: cylinder, name: barrel_ahead_left, at_m: [1.5, 1.3], radius_m: 0.3, height_m: 0.9}
  - {type: box, name: box_left, at_m: [0.3, 1.9], size_m: [0.6, 0.4, 0.8], yaw_deg: 20}
  - {type: wall, name: wall_left, from_m: [-1.5, 2.8], to_m: [1.0, 2.8]}
  - {type: box, name: mat_right, at_m: [1.4, -1.2], size_m: [0.5, 0.5, 0.02]}
trajectory:
  - {stop: {seconds: 0.5}}
  - {turn: {rate_deg_s: 30, angle_deg: 90}}
  - {stop: {seconds: 0.5}}
expect: [floor, obstacle]
forbid: [ramp]
