name: fig54_box_cord
description: >
  Thesis fig. 54: level floor with a large box (an obstacle), a small 2 cm box and a power cord (bumps that
  can be driven over).
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: box, name: large_box, at_m: [2.1, 0.35], size_m: [0.45, 0.35, 0.40], yaw_deg: 15}
  - {type: box, name: small_box, at_m: [1.5, -0.40], size_m: [0.15, 0.10, 0.02], yaw_deg: -10}
  - {type: cable, name: power_cord, from_m: [1.0, -1.2], to_m: [1.25, 1.2], radius_m: 0.006}
expect: [floor, bump, obstacle]
forbid: [ramp]
