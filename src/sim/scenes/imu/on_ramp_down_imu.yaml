name: imu_on_ramp_looking_down
description: >
  Thesis fig. 61 with the IMU of imu_level_floor (the camera's own accelerometer, biased 0.5 deg in pitch and roll,
  0.2 deg of noise per frame): the robot stands on a 6 deg ramp facing downhill, the level floor at its foot 1.2 m
  ahead. Calibrated on level floor first, gravity says the robot is pitched 6 deg nose down: against gravity the
  ramp under it is ramp and the floor ahead is floor.
camera: {height_m: 1.0, pitch_deg: 40}
robot: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
imu: {mount: camera, bias_deg: [0.5, 0.5], noise_deg: 0.2, seed: 7}
objects:
  - {type: ramp, name: ramp, direction: up, at_m: [1.2, 0.0], yaw_deg: 180, slope_deg: 6, length_m: 4.0,
     width_m: 4.0, landing_m: 1.0}
expect: [floor, ramp]
forbid: [bump]
