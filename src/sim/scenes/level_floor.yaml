name: level_floor
description: Plain level floor and nothing else (calibration and false-positive checks).
camera: {height_m: 1.0, pitch_deg: 40}
expect: [floor]
forbid: [ramp, bump, obstacle]
