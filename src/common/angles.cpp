#include "floor_features/common/angles.h"

#include <Eigen/Geometry>

#include <cmath>

namespace floor_features
{
double angleBetweenVectors(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace floor_features
