name: door_sill_5mm
description: >
  A 5 mm door sill (8 cm deep, 1.2 m wide) across the way 1.6 m ahead: level floor, not a bump.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: box, name: sill, at_m: [1.6, 0.0], size_m: [0.08, 1.2, 0.005]}
expect: [floor]
forbid: [ramp, bump, obstacle]
