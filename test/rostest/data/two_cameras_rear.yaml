name: two_cameras_rear
description: The same world seen by the rear camera (the robot turned round in the simulator; its calibration has camera_yaw pi).
camera: {height_m: 1.0, pitch_deg: 40}
robot: {x_m: 0, y_m: 0, yaw_deg: 180}
objects:
  - {type: box, name: ahead, at_m: [2.0, 0.0], size_m: [0.4, 0.4, 0.3]}
  - {type: box, name: behind, at_m: [-2.0, 0.3], size_m: [0.4, 0.4, 0.3]}
