name: foot_30mm
description: >
  A 30 mm high object (a foot-sized block) on level floor: just above the 2.5 cm bump limit, so it must be
  found and not driven over.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: box, name: foot, at_m: [1.6, 0.1], size_m: [0.28, 0.11, 0.03], yaw_deg: 10}
expect: [floor, obstacle]
forbid: [ramp, bump]
