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
# The camera's depth noise measured on the floor: sigma_z(z) = noise_a + noise_b * z^2 [m] along the optical
# axis (noise_measured false: the Kinect v1 default of a file that lacks it). The classifier's noise tests use it.
bool noise_measured
float64 noise_a           # [m]
float64 noise_b           # [1/m]
float64 noise_quantisation  # depth step = q * z^2 where visible, else 0 [1/m]
float64 noise_correlation_px  # patch of pixels whose depth errors are correlated, 0: not measured [px]
string source             # "live" or the file it was loaded from
# Gravity (an IMU on the `imu` topic). gravity_up: "up" as the IMU read it at rest while the calibration's
# frames came in, unit, optical frame; zeros when no IMU was at rest then (or the calibration was loaded). With
# gravity_used, pitch and roll came from it and gravity_angle is the fitted floor's angle to it [rad].
float64[3] gravity_up
bool gravity_used
float64 gravity_angle
# Not empty: the calibration no longer describes the camera (e.g. "camera knocked: ..."); until it is redone the
# classifier's cells are unknown.
string fault
