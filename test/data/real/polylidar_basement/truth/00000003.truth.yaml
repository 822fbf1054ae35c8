# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the colour frame (color/, the same
# 424x240 grid as the aligned depth). The floor plane is fitted to the floor boxes' points; an obstacle box's
# pixels more than bump_max_height above that plane are the obstacle. Carpet floor: no drop in view.
name: basement 3 (D4xx)
mount: about 0.8 m up, 20-32 deg down over the sequence (MANIFEST.md)
frame: ../depth/00000003_1580908154939.png
intrinsics: [307.853, 307.864, 204.473, 121.658]
floor:
  - [60, 135, 420, 238]
  - [60, 82, 250, 135]
  - [330, 100, 420, 135]
obstacles:
  - {name: clear tub, box: [252, 60, 322, 132]}
  - {name: storage boxes, box: [138, 0, 342, 80]}
  - {name: chair, box: [0, 0, 52, 195]}
  - {name: white board, box: [365, 0, 424, 98]}
drops: []
