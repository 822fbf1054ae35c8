# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the colour frame (color/, the same
# 424x240 grid as the aligned depth). The floor plane is fitted to the floor boxes' points; an obstacle box's
# pixels more than bump_max_height above that plane are the obstacle. Carpet floor: no drop in view.
name: basement 5 (D4xx)
mount: about 0.8 m up, 20-32 deg down over the sequence (MANIFEST.md)
frame: ../depth/00000005_1580908170414.png
intrinsics: [307.853, 307.864, 204.473, 121.658]
floor:
  - [60, 207, 420, 238]
  - [60, 148, 256, 207]
  - [340, 154, 420, 207]
obstacles:
  - {name: clear tub, box: [256, 120, 338, 206]}
  - {name: storage boxes, box: [146, 18, 352, 146]}
  - {name: chair, box: [0, 0, 52, 240]}
  - {name: white board, box: [372, 80, 424, 152]}
drops: []
