name: imu_knocked_camera
description: >
  Level floor; the camera was knocked 3 deg further down (43 deg, its mount was measured at 40 deg) and the IMU is
  on the robot, read in the optical frame through the measured mount: gravity and the floor disagree by 3 deg. With
  the camera's own accelerometer (mount camera) they agree and the calibration finds the knocked pose.
camera: {height_m: 1.0, pitch_deg: 43}
imu: {mount: base, knock_deg: [3.0, 0.0]}
expect: [floor]
forbid: [ramp, bump, obstacle]
