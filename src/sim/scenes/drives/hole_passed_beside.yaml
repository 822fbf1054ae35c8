name: hole_passed_beside
description: >
  A 60 x 60 cm hole, 30 cm deep, beside the path: its near side 0.45 m left of it (10 cm beside the footprint),
  1.7-2.3 m ahead of the start. The robot drives 2.2 m at 0.5 m/s and stops with the hole beside its footprint,
  out of view since it passed the edge of the camera's field of view.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: hole, name: hole, at_m: [2.0, 0.75], size_m: [0.6, 0.6], depth_m: 0.3}
trajectory:
  - {drive: {speed_mps: 0.5, distance_m: 2.2}}
  - {stop: {seconds: 0.5}}
expect: [floor, obstacle]
forbid: [ramp, bump]
