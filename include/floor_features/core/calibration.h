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

  // Beyond the thesis: refusal thresholds.
  std::size_t min_floor_points = 2000;  ///< floor points needed for a plane fit
  double min_inlier_fraction = 0.25;    ///< floor points / valid ROI points
  double max_rms_m = 0.015;             ///< rms of floor points to the plane [m]
  double min_height_m = 0.15;           ///< plausible camera heights [m]
  double max_height_m = 2.5;
  double min_pitch_rad = 0.087;  ///< 5 deg: plausible pitch range
  double max_pitch_rad = 1.484;  ///< 85 deg
  double max_abs_roll_rad = 0.524;  ///< 30 deg
  double max_angle_disagreement_rad = 0.087;  ///< step-3 estimate vs. plane fit (5 deg): a tread or a wall wins otherwise

  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The result of a calibration, good or refused.
struct CalibrationResult
{
  bool ok = false;
  std::string reason;  ///< why it was refused (empty when ok)

  Plane plane;             ///< n·p + d = 0, optical frame, d = height [m]
  double pitch_rad = 0.0;  ///< optical axis below the horizontal
  double roll_rad = 0.0;   ///< about the optical axis
  double height_m = 0.0;   ///< = plane.d
  double rms_m = 0.0;      ///< rms distance of the floor points to the plane [m]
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
  std::vector<Eigen::Vector3f> roi_points;    ///< data set 2 (valid ROI points)
  std::vector<Eigen::Vector3f> floor_points;  ///< data set 1 (selected floor points)
  Plane angle_height_plane;                   ///< plane 3: pitch estimate + height estimate, roll 0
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
  bool ok = false;       ///< a live floor was found and compared
  std::string reason;    ///< why not, when !ok
  double angle_rad = 0.0;        ///< between the stored and the live floor normals
  double height_offset_m = 0.0;  ///< live height - stored height
  double rms_m = 0.0;            ///< rms of the live floor points to the stored plane
};
DriftReport checkDrift(const Plane& stored, const OrganizedCloud& live,
                       const CalibrationParams& params = CalibrationParams());

/// rms distance [m] of points to a plane (NaN points skipped); NaN when there are none.
double rmsToPlane(const std::vector<Eigen::Vector3f>& points, const Plane& plane);

}  // namespace floor_features
