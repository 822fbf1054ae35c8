name: stairs_down_tof
description: >
  stairs_down_approach seen by a Kinect v2-like time-of-flight camera (512x424, the sensor preset time_of_flight:
  flying pixels at the edges, range 0.5-5 m) in the Kinect's mount, 1 m up at 40 deg.
camera: {model: kinect_v2_512x424, height_m: 1.0, pitch_deg: 40}
sensor: {type: time_of_flight}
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
