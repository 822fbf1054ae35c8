name: low_mount_level_floor
description: >
  RealSense D415-like active stereo at 1280x720, 0.5 m up and 6 deg down (a wheelchair's low front mount, as in
  the GMRPD sidewalk frame): plain level floor seen from 1 m to its grazing limit (~2.8 m), with the stereo
  camera's blob holes and invalid left band.
camera: {model: d415_1280x720, height_m: 0.5, pitch_deg: 6}
sensor: {type: active_stereo}
expect: [floor]
forbid: [ramp, bump, obstacle]
