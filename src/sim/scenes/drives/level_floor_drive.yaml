name: level_floor_drive
description: >
  Plain level floor, driven over straight ahead for 3 s at 0.5 m/s (1.5 m): every class but floor
  in a fused map is false.
camera: {height_m: 1.0, pitch_deg: 40}
trajectory:
  - {drive: {speed_mps: 0.5, seconds: 3.0}}
expect: [floor]
forbid: [ramp, bump, obstacle]
