name: drop_beside_odometry
description: >
  Along a platform's edge: a 40 cm drop-off runs beside the path 0.6 m right of it (25 cm beside the footprint),
  the robot drives 3 m at 0.5 m/s with wheel odometry that under-reads the distance by 2 % and creeps 1 deg/m
  to the right, toward the edge: the edge behind and beside the chair, out of view since it left the camera's
  view, swings toward the path in the map with the heading error accumulated since.
camera: {height_m: 1.0, pitch_deg: 40}
odometry: {drift_per_m: -0.02, yaw_drift_deg_per_m: -1.0}
objects:
  - {type: drop, name: platform_edge, at_m: [2.0, -0.6], yaw_deg: -90, width_m: 12.0, length_m: 5.0, depth_m: 0.4}
trajectory:
  - {drive: {speed_mps: 0.5, distance_m: 3.0}}
  - {stop: {seconds: 0.5}}
expect: [floor, obstacle]
forbid: [ramp, bump]
