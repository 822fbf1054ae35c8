# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the colour frame (color/, the same
# 424x240 grid as the aligned depth). The floor plane is fitted to the floor boxes' points; an obstacle box's
# pixels more than bump_max_height above that plane are the obstacle. Carpet floor: no drop in view.
name: basement 2 (D4xx)
mount: about 0.8 m up, 20-32 deg down over the sequence (MANIFEST.md)
frame: ../depth/00000002_1580908154239.png
intrinsics: [307.853, 307.864, 204.473, 121.658]
floor:
  - [60, 185, 420, 238]
  - [60, 140, 250, 185]
  - [330, 150, 420, 185]
obstacles:
  - {name: storage boxes, box: [140, 20, 335, 135]}
  - {name: clear tub, box: [252, 102, 322, 184]}
  - {name: chair, box: [0, 0, 52, 200]}
  - {name: curtain, box: [295, 0, 375, 118]}
  - {name: white board, box: [365, 55, 424, 150]}
drops: []
