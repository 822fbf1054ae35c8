// Floor calibration (thesis chapter 4 and appendix B, then beyond it): from depth frames of a mostly
// level floor, find the floor plane, hence the camera's pitch, roll and height.
#pragma once

#include "floor_features/common/depth_noise.h"
#include "floor_features/common/plane.h"
#include "floor_features/common/types.h"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace floor_features
{
/// How step 4 picks the floor among the height modes.
enum class FloorModeChoice
{
  kFullest,              ///< the thesis: one baseline, the fullest height bin (can pick a stair tread or a table top)
  kLowestWellPopulated,  ///< the lowest surface with a well-populated height mode whose plane agrees with step 3
  /// Any camera and mount (the default): planar surfaces from local normals over the whole image, the floor the
  /// one nearest the robot (the bottom of the view), judged against the noise measured on it.
  kNearestSurface,
};

/// Every constant of the method, with the thesis's value as default. SI units (angles in radians).
struct CalibrationParams
{
  // Step 1: region of interest, as fractions of the image (thesis: columns 1/4..3/4, rows 1/4..1). The thesis's
  // modes only; kNearestSurface looks at every pixel below the horizon of the plane it tests.
  double roi_col_begin = 0.25;
  double roi_col_end = 0.75;
  double roi_row_begin = 0.25;
  double roi_row_end = 1.0;
  // Step 2: slope between a pixel and the one `smooth_constant` rows above it (thesis: 100).
  int smooth_constant = 100;
  // Steps 2-3: angle histogram over 0..90 degrees.
  int angle_bins = 100;
  // Step 4: height histogram bin width [m].
  double height_bin_m = 0.01;

  // Beyond the thesis, step 4: which height mode is the floor. Everything horizontal the camera sees above
  // the floor (treads, box and table tops) stands on it, so the floor is the lowest horizontal surface
  // with a real population; the thesis's fullest bin is kept as kFullest.
  FloorModeChoice floor_mode = FloorModeChoice::kNearestSurface;
  double min_mode_fraction = 0.2;  ///< a height mode (3 bins) counts at this fraction of the fullest one

  // Beyond the thesis, after step 5: re-select the floor as the ROI points near the fitted plane and refit,
  // so that roll (which smears the pitch-only heights over many bins) and bin edges cannot bias the plane.
  int refine_iterations = 8;
  double refine_gate_sigmas = 3.0;   ///< inlier gate in sensor-noise sigmas
  double refine_min_gate_m = 0.012;  ///< the gate is never narrower [m]
  /// Depth noise model sigma(z) = range_noise_coeff * z^2 [m] (Kinect v1: 1.6e-3 plus disparity steps);
  /// sets the inlier gate and the weights (1/sigma^2) of the refined least-squares fit.
  double range_noise_coeff_per_m = 2.0e-3;
  double min_noise_sigma_m = 0.001;  ///< sensor sigma floor near the camera [m]

  // Beyond the thesis: the floor must be a surface, not an envelope. Pixels smooth_constant rows apart can
  // straddle several stair treads, so step 3 may return the staircase's incline; the plane it leads to runs
  // through the nosings, where the surface itself has another slope. A plane is accepted only when the median
  // short-baseline slope of its inliers agrees with it; otherwise steps 2-5 are retried with half the baseline.
  int verify_slope_rows = 10;                      ///< baseline of the local slope [rows]
  double max_local_slope_disagreement_rad = 0.14;  ///< 8 deg
  int min_smooth_constant = 12;                    ///< the retries stop below this baseline [rows]
  double parallel_tolerance_rad = 0.035;           ///< planes this close in tilt are parallel surfaces (2 deg)

  // kNearestSurface: surfaces from local normals, the floor nearest the robot, the noise measured on it.
  int normal_sample_columns = 160;             ///< local normals on a grid this many samples wide (any resolution)
  int dense_sample_columns = 320;              ///< the plane fits use the points on a grid this wide
  double normal_bin_rad = 0.035;               ///< bins of the pitch/roll histogram of the local normals (2 deg)
  int max_surfaces = 8;                        ///< planar surfaces tested per frame
  double surface_normal_tolerance_rad = 0.17;  ///< a sample belongs to a surface's height histogram within 10 deg
  /// Depths beyond this are left out [m]: no depth camera measures a floor there (a D4xx's far returns at the
  /// horizon, 20-60 m outdoors, lie "near" any floor plane, since the horizon's rays run along it).
  double max_range_m = 10.0;
  double block_gate_sigmas = 3.0;  ///< an image block whose mean residual exceeds this many of its sigmas is
                                   ///< not the floor (a ramp's start, a mat): it neither tilts nor lifts it
  double platform_margin_m = 0.3;  ///< a lower parallel surface seen this much nearer than the chosen one, or
                                   ///< less farther, is the floor around a box or table top [m]
  double max_normal_disagreement_rad = 0.087;  ///< mean local normal of the floor vs its plane (5 deg)
  double max_below_fraction = 0.75;            ///< points of the view below the floor (holes, a lower level), at most
  double below_margin_m = 0.05;                ///< a point this far below the floor (or 4 noise sigmas) is below it [m]
  /// A floor whose measured noise is beyond these is not one plane (real cameras, lens distortion included, stay
  /// well inside: Kinect v1 1.6e-3, D4xx 2-5e-3, an uncorrected Kinect v2 ~13e-3 1/m) [m], [1/m].
  double max_noise_a_m = 0.03;
  double max_noise_b_per_m = 0.025;
  double expected_height_m = 0.0;     ///< a saved calibration's height; > 0: a new floor must be near it [m]
  double max_height_change_m = 0.15;  ///< how near [m]

  // Beyond the thesis: refusal thresholds.
  std::size_t min_floor_points = 2000;  ///< floor points needed for a plane fit
  double min_inlier_fraction = 0.15;    ///< floor points / valid ROI points (points below its horizon)
  /// rms of the floor points to the plane [m]: a last bound. The floor is judged against the noise measured on
  /// it (max_noise_*): far floor seen at a grazing angle is noisy, and that is fine.
  double max_rms_m = 0.05;
  double min_height_m = 0.15;  ///< plausible camera heights [m]
  double max_height_m = 2.5;
  double min_pitch_rad = -0.087;    ///< -5 deg (a horizontal mount a little off): plausible pitch range
  double max_pitch_rad = 1.484;     ///< 85 deg
  double max_abs_roll_rad = 0.524;  ///< 30 deg
  double max_angle_disagreement_rad =
      0.087;  ///< step-3 estimate vs. plane fit (5 deg): a tread or a wall wins otherwise
  /// With gravity (FloorCalibrator::setGravity): the fitted floor normal may be this far from "up" (2 deg). A floor
  /// built level is within 1:48 (1.2 deg, the ADA's cross slope limit) and a consumer accelerometer at rest within
  /// about 0.5 deg after its factory calibration; 2 deg holds both and still refuses a 1:20 walkway (2.9 deg) and
  /// any ramp (from 3 deg): a robot calibrating on a ramp, or an IMU that is moving or not in the camera's frame.
  double max_gravity_disagreement_rad = 0.03491;

  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The result of a calibration, good or refused.
struct CalibrationResult
{
  bool ok = false;
  std::string reason;  ///< why it was refused (empty when ok)

  Plane plane;                   ///< n·p + d = 0, optical frame, d = height [m]
  double pitch_rad = 0.0;        ///< optical axis below the horizontal
  double roll_rad = 0.0;         ///< about the optical axis
  double height_m = 0.0;         ///< = plane.d
  double rms_m = 0.0;            ///< rms distance of the floor points to the plane [m]
  double inlier_fraction = 0.0;  ///< floor points / valid ROI points
  std::size_t floor_points = 0;
  std::size_t roi_points = 0;  ///< valid points in the ROI
  int frames = 0;              ///< frames accumulated

  // Intermediate estimates (appendix B steps 3 and 4), for reports and the thesis's table 4.
  double angle_estimate_rad = 0.0;
  double height_estimate_m = 0.0;

  double stamp_s = 0.0;  ///< when it was made (seconds since the epoch; 0 = unknown)

  DepthNoiseModel noise;         ///< measured from the floor (kNearestSurface), else the default
  double below_fraction = 0.0;   ///< points of the view below the floor plane
  double nearest_floor_m = 0.0;  ///< nearest floor point seen, horizontally from below the camera [m]

  // With gravity (FloorCalibrator::setGravity): pitch and roll from gravity, the height from the floor. `plane` is
  // then the plane normal to "up" through the fitted floor's point straight below the camera (refused: the fit);
  // rms_m, the noise model and the inliers stay those of the floor fit (the floor's own flatness).
  bool gravity_used = false;
  double gravity_angle_rad = 0.0;  ///< between the fitted floor normal and gravity's "up" (when gravity_used)
  Plane floor_fit_plane;           ///< the floor plane as fitted without gravity (when gravity_used)

  /// optical frame -> base_footprint (yaw 0; no mount offsets).
  Eigen::Isometry3d baseFromCamera(const MountOffsets& offsets = MountOffsets()) const
  {
    return floor_features::baseFromCamera(plane, offsets);
  }
};

/// Intermediate products of one frame, for tests and the report (thesis table 4: data sets 1 and 2).
struct CalibrationDiagnostics
{
  std::vector<Eigen::Vector3f> roi_points;           ///< data set 2 (valid ROI points)
  std::vector<Eigen::Vector3f> floor_points;         ///< data set 1 (selected floor points)
  Plane angle_height_plane;                          ///< plane 3: pitch estimate + height estimate, roll 0
  std::vector<Eigen::Vector3f> thesis_floor_points;  ///< step 4 as the thesis selects them (before refinement)
  Plane thesis_plane;  ///< step 5 as the thesis does it: least squares through thesis_floor_points
};

/// Accumulates frames and solves. Not thread-safe; one per calibration.
class FloorCalibrator
{
public:
  explicit FloorCalibrator(const CalibrationParams& params = CalibrationParams());

  /// Adds one frame. Returns false (and why) when the frame cannot be used (not organized, no ROI points).
  bool addFrame(const OrganizedCloud& cloud, std::string* why = nullptr);
  int frames() const;
  /// Clears the frames (not the gravity).
  void reset();

  /// Gravity for the solve: "up" as an accelerometer at rest reads it (the reaction to gravity), in the camera's
  /// optical frame, any scale (a level camera reads (0, -g, 0)). Pitch and roll then come from it, the height
  /// from the floor, and a floor more than max_gravity_disagreement_rad off it is refused.
  void setGravity(const Eigen::Vector3d& up_optical);
  void clearGravity();
  bool hasGravity() const { return has_gravity_; }

  /// The plane through the floor points of all frames added, with quality figures; refuses with a reason.
  CalibrationResult solve(CalibrationDiagnostics* diagnostics = nullptr) const;

private:
  CalibrationParams params_;
  std::vector<Eigen::Vector3f> floor_points_;
  std::vector<Eigen::Vector3f> roi_points_;
  std::vector<Eigen::Vector3f> thesis_points_;  ///< step-4 selections, for the diagnostics
  /// Pixels with their right and lower neighbours, a lattice over every frame, for the noise's correlation
  /// (DepthNoiseModel::correlation_px): judged floor or not once the plane is known.
  std::vector<std::array<Eigen::Vector3f, 3>> neighbour_triples_;
  std::vector<double> angle_estimates_rad_;
  std::vector<double> height_estimates_m_;
  std::vector<double> below_fractions_;
  std::vector<double> nearest_floors_m_;
  std::size_t roi_valid_points_ = 0;
  int frames_ = 0;
  std::string last_refusal_;
  bool has_gravity_ = false;
  Eigen::Vector3d gravity_up_optical_ = Eigen::Vector3d::Zero();
};

/// One frame, one calibration.
CalibrationResult calibrate(const OrganizedCloud& cloud, const CalibrationParams& params = CalibrationParams(),
                            CalibrationDiagnostics* diagnostics = nullptr);
/// One frame and gravity ("up" in the optical frame, any scale: FloorCalibrator::setGravity), one calibration.
CalibrationResult calibrateWithGravity(const OrganizedCloud& cloud, const Eigen::Vector3d& up_optical,
                                       const CalibrationParams& params = CalibrationParams(),
                                       CalibrationDiagnostics* diagnostics = nullptr);

/// How far a live frame's floor is from a stored calibration.
struct DriftReport
{
  bool ok = false;               ///< a live floor was found and compared
  std::string reason;            ///< why not, when !ok
  double angle_rad = 0.0;        ///< between the stored and the live floor normals
  double height_offset_m = 0.0;  ///< live height - stored height
  double rms_m = 0.0;            ///< rms of the live floor points to the stored plane
};
DriftReport checkDrift(const Plane& stored, const OrganizedCloud& live,
                       const CalibrationParams& params = CalibrationParams());

/// rms distance [m] of points to a plane (NaN points skipped); NaN when there are none.
double rmsToPlane(const std::vector<Eigen::Vector3f>& points, const Plane& plane);

/// Ordinary least-squares plane through the points (PCL), in the plane convention. False when degenerate.
bool fitPlane(const std::vector<Eigen::Vector3f>& points, Plane& plane);

/// The thesis's table 4: rms [m] of data set s (0: floor points, 1: all ROI points) to plane p (0: the result,
/// fitted to data set 1; 1: least squares through data set 2; 2: angle + height estimate, roll 0).
struct Table4
{
  double rms_m[3][2] = { { 0.0, 0.0 }, { 0.0, 0.0 }, { 0.0, 0.0 } };
  Plane planes[3];
};
Table4 thesisTable4(const CalibrationResult& result, const CalibrationDiagnostics& diagnostics);

}  // namespace floor_features
