name: mats
description: >
  Two thin mats on level floor, turned against the camera's rays and seen from a lower, steeper camera than
  the thesis's: 15 mm and 22 mm tall (drivable: bumps). Their far edges lie in their own shadows.
camera: {height_m: 0.9, pitch_deg: 45}
objects:
  - {type: box, name: mat_15mm, at_m: [1.45, -0.4], size_m: [0.45, 0.6, 0.015], yaw_deg: 25}
  - {type: box, name: mat_22mm, at_m: [1.75, 0.35], size_m: [0.5, 0.45, 0.022], yaw_deg: -10}
expect: [floor, bump]
forbid: [ramp, obstacle]
