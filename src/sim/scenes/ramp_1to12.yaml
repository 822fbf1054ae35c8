name: ramp_1to12
description: >
  An ADA 1:12 ramp (4.8 deg): 15 cm rise over 1.8 m, 1.5 m wide, with a landing; drivable ramp.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: ramp, name: ada_ramp, direction: up, at_m: [1.2, 0.0], rise_m: 0.15, length_m: 1.8, width_m: 1.5,
     landing_m: 1.5}
expect: [floor, ramp]
forbid: [bump]
