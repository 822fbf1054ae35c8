# a calibration file cut short by a power loss while it was written
version: 1
ok: true
plane: [0, -0.766, -0.64
