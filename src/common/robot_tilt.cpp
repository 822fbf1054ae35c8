// The robot's tilt from gravity: see common/robot_tilt.h.
#include "floor_features/common/robot_tilt.h"

#include "floor_features/common/angles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floor_features
{
namespace
{
/// The shortest rotation taking base z to the direction `to`, as Eigen's Quaterniond::FromTwoVectors computes it.
/// That one solves the opposite case with a JacobiSVD, whose instantiation made most of this file's compile time;
/// from z, the opposite case's axis is simply x.
Eigen::Quaterniond rotationFromZ(const Eigen::Vector3d& to)
{
  const Eigen::Vector3d v1 = to.normalized();
  const double c = v1.z();
  if (c < -1.0 + Eigen::NumTraits<double>::dummy_precision())
    return Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);  // half a turn about x
  const double s = std::sqrt((1.0 + c) * 2.0);
  const double inverse_s = 1.0 / s;
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(v1);
  return Eigen::Quaterniond(s * 0.5, axis.x() * inverse_s, axis.y() * inverse_s, axis.z() * inverse_s);
}
}  // namespace

RobotTilt robotTilt(const Eigen::Isometry3d& base_from_camera, const Eigen::Vector3d& up_optical_now,
                    const Eigen::Vector3d& up_optical_reference)
{
  RobotTilt tilt;
  const Eigen::Matrix3d base_from_optical = base_from_camera.linear();
  if (!up_optical_now.allFinite() || !(up_optical_now.norm() > 0.0) || !up_optical_reference.allFinite() ||
      !base_from_optical.allFinite())
  {
    tilt.pitch_rad = tilt.roll_rad = tilt.angle_rad = std::numeric_limits<double>::quiet_NaN();
    return tilt;
  }
  Eigen::Vector3d up_base = (base_from_optical * up_optical_now).normalized();
  if (up_optical_reference.norm() > 0.0)
  {
    // On level floor the reading said `reference` where the truth was base z: the error is the rotation taking z
    // to it (its part about z itself cannot be seen, and moves "up" only to second order). Take it off.
    const Eigen::Vector3d reference_base = (base_from_optical * up_optical_reference).normalized();
    const Eigen::Quaterniond error = rotationFromZ(reference_base);
    up_base = (error.conjugate() * up_base).normalized();
  }
  // "Up" in base of a robot whose level_from_base is Ry(-pitch) Rx(roll): (sin p, cos p sin r, cos p cos r).
  tilt.pitch_rad = std::asin(std::max(-1.0, std::min(1.0, up_base.x())));
  tilt.roll_rad = std::atan2(up_base.y(), up_base.z());
  tilt.angle_rad = angleBetweenVectors(up_base, Eigen::Vector3d::UnitZ());
  tilt.level_from_base.linear() = (Eigen::AngleAxisd(-tilt.pitch_rad, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(tilt.roll_rad, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
  return tilt;
}

}  // namespace floor_features
