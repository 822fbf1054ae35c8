name: platform_edge_20deg
description: >
  A platform's edge (the floor ends in a 40 cm drop-off, 10 m wide) approached at 20 deg: the edge's normal is
  20 deg left of the heading, the edge crosses the path 2.5 m ahead of the start. The robot drives 1.80 m at
  0.5 m/s and stops with its footprint's front left corner (0.3 m ahead, 0.35 m left of base_footprint) 0.25 m
  from the edge, the edge in the blind zone ahead-left.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: drop, name: platform_edge, at_m: [2.5, 0.0], yaw_deg: 20, width_m: 10.0, length_m: 5.0, depth_m: 0.4}
trajectory:
  - {drive: {speed_mps: 0.5, distance_m: 1.80}}
  - {stop: {seconds: 0.5}}
expect: [floor, obstacle]
forbid: [ramp, bump]
