#include "floor_features/common/angles.h"

#include <Eigen/Geometry>

#include <cmath>

namespace floor_features
{
double wrapAngle(double angle_rad)
{
  return std::atan2(std::sin(angle_rad), std::cos(angle_rad));
}

double angleBetweenVectors(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace floor_features
