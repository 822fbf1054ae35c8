# The calibration of a camera 1 m up, pitched 40 deg down, roll 0 (the mount as measured), for imu.test: the scene
# it plays (src/sim/scenes/imu/knocked_camera.yaml) has the camera knocked to 43 deg since.
version: 1
ok: true
plane: [0, -0.766044443118978, -0.642787609686539, 1.0]
pitch_rad: 0.698131700797732
roll_rad: 0
height_m: 1.0
rms_m: 0.003
inlier_fraction: 0.9
floor_points: 500000
roi_points: 550000
frames: 10
angle_estimate_rad: 0.698131700797732
height_estimate_m: 1.0
stamp_s: 0
