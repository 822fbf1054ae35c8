# a calibration file written by a later version of the package (another layout)
version: 2
ok: true
plane: [0, -0.766044443118978, -0.642787609686539, 1.0]
pitch_rad: 0.698
roll_rad: 0
height_m: 1.0
