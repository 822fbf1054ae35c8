name: two_cameras_front
description: The front camera of a robot with two (floor_mapper_two_cameras.test); a box 2 m ahead, a box 2 m behind.
camera: {height_m: 1.0, pitch_deg: 40}
objects:
  - {type: box, name: ahead, at_m: [2.0, 0.0], size_m: [0.4, 0.4, 0.3]}
  - {type: box, name: behind, at_m: [-2.0, 0.3], size_m: [0.4, 0.4, 0.3]}
