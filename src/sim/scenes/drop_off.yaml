name: drop_off
description: >
  The floor ends 1.9 m ahead in a 40 cm drop-off (a loading dock edge) across the whole view.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: drop, name: drop, at_m: [1.9, 0.0], width_m: 10.0, length_m: 5.0, depth_m: 0.4}
expect: [floor, obstacle]
forbid: [ramp, bump]
