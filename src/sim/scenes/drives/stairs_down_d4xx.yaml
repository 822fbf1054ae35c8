name: stairs_down_d4xx
description: >
  stairs_down_approach seen by a RealSense D435-like active stereo camera (848x480, the sensor preset
  active_stereo: blob holes on the floor, the invalid left band) in the Kinect's mount, 1 m up at 40 deg.
camera: {model: d435_848x480, height_m: 1.0, pitch_deg: 40}
sensor: {type: active_stereo}
objects:
  # The edge starts 2.0 m ahead; 1.65 m of driving leaves it 0.35 m ahead.
  - {type: stairs, name: stairs_down, direction: down, at_m: [2.0, 0.0], rise_m: 0.18, tread_m: 0.28, count: 12,
     width_m: 1.4, landing_m: 2.0}
trajectory:
  - {stop: {seconds: 0.5}}
  - {drive: {speed_mps: 0.5, distance_m: 1.65}}
  - {stop: {seconds: 1.0}}
expect: [floor, obstacle]
forbid: [ramp, bump]
