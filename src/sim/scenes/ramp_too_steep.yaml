name: ramp_too_steep
description: >
  A 12 deg ramp (too steep for a wheelchair: above the 9 deg limit), 1.2 m long and 1.5 m wide: an obstacle.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: ramp, name: steep_ramp, direction: up, at_m: [1.4, 0.0], slope_deg: 12, length_m: 1.2, width_m: 1.5,
     landing_m: 1.0}
expect: [floor, obstacle]
forbid: [ramp, bump]
