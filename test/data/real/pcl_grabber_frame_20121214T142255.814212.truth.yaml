# Hand-made truth (README.md, Truth): pixel boxes [u0, v0, u1, v1) picked on the frame's colour (the PCD) and its
# depth. The floor plane is fitted to the floor boxes' points (carpet tile near, the concrete 4-5 mm lower behind);
# an obstacle box's pixels more than bump_max_height above that plane are the obstacle. No drop in view.
name: grabber (Kinect v1)
mount: about 0.72 m up, 46 deg down (MANIFEST.md)
frame: pcl_grabber_frame_20121214T142255.814212_depth.tiff
intrinsics: [525, 525, 320, 240]
floor:
  - [20, 330, 600, 470]    # carpet tile, near
  - [20, 60, 235, 135]     # concrete, far left
  - [390, 60, 435, 135]    # concrete, between the chair and the cardboard box
  - [20, 150, 125, 320]    # carpet, left of the laptop
  - [515, 170, 570, 330]   # carpet, right of the small box
obstacles:
  - {name: laptop, box: [128, 140, 382, 322]}
  - {name: small box, box: [370, 176, 508, 315]}
  - {name: cardboard box, box: [438, 0, 595, 152]}
  - {name: chair base, box: [238, 0, 388, 55]}
  - {name: blue panel, box: [572, 55, 640, 235]}
  - {name: cable, box: [585, 245, 640, 300]}
drops: []
