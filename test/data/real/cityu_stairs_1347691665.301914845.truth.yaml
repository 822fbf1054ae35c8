# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the cloud's rows, from its points seen
# from 50 deg down: rows 162-233 are the lower tread (level, 0.64 m below the camera, 0.20-0.38 m ahead), rows
# 126-162 the riser (0.17 m), rows 42-120 the next tread, rows 0-42 the next riser. The floor is the lower tread; the
# obstacle box's pixels more than bump_max_height above it are the obstacle. Ascending stairs: no drop in view.
name: stairs close-up (OpenNI)
mount: about 0.65 m above the lower tread, 50 deg down (MANIFEST.md)
frame: cityu_stairs_1347691665.301914845.pcd
floor:
  - [5, 168, 300, 232]     # the lower tread
obstacles:
  - {name: risers and upper tread, box: [5, 5, 300, 158]}
drops: []
