name: stairs_down_odometry_under
description: >
  stairs_down_approach with wheel odometry that under-reads the distance by 2 % and creeps 1 deg/m to the right:
  the remembered edge lies 2 % of the distance driven since it was seen beyond the true one.
camera: {height_m: 1.0, pitch_deg: 40}
odometry: {drift_per_m: -0.02, yaw_drift_deg_per_m: -1.0}
objects:
  # The edge starts 2.0 m ahead; 1.65 m of driving leaves it 0.35 m ahead.
  - {type: stairs, name: stairs_down, direction: down, at_m: [2.0, 0.0], rise_m: 0.18, tread_m: 0.28, count: 12,
     width_m: 1.4, landing_m: 2.0}
trajectory:
  - {stop: {seconds: 0.5}}
  - {drive: {speed_mps: 0.5, distance_m: 1.65}}
  - {stop: {seconds: 1.0}}
expect: [floor, obstacle]
forbid: [ramp, bump]
