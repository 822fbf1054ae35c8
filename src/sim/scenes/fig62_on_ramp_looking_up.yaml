name: fig62_on_ramp_looking_up
description: >
  Thesis fig. 62: the robot stands on a 6 deg ramp, facing uphill, looking at the level floor (a landing) at
  the top of the ramp 1.2 m ahead.
camera: {height_m: 1.0, pitch_deg: 40}
robot: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
objects:
  - {type: ramp, name: ramp, direction: up, at_m: [-3.0, 0.0], slope_deg: 6, length_m: 4.2, width_m: 4.0,
     landing_m: 5.0}
expect: [floor, ramp]
forbid: [bump]
