# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the cloud's colour
# (stairperc_0001_cloud.pcd, the same 512x424 pixel grid as the depth image). The floor plane is fitted to the floor
# boxes' depth points; an obstacle box's pixels more than bump_max_height above it are the obstacle (the treads
# 8.5 cm apart and their risers, above the lowest riser's foot). Ascending stairs: no drop in view.
name: stairs (Kinect v2)
mount: about 0.58 m up, 27 deg down (MANIFEST.md, the IMU)
frame: stairperc_0001_depth.png
intrinsics: [365, 365, 256, 212]
floor:
  - [10, 365, 430, 418]    # tiles in front of the first riser
  - [385, 175, 430, 345]   # tiles right of the staircase
obstacles:
  - {name: staircase, box: [0, 55, 375, 355]}
  - {name: bottles, box: [365, 90, 430, 150]}
  - {name: metal frame, box: [435, 150, 512, 424]}
drops: []
