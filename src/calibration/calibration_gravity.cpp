// Calibration with gravity: pitch and roll from an accelerometer at rest, the height from the floor, the
// two cross-checked.
#include "floor_features/common/angles.h"

#include "calibration_internal.h"

#include <cmath>
#include <sstream>

namespace floor_features
{
namespace calibration_detail
{
std::string applyGravity(const Eigen::Vector3d& up_optical, const CalibrationParams& params, CalibrationResult& result)
{
  result.gravity_used = true;
  result.floor_fit_plane = result.plane;
  if (!up_optical.allFinite() || !(up_optical.norm() > 0.0))
    return "the gravity vector is zero or not finite: give 'up' as an accelerometer at rest reads it";
  const Eigen::Vector3d up = up_optical.normalized();
  result.gravity_angle_rad = angleBetweenVectors(result.plane.normal, up);
  // The fitted floor straight below the camera along gravity: d / cos(angle) from the camera. Within the 2 deg
  // the check allows that is the fit's height to 0.06 %, where a plane through the floor points' centroid would
  // move by the centroid's distance times the angle (35 mm at 1 deg, 2 m away).
  const double cos_angle = result.plane.normal.dot(up);
  if (result.gravity_angle_rad <= params.max_gravity_disagreement_rad)
  {
    result.plane.normal = up;
    result.plane.d = result.floor_fit_plane.d / cos_angle;
    return std::string();
  }
  std::ostringstream why;
  why << "the floor plane is " << degrees(result.gravity_angle_rad) << " off gravity (allowed "
      << degrees(params.max_gravity_disagreement_rad) << "): ";
  if (cos_angle < 0.0)
    why << "is the gravity vector 'down'? An accelerometer at rest reads 'up' (a level camera: 0,-9.8,0); ";
  why << "the floor in view is not level (a ramp, a cross slope?) or the IMU is not at rest or not in the camera's "
         "optical frame; recalibrate on level floor, or without gravity";
  return why.str();
}

}  // namespace calibration_detail
}  // namespace floor_features
