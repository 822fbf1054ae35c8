name: turn_beside_drop
description: >
  The robot turns 90 deg left in place at 30 deg/s beside a 40 cm drop-off on its left: the edge runs along the
  path 0.95 m left of base_footprint (the footprint's farthest corner turns through 0.87 m), seen ahead-left at
  the start, then ahead, the near stretch of the edge in the blind zone at the end.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: drop, name: drop_left, at_m: [0.0, 0.95], yaw_deg: 90, width_m: 10.0, length_m: 5.0, depth_m: 0.4}
trajectory:
  - {stop: {seconds: 0.5}}
  - {turn: {rate_deg_s: 30, angle_deg: 90}}
  - {stop: {seconds: 0.5}}
expect: [floor, obstacle]
forbid: [ramp, bump]
