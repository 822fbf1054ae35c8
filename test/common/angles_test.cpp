// geometry.h: the one angle between vectors.
#include "floor_features/common/angles.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace floor_features
{
namespace
{
TEST(AngleBetweenVectors, AccurateAtSmallAngles)
{
  const Eigen::Vector3d up(0.0, -0.766, -0.643);
  const Eigen::Vector3d tilted = Eigen::AngleAxisd(1e-6, Eigen::Vector3d::UnitX()) * up;
  EXPECT_NEAR(angleBetweenVectors(up, tilted), 1e-6, 1e-9);
  EXPECT_NEAR(angleBetweenVectors(up * 9.8, tilted), 1e-6, 1e-9);  // any scale
  EXPECT_NEAR(angleBetweenVectors(up, -up), M_PI, 1e-9);
}

TEST(AngleBetweenVectors, RightAnglesAndNoAngle)
{
  EXPECT_NEAR(angleBetweenVectors(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()), M_PI / 2.0, 1e-12);
  EXPECT_NEAR(angleBetweenVectors(Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX()), M_PI / 2.0, 1e-12);
  EXPECT_EQ(angleBetweenVectors(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()), 0.0);
  // A unit vector a hair off another: acos(dot) would read 0 here (the dot rounds to 1).
  const Eigen::Vector3d a = Eigen::Vector3d(1.0, 1e-9, 0.0).normalized();
  EXPECT_NEAR(angleBetweenVectors(Eigen::Vector3d::UnitX(), a), 1e-9, 1e-15);
}

}  // namespace
}  // namespace floor_features
