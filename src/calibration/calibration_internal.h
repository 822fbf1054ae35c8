// Shared by calibration.cpp (the thesis's steps, accumulation, refusals), calibration_fits.cpp (the plane fits and
// the noise measurement) and calibration_search.cpp (the floor search for any camera and mount). Not installed: the
// core's own plumbing.
#pragma once

#include "floor_features/calibration/calibration.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace floor_features
{
namespace calibration_detail
{
struct PlaneFit
{
  bool ok = false;
  Plane plane;
};

/// Steps 1-4 of one frame, and the plane found from them.
struct FrameResult
{
  bool ok = false;
  std::string reason;
  std::vector<Eigen::Vector3f> roi_points;     ///< valid points the floor could be among
  std::vector<Eigen::Vector3f> thesis_points;  ///< step 4's selection
  std::vector<Eigen::Vector3f> floor_points;   ///< after the refinement
  Plane thesis_plane;
  Plane plane;
  double angle_estimate_rad = 0.0;
  double height_estimate_m = 0.0;
  double below_fraction = 0.0;   ///< kNearestSurface: view points below the floor
  double nearest_floor_m = 0.0;  ///< kNearestSurface: nearest floor point, horizontally [m]
};

double median(std::vector<double> values);
/// An angle for a reason: "12.3 deg".
std::string degrees(double rad);
/// Orients a plane through `centroid` with normal `normal` to the convention (n toward the camera at the origin).
PlaneFit planeThrough(const Eigen::Vector3d& normal, const Eigen::Vector3d& centroid);
/// Ordinary least squares (PCL): the thesis's step 5.
PlaneFit fitPlaneLeastSquares(const std::vector<Eigen::Vector3f>& points);
/// The plane of weighted least squares from the points' sums about `shift`: the weights' sum, the weighted points'
/// sum and the sum of their weighted outer products.
PlaneFit planeFromSums(double w_sum, const Eigen::Vector3d& s1, const Eigen::Matrix3d& s2,
                       const Eigen::Vector3d& shift);
/// Least squares with a weight per point, weight(point) (1/sigma²): computed as the sums are taken, with no list of
/// them (the calibration's refinement fits thousands of points many times).
template <class WeightFn>
PlaneFit fitPlaneWeighted(const std::vector<Eigen::Vector3f>& points, WeightFn weight)
{
  if (points.size() < 3)
    return PlaneFit();
  // Shifted sums (first point as the origin) keep double precision.
  const Eigen::Vector3d shift = points.front().cast<double>();
  double w_sum = 0.0;
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3f& p : points)
  {
    const double w = weight(p);
    const Eigen::Vector3d q = p.cast<double>() - shift;
    w_sum += w;
    s1 += w * q;
    s2 += w * q * q.transpose();
  }
  return planeFromSums(w_sum, s1, s2, shift);
}

/// sigma of a point's distance to a plane at height d [m] from the depth noise along its ray: depth noise moves
/// a point along its ray, so far floor seen at a grazing angle moves little off its plane (sigma_z · d / z).
inline double perpendicularSigma(const DepthNoiseModel& noise, double z_m, double d_m, double min_sigma_m)
{
  const double s = noise.sigmaM(z_m) * d_m / std::max(z_m, 1e-3);
  return std::max(s, min_sigma_m);
}

/// The depth errors' correlation between neighbouring pixels, as DepthNoiseModel::correlation_px, from triples of a
/// pixel and its right and lower neighbours: those whose three points all lie within 3 sigmas (`noise`) of `plane`
/// count. 0 when fewer than 500 do.
double measureCorrelationPx(const std::vector<std::array<Eigen::Vector3f, 3>>& triples, const Plane& plane,
                            const DepthNoiseModel& noise, double min_sigma_m);

/// Measures sigma_z(z) = a + b·z² from points near `plane` (robust spread of their depth errors per range band).
/// False when the points span too little range to tell a from b; `model` then has b only (a = 0) when at least
/// one band is usable, else stays as it was.
/// `with_quantisation`: also the disparity step (the stored model); the refinement needs the spread only.
bool measureNoise(const std::vector<Eigen::Vector3f>& points, const Plane& plane, DepthNoiseModel& model,
                  bool with_quantisation = false);

/// kNearestSurface on the floor points of all frames: the noise-weighted plane, the noise measured on it, the
/// points within its gate.
bool fitFloorPoints(const std::vector<Eigen::Vector3f>& points, const CalibrationParams& params, Plane& plane,
                    DepthNoiseModel& noise, std::vector<Eigen::Vector3f>& inliers);

/// The floor near a known plane (the drift check): the surface refined from `start` on the frame's dense points.
/// False when it falls apart or holds fewer than min_floor_points.
bool refineFromPlane(const OrganizedCloud& cloud, const Plane& start, const CalibrationParams& params, Plane& plane,
                     std::vector<Eigen::Vector3f>& floor_points);

/// kNearestSurface on one frame (calibration_search.cpp).
FrameResult searchFloor(const OrganizedCloud& cloud, const CalibrationParams& params);

/// Gravity for a result whose plane is the floor fit (calibration_gravity.cpp): records the fit and its angle to
/// `up_optical`; when they agree within max_gravity_disagreement_rad, replaces the plane by the one normal to "up"
/// through the fitted floor straight below the camera and returns "", else keeps the fit and returns the refusal.
std::string applyGravity(const Eigen::Vector3d& up_optical, const CalibrationParams& params, CalibrationResult& result);

}  // namespace calibration_detail
}  // namespace floor_features
