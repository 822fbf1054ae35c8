name: imu_cross_slope_7deg
description: >
  As imu_cross_slope, but the ramp across the robot's heading rises 7 deg to its left: beyond the 5 deg a powered
  wheelchair may stand across (max_cross_slope), so against gravity the floor under and ahead of the robot is an
  obstacle (hazard cross slope); the 4 deg one stays drivable.
camera: {height_m: 1.0, pitch_deg: 40}
robot: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
imu: {mount: camera}
objects:
  - {type: ramp, name: cross_ramp, direction: up, at_m: [0.0, -3.0], yaw_deg: 90, slope_deg: 7, length_m: 6.0,
     width_m: 8.0, landing_m: 1.0}
expect: [ramp]
forbid: [bump]
