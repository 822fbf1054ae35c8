name: imu_on_ramp_looking_up
description: >
  Thesis fig. 62 with the IMU of imu_level_floor (biased 0.5 deg in pitch and roll, 0.2 deg of noise per frame): the
  robot stands on a 6 deg ramp facing uphill, the level landing at its top 1.2 m ahead. Gravity says the robot is
  pitched 6 deg nose up: against gravity the ramp under it is ramp and the landing is floor.
camera: {height_m: 1.0, pitch_deg: 40}
robot: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
imu: {mount: camera, bias_deg: [0.5, 0.5], noise_deg: 0.2, seed: 7}
objects:
  - {type: ramp, name: ramp, direction: up, at_m: [-3.0, 0.0], slope_deg: 6, length_m: 4.2, width_m: 4.0,
     landing_m: 5.0}
expect: [floor, ramp]
forbid: [bump]
