name: imu_cross_slope
description: >
  The robot stands across a 4 deg ramp (it rises to the robot's left, 8 m wide along the robot's heading): the
  floor under the robot is the ramp, gravity says the robot is rolled 4 deg; a calibration with gravity refuses.
camera: {height_m: 1.0, pitch_deg: 40}
robot: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
imu: {mount: camera}
objects:
  - {type: ramp, name: cross_ramp, direction: up, at_m: [0.0, -3.0], yaw_deg: 90, slope_deg: 4, length_m: 6.0,
     width_m: 8.0, landing_m: 1.0}
expect: [ramp]
forbid: [bump]
