name: realsense_d435_box
description: >
  RealSense D435-like active stereo at 848x480, 0.8 m up and 30 deg down: level floor with a 30 cm box ahead
  (an obstacle), for realsense_launch.test (the scene player on realsense2_camera's topics).
camera: {model: d435_848x480, height_m: 0.8, pitch_deg: 30}
sensor: {type: active_stereo, baseline_m: 0.050}
objects:
  - {type: box, name: box, at_m: [1.6, 0.0], size_m: [0.30, 0.40, 0.30]}
expect: [floor, obstacle]
forbid: [ramp]
