name: fig61_on_ramp_looking_down
description: >
  Thesis fig. 61: the robot stands on a 6 deg ramp, facing downhill, looking at the level floor at the bottom
  of the ramp (its foot 1.2 m ahead). The truth is the world's: the ramp is ramp, the floor is floor (set
  truth.slope_relative_to_robot for the robot's own view, which is the other way round).
camera: {height_m: 1.0, pitch_deg: 40}
robot: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
objects:
  - {type: ramp, name: ramp, direction: up, at_m: [1.2, 0.0], yaw_deg: 180, slope_deg: 6, length_m: 4.0,
     width_m: 4.0, landing_m: 1.0}
expect: [floor, ramp]
forbid: [bump]
