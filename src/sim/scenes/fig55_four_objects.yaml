name: fig55_four_objects
description: >
  Thesis fig. 55: level floor with four objects: a large box and an orange barrel (obstacles), a small 2 cm
  box and a power cord (bumps).
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: box, name: large_box, at_m: [2.0, 0.45], size_m: [0.40, 0.40, 0.35], yaw_deg: 5}
  - {type: cylinder, name: barrel, at_m: [2.4, -0.55], radius_m: 0.29, height_m: 0.90}
  - {type: box, name: small_box, at_m: [1.3, 0.25], size_m: [0.15, 0.10, 0.02], yaw_deg: 30}
  - {type: cable, name: power_cord, from_m: [1.1, -1.2], to_m: [1.6, -0.1], radius_m: 0.006}
expect: [floor, bump, obstacle]
forbid: [ramp]
