name: stairs_down_approach
description: >
  The robot drives at 0.5 m/s toward a flight of stairs going down (12 steps of 18 x 28 cm, 1.4 m wide,
  as fig56_stairs_top) and stops with the top edge 0.35 m ahead of base_footprint's origin, inside the Kinect's
  blind zone (1 m up at 40 deg: the nearest floor it sees is about 0.5 m ahead of the camera).
camera: {height_m: 1.0, pitch_deg: 40}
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
