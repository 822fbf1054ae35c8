# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the colour frame (color/, the same
# 424x240 grid as the aligned depth). The floor plane is fitted to the floor boxes' points; an obstacle box's
# pixels more than bump_max_height above that plane are the obstacle. Carpet floor: no drop in view.
name: basement 4 (D4xx)
mount: about 0.8 m up, 20-32 deg down over the sequence (MANIFEST.md)
frame: ../depth/00000004_1580908166279.png
intrinsics: [307.853, 307.864, 204.473, 121.658]
floor:
  - [80, 160, 420, 238]
  - [80, 120, 274, 160]
  - [360, 118, 420, 160]
obstacles:
  - {name: clear tub, box: [276, 86, 354, 156]}
  - {name: storage boxes, box: [158, 0, 368, 118]}
  - {name: chair, box: [0, 0, 75, 210]}
  - {name: white board, box: [392, 55, 424, 112]}
  - {name: curtain, box: [320, 0, 392, 85]}
drops: []
