name: cables_and_bumps
description: >
  Several bumps on level floor: two cables of 12 and 20 mm diameter crossing the way and a 2 cm mat edge
  (a wide, thin box).
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: cable, name: thin_cable, from_m: [1.0, -1.3], to_m: [1.1, 1.3], radius_m: 0.006}
  - {type: cable, name: thick_cable, from_m: [1.8, -1.3], to_m: [1.6, 1.3], radius_m: 0.010}
  - {type: box, name: mat, at_m: [2.6, 0.0], size_m: [0.6, 0.9, 0.02]}
expect: [floor, bump]
forbid: [ramp, obstacle]
