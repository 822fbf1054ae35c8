# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the cloud's own colour and depth.
# The floor plane is fitted to the floor boxes' points; an obstacle box's pixels more than bump_max_height above
# that plane are the obstacle. No drop in view.
name: milk carton (Kinect v1)
mount: about 0.47 m up, 35 deg down (MANIFEST.md)
frame: pcl_milk_cartoon_all_small_clorox.pcd
floor:
  - [215, 250, 400, 460]   # carpet between the bottles, below the carton
  - [500, 270, 600, 460]   # carpet right of and below the bleach bottle
  - [520, 10, 600, 90]     # far carpet, right of the chair
  - [20, 60, 80, 130]      # far carpet, left
  - [20, 300, 95, 380]     # near carpet, left
obstacles:
  - {name: detergent bottle, box: [80, 130, 200, 300]}
  - {name: milk carton, box: [228, 62, 332, 235]}
  - {name: bleach bottle, box: [398, 62, 500, 262]}
  - {name: near bottle top, box: [30, 385, 210, 480]}
  - {name: chair castors, box: [140, 0, 320, 70]}
drops: []
