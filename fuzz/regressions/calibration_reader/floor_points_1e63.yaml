# floor_features calibration
version: 1
ok: false
plane: [0, -0.766044443118978, -0.642787609686539, 1.0]
pitch_rad: 0.698
roll_rad: 0
height_m: 1.0
rms_m: 0.002
inlier_fraction: 0.8
floor_points: 5000777777777777777777777777777777777777777777777777777777777770
son: too few floor points
