name: fig59_ramp_up
description: >
  Thesis fig. 59: the robot on level floor looking at a 6 deg ramp sloping upward (2 m long, 2.4 m wide) with a
  landing at its top; the ramp's raised sides are obstacles.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: ramp, name: ramp_up, direction: up, at_m: [1.3, 0.0], slope_deg: 6, length_m: 2.0, width_m: 2.4,
     landing_m: 2.0}
expect: [floor, ramp]
forbid: [bump]
