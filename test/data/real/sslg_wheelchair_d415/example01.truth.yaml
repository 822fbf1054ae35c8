# Truth (README.md, Truth): the data set's own per-pixel labels (1 drivable, 2 obstacle on the ground). The floor
# plane is fitted to the label-1 pixels' points; a labelled obstacle's pixels more than bump_max_height above it
# are the obstacle. No drop in view (the unlabelled ground beside the path stands level with it or higher).
name: sslg plaza, bottle (D415, low)
mount: a wheelchair, LOW, about 0.35 m up, 3.5 deg down (MANIFEST.md)
frame: example01_depth_u16.png
intrinsics: [1367.665, 1367.665, 640, 360]
labels: example01_label.png
drops: []
