name: cluttered_no_floor
description: >
  Box fronts across the whole lower view, no floor in sight: RealSense D435-like active stereo at 848x480,
  0.8 m up and 5 deg down, boxes taller than the camera 0.9-1.1 m ahead (the lowest ray would meet the floor
  1.15 m ahead), a wall behind them. A calibration must refuse: every surface in view is vertical.
camera: {model: d435_848x480, height_m: 0.8, pitch_deg: 5}
sensor: {type: active_stereo, baseline_m: 0.050}
objects:
  - {type: box, name: box_left, at_m: [1.25, 1.0], size_m: [0.6, 1.2, 1.0]}
  - {type: box, name: box_middle, at_m: [1.2, 0.0], size_m: [0.6, 0.8, 1.1]}
  - {type: box, name: box_right, at_m: [1.3, -1.0], size_m: [0.6, 1.2, 0.9]}
  - {type: wall, name: back_wall, from_m: [2.5, -5.0], to_m: [2.5, 5.0], thickness_m: 0.1, height_m: 2.5}
expect: [obstacle]
forbid: [floor, ramp, bump]
