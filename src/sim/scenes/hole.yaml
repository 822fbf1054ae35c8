name: hole
description: >
  A 50 x 50 cm hole, 30 cm deep, in level floor 1.8 m ahead: its near edge is floor that ends in shadow, and
  an obstacle.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: hole, name: hole, at_m: [1.8, 0.2], size_m: [0.5, 0.5], depth_m: 0.3}
expect: [floor, obstacle]
forbid: [ramp, bump]
