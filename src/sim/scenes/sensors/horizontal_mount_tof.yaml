name: horizontal_mount_tof
description: >
  Kinect v2-like time of flight at 512x424, 0.3 m up and level (pitch 0): the floor from 0.5 m to its grazing
  limit (~3.4 m) in the lower half of the view, a 40 cm box at 1.5 m (flying pixels along its edges) and the
  end wall of a corridor 4.5 m ahead.
camera: {model: kinect_v2_512x424, height_m: 0.3, pitch_deg: 0}
sensor: {type: time_of_flight}
objects:
  - {type: box, name: box, at_m: [1.5, 0.3], size_m: [0.4, 0.4, 0.4]}
  - {type: wall, name: end_wall, from_m: [4.5, -5.0], to_m: [4.5, 5.0], thickness_m: 0.1, height_m: 2.5}
expect: [floor, obstacle]
forbid: [ramp, bump]
