name: cluttered_boxes_front
description: >
  A basement with storage boxes (as the polylidar frames): RealSense D435-like active stereo at
  848x480, 0.8 m up and 5 deg down, looking at box fronts, an upright panel and a wall, vertical faces facing
  the camera over about half of the view; floor only in the bottom rows (1.15-1.5 m ahead) and between boxes.
camera: {model: d435_848x480, height_m: 0.8, pitch_deg: 5}
sensor: {type: active_stereo, baseline_m: 0.050}
objects:
  - {type: box, name: box_left, at_m: [1.8, 0.75], size_m: [0.5, 0.6, 0.7]}
  - {type: box, name: box_left_top, at_m: [1.8, 0.75], z_m: 0.7, size_m: [0.4, 0.5, 0.4]}
  - {type: box, name: box_middle, at_m: [1.7, 0.05], size_m: [0.4, 0.6, 0.9]}
  - {type: box, name: box_right, at_m: [2.0, -0.6], size_m: [0.5, 0.5, 0.5]}
  - {type: box, name: panel, at_m: [2.4, -0.9], size_m: [0.03, 1.0, 1.4]}
  - {type: wall, name: back_wall, from_m: [3.5, -5.0], to_m: [3.5, 5.0], thickness_m: 0.1, height_m: 2.5}
expect: [floor, obstacle]
forbid: [ramp, bump]
