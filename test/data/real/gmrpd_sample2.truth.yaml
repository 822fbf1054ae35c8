# Truth (README.md, Truth): the data set's own per-pixel labels (1 drivable floor, 2 obstacle on the floor) and
# hand-made drop boxes [u0, v0, u1, v1) over the drain and the road left of the kerb, picked on the colour image
# (gmrpd_sample2_rgb.png in the source) and the depth: those pixels lie 8-20 cm below the sidewalk's plane, a kerb
# drop. The floor plane is fitted to the label-1 pixels' points; a drop box's pixels more than drop_min_depth_m
# below it are the drop, a labelled obstacle's more than bump_max_height above it the obstacle.
name: gmrpd sidewalk (D415)
mount: a wheelchair, about 0.52 m up, 6 deg down (MANIFEST.md)
frame: gmrpd_sample2_depth_u16.png
# Intrinsics (README.md, Truth): the SSLG frames' (the same wheelchair's D415, the same paper's data set, 1280x720
# aligned alike): 1367.665 x 2/3, cx, cy the image centre; checked on this frame's 200 x 100 mm pavers.
intrinsics: [911.777, 911.777, 640, 360]
labels: gmrpd_sample2_label.png
drops:
  - {name: drain and road beyond the kerb, box: [60, 300, 470, 330]}
  - {name: drain and road beyond the kerb, box: [60, 330, 400, 370]}
  - {name: drain and road beyond the kerb, box: [60, 370, 300, 410]}
  - {name: drain and road beyond the kerb, box: [60, 410, 230, 440]}
drop_min_depth_m: 0.05
