# The floor found by floor_features/floor_calibration, in the camera's optical frame (header.frame_id).
# Plane n.p + d = 0 with |n| = 1 and n pointing from the floor toward the camera, so d is the camera
# height above the floor [m]. Angles in radians.
Header header
float64[4] plane          # a, b, c, d
float64 pitch             # optical axis below the horizontal [rad]
float64 roll              # about the optical axis [rad]
float64 height            # = d [m]
float64 rms               # rms of the floor points to the plane [m]
float64 inlier_fraction   # floor points / valid points in the region of interest
uint32 floor_points
int32 frames              # frames accumulated
time calibrated           # when the calibration was made
string source             # "live" or the file it was loaded from
