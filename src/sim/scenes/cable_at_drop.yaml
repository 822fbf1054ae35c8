name: cable_at_drop
description: >
  A 20 mm cable lying 4 cm before a 40 cm drop-off, across the whole view: the cable's shadow must not
  excuse the drop's edge (a cable's own short shadow is not a drop; a drop behind a cable still is).
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: cable, name: cable, from_m: [1.85, -1.5], to_m: [1.85, 1.5], radius_m: 0.010}
  - {type: drop, name: drop, at_m: [1.9, 0.0], width_m: 10.0, length_m: 5.0, depth_m: 0.4}
expect: [floor, bump, obstacle]
forbid: [ramp]
