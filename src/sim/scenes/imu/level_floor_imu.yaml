name: imu_level_floor
description: >
  Plain level floor; the camera's own accelerometer with a bias of 0.5 deg in pitch and roll and 0.2 deg of noise
  per frame (a consumer MEMS accelerometer after its factory calibration): calibrated with gravity, accepted.
camera: {height_m: 1.0, pitch_deg: 40}
imu: {mount: camera, bias_deg: [0.5, 0.5], noise_deg: 0.2, seed: 7}
expect: [floor]
forbid: [ramp, bump, obstacle]
