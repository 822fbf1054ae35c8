name: fig60_ramp_down
description: >
  Thesis fig. 60: the robot on level floor looking at a 6 deg ramp sloping downward (2 m long, 2.4 m wide)
  to a lower floor.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: ramp, name: ramp_down, direction: down, at_m: [1.3, 0.0], slope_deg: 6, length_m: 2.0, width_m: 2.4,
     landing_m: 3.0}
expect: [floor, ramp]
forbid: [bump]
