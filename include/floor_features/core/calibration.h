// Floor calibration (thesis chapter 4 and appendix B, then beyond it): from depth frames of a mostly
// level floor, find the floor plane, hence the camera's pitch, roll and height.
#pragma once

#include "floor_features/core/pose.h"
#include "floor_features/core/types.h"

#include <Eigen/Geometry>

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
};

/// Every constant of the method, with the thesis's value as default. SI units (angles in radians).
struct CalibrationParams
{
  // Step 1: region of interest, as fractions of the image (thesis: columns 1/4..3/4, rows 1/4..1).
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
  FloorModeChoice floor_mode = FloorModeChoice::kLowestWellPopulated;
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

  // Beyond the thesis: refusal thresholds.
  std::size_t min_floor_points = 2000;  ///< floor points needed for a plane fit
  double min_inlier_fraction = 0.25;    ///< floor points / valid ROI points
  double max_rms_m = 0.015;             ///< rms of floor points to the plane [m]
  double min_height_m = 0.15;           ///< plausible camera heights [m]
  double max_height_m = 2.5;
  double min_pitch_rad = 0.087;     ///< 5 deg: plausible pitch range
  double max_pitch_rad = 1.484;     ///< 85 deg
  double max_abs_roll_rad = 0.524;  ///< 30 deg
  double max_angle_disagreement_rad =
      0.087;  ///< step-3 estimate vs. plane fit (5 deg): a tread or a wall wins otherwise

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
  void reset();

  /// The plane through the floor points of all frames added, with quality figures; refuses with a reason.
  CalibrationResult solve(CalibrationDiagnostics* diagnostics = nullptr) const;

private:
  CalibrationParams params_;
  std::vector<Eigen::Vector3f> floor_points_;
  std::vector<Eigen::Vector3f> roi_points_;
  std::vector<Eigen::Vector3f> thesis_points_;  ///< step-4 selections, for the diagnostics
  std::vector<double> angle_estimates_rad_;
  std::vector<double> height_estimates_m_;
  std::size_t roi_valid_points_ = 0;
  int frames_ = 0;
  std::string last_refusal_;
};

/// One frame, one calibration.
CalibrationResult calibrate(const OrganizedCloud& cloud, const CalibrationParams& params = CalibrationParams(),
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
