// Plane <-> pose: the chapter-4 rotation (yaw 0) in REP 103 axes, and the plane convention of common/plane.h.
#include "floor_features/common/plane.h"

#include <gtest/gtest.h>

#include <cmath>

namespace floor_features
{
namespace
{
constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(PoseTest, PitchRollRoundTrip)
{
  for (double pitch : { 5.0, 13.0, 30.0, 52.0, 70.0, 85.0 })
    for (double roll : { -20.0, -10.0, 0.0, 3.0, 10.0 })
    {
      const Plane plane = planeFromPose(1.2, pitch * kDeg, roll * kDeg);
      EXPECT_NEAR(plane.normal.norm(), 1.0, 1e-12);
      EXPECT_DOUBLE_EQ(plane.d, 1.2);
      EXPECT_NEAR(pitchFromPlane(plane), pitch * kDeg, 1e-9) << pitch << " " << roll;
      EXPECT_NEAR(rollFromPlane(plane), roll * kDeg, 1e-9) << pitch << " " << roll;
      // The normal points toward the camera: the origin is on its positive side.
      EXPECT_GT(plane.signedDistance(Eigen::Vector3d::Zero()), 0.0);
    }
}

TEST(PoseTest, RotationIsOrthonormalAndProper)
{
  for (double pitch : { 13.0, 40.0, 70.0 })
    for (double roll : { -10.0, 0.0, 10.0 })
    {
      const Eigen::Isometry3d t = baseFromCamera(planeFromPose(0.9, pitch * kDeg, roll * kDeg));
      const Eigen::Matrix3d r = t.linear();
      EXPECT_TRUE((r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    }
}

TEST(PoseTest, BaseXIsTheOpticalAxisOnTheFloorAndTheOriginBelowTheCamera)
{
  const double height = 0.75;
  for (double pitch : { 13.0, 46.0, 70.0 })
    for (double roll : { -10.0, 0.0, 6.0 })
    {
      const Plane plane = planeFromPose(height, pitch * kDeg, roll * kDeg);
      const Eigen::Isometry3d t = baseFromCamera(plane);
      // The optical axis in base: no y component, pointing forward and down by the pitch.
      const Eigen::Vector3d axis = t.linear() * Eigen::Vector3d::UnitZ();
      EXPECT_NEAR(axis.y(), 0.0, 1e-12);
      EXPECT_GT(axis.x(), 0.0);
      EXPECT_NEAR(std::atan2(-axis.z(), axis.x()), pitch * kDeg, 1e-9);
      // Camera centre straight above the origin at the height; floor points at z = 0; the normal is base z.
      EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(0, 0, height), 1e-12));
      EXPECT_TRUE((t.linear() * plane.normal).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
      const Eigen::Vector3d on_floor = -plane.d * plane.normal + Eigen::Vector3d(0.3, 0.0, 0.0).cross(plane.normal);
      EXPECT_NEAR(plane.signedDistance(on_floor), 0.0, 1e-12);
      EXPECT_NEAR((t * on_floor).z(), 0.0, 1e-12);
      // Roll: the camera's x axis tilts in base by the roll about the optical axis.
      const Eigen::Vector3d cam_x = t.linear() * Eigen::Vector3d::UnitX();
      EXPECT_NEAR(cam_x.y(), -std::cos(roll * kDeg), 1e-9);
    }
}

TEST(PoseTest, MountOffsetsShiftAndYaw)
{
  const Plane plane = planeFromPose(1.0, 40.0 * kDeg, 0.0);
  MountOffsets offsets;
  offsets.camera_x_m = 0.2;
  offsets.camera_y_m = -0.1;
  offsets.camera_yaw_rad = 90.0 * kDeg;
  const Eigen::Isometry3d t = baseFromCamera(plane, offsets);
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(0.2, -0.1, 1.0), 1e-12));
  const Eigen::Vector3d axis = t.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(axis.x(), 0.0, 1e-12);
  EXPECT_GT(axis.y(), 0.0);
}

TEST(PoseTest, FromCoefficientsNormalisesAndOrients)
{
  std::string error;
  // 2 * (0, 1, 0).p - 2 = 0 has the camera on the negative side: flipped to n = (0,-1,0), d = 1.
  const Plane plane = Plane::fromCoefficients(0.0, 2.0, 0.0, -2.0, &error);
  EXPECT_TRUE(error.empty());
  EXPECT_TRUE(plane.normal.isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_DOUBLE_EQ(plane.d, 1.0);
  Plane::fromCoefficients(0.0, 0.0, 0.0, 1.0, &error);
  EXPECT_FALSE(error.empty());
  Plane::fromCoefficients(std::nan(""), 1.0, 0.0, 1.0, &error);
  EXPECT_FALSE(error.empty());
}

TEST(PoseTest, StraightDownStillGivesAFrame)
{
  Plane plane;
  plane.normal = Eigen::Vector3d(0, 0, -1);
  plane.d = 1.0;
  const Eigen::Matrix3d r = baseFromCamera(plane).linear();
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(pitchFromPlane(plane), 90.0 * kDeg, 1e-12);
}

}  // namespace
}  // namespace floor_features
