// What the calibration nodelet publishes (calibration_outputs.h): the mount transform, where an IMU's frame hangs,
// ~plane. A tf2 buffer filled by hand; no master needed.
#include "floor_features/ros/calibration_outputs.h"

#include <gtest/gtest.h>
#include <tf2_eigen/tf2_eigen.h>

namespace floor_features
{
namespace
{
geometry_msgs::TransformStamped edge(const std::string& parent, const std::string& child, const Eigen::Isometry3d& pose)
{
  geometry_msgs::TransformStamped t = tf2::eigenToTransform(pose);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  return t;
}

/// A driver's tree: camera_link -> camera_depth_optical_frame (the optical rotation), camera_link -> camera_imu.
void addCameraTree(tf2_ros::Buffer& tf)
{
  Eigen::Isometry3d link_from_optical = Eigen::Isometry3d::Identity();
  link_from_optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z forward = link x
  link_from_optical.translation() = Eigen::Vector3d(0.0, -0.02, 0.0);
  tf.setTransform(edge("camera_link", "camera_depth_optical_frame", link_from_optical), "test", true);
  tf.setTransform(edge("camera_link", "camera_imu", Eigen::Isometry3d::Identity()), "test", true);
}

Eigen::Isometry3d baseFromOptical()
{
  CalibrationResult calibration;
  calibration.plane.normal = Eigen::Vector3d(0.0, -0.766044443118978, -0.642787609686539);
  calibration.plane.d = 1.0;
  return calibration.baseFromCamera();
}

TEST(MountTransform, AttachesTheCameraFrameWhenItHasNoParent)
{
  tf2_ros::Buffer tf;
  geometry_msgs::TransformStamped transform;
  std::string why;
  // No parent known yet, still within the wait: try again later.
  EXPECT_EQ(
      mountTransform(tf, baseFromOptical(), "base_footprint", "camera_depth_optical_frame", "", true, transform, &why),
      MountTransform::kWait);
  ASSERT_EQ(
      mountTransform(tf, baseFromOptical(), "base_footprint", "camera_depth_optical_frame", "", false, transform, &why),
      MountTransform::kReady);
  EXPECT_EQ(transform.header.frame_id, "base_footprint");
  EXPECT_EQ(transform.child_frame_id, "camera_depth_optical_frame");
  EXPECT_TRUE(tf2::transformToEigen(transform).isApprox(baseFromOptical(), 1e-9));
}

TEST(MountTransform, AttachesTheParentSoTheTreeStaysATree)
{
  tf2_ros::Buffer tf;
  addCameraTree(tf);
  geometry_msgs::TransformStamped transform;
  std::string why;
  ASSERT_EQ(
      mountTransform(tf, baseFromOptical(), "base_footprint", "camera_depth_optical_frame", "", true, transform, &why),
      MountTransform::kReady)
      << why;
  EXPECT_EQ(transform.child_frame_id, "camera_link");
  // base -> link composed with the driver's link -> optical is the calibration.
  const Eigen::Isometry3d link_from_optical =
      tf2::transformToEigen(tf.lookupTransform("camera_link", "camera_depth_optical_frame", ros::Time(0)));
  EXPECT_TRUE((tf2::transformToEigen(transform) * link_from_optical).isApprox(baseFromOptical(), 1e-9));
  // A parent named but not connected: an error that says which.
  EXPECT_EQ(mountTransform(tf, baseFromOptical(), "base_footprint", "camera_depth_optical_frame", "camera_mount", false,
                           transform, &why),
            MountTransform::kError);
  EXPECT_NE(why.find("camera_mount"), std::string::npos) << why;
}

TEST(FrameOnCamera, TheCamerasImuButNotTheRobots)
{
  tf2_ros::Buffer tf;
  addCameraTree(tf);
  tf.setTransform(edge("base_footprint", "camera_link", Eigen::Isometry3d::Identity()), "test", true);
  tf.setTransform(edge("base_footprint", "base_link", Eigen::Isometry3d::Identity()), "test", true);
  tf.setTransform(edge("base_link", "imu_link", Eigen::Isometry3d::Identity()), "test", true);
  const std::string optical = "camera_depth_optical_frame";
  EXPECT_TRUE(frameOnCamera(tf, optical, optical, "base_footprint"));
  EXPECT_TRUE(frameOnCamera(tf, "", optical, "base_footprint"));  // no frame: taken as the camera's own
  EXPECT_TRUE(frameOnCamera(tf, "camera_imu", optical, "base_footprint"));
  EXPECT_FALSE(frameOnCamera(tf, "imu_link", optical, "base_footprint"));
  EXPECT_FALSE(frameOnCamera(tf, "base_footprint", optical, "base_footprint"));
  EXPECT_FALSE(frameOnCamera(tf, "unknown_frame", optical, "base_footprint"));
}

TEST(FloorPlaneMessage, CarriesTheCalibrationGravityAndFault)
{
  CalibrationResult calibration;
  calibration.plane.normal = Eigen::Vector3d(0.0, -0.766, -0.643).normalized();
  calibration.plane.d = 1.02;
  calibration.pitch_rad = 0.698;
  calibration.height_m = 1.02;
  calibration.frames = 7;
  calibration.stamp_s = 1234.5;
  calibration.noise.measured = true;
  calibration.noise.b_per_m = 0.0016;
  calibration.gravity_used = true;
  calibration.gravity_angle_rad = 0.004;
  const FloorPlanePtr plane = floorPlaneMessage(calibration, "live", Eigen::Vector3d(0.0, -0.77, -0.64), "knocked",
                                                "camera_depth_optical_frame", ros::Time(99.0));
  EXPECT_EQ(plane->header.frame_id, "camera_depth_optical_frame");
  EXPECT_EQ(plane->header.stamp, ros::Time(99.0));
  EXPECT_DOUBLE_EQ(plane->plane[3], 1.02);
  EXPECT_DOUBLE_EQ(plane->plane[1], calibration.plane.normal.y());
  EXPECT_EQ(plane->frames, 7);
  EXPECT_EQ(plane->calibrated, ros::Time(1234.5));
  EXPECT_TRUE(plane->noise_measured);
  EXPECT_DOUBLE_EQ(plane->noise_b, 0.0016);
  EXPECT_TRUE(plane->gravity_used);
  EXPECT_DOUBLE_EQ(plane->gravity_angle, 0.004);
  EXPECT_DOUBLE_EQ(plane->gravity_up[2], -0.64);
  EXPECT_EQ(plane->fault, "knocked");
  EXPECT_EQ(plane->source, "live");
}

TEST(CalibrationOutputs, NoiseModelRoundTripsThroughThePlaneMessage)
{
  DepthNoiseModel noise;
  noise.measured = true;
  noise.a_m = 0.0012;
  noise.b_per_m = 2.3e-3;
  noise.quantisation_per_m = 1.1e-3;
  noise.correlation_px = 7.5;
  FloorPlane plane;
  noiseToMessage(noise, plane);
  const DepthNoiseModel back = noiseFromMessage(plane);
  EXPECT_TRUE(back.measured);
  EXPECT_DOUBLE_EQ(back.a_m, noise.a_m);
  EXPECT_DOUBLE_EQ(back.b_per_m, noise.b_per_m);
  EXPECT_DOUBLE_EQ(back.quantisation_per_m, noise.quantisation_per_m);
  EXPECT_DOUBLE_EQ(back.correlation_px, noise.correlation_px);
  // What the message does not carry is the model's default: the range and samples of the fit, the texture holes.
  EXPECT_EQ(back.samples, 0u);
  EXPECT_DOUBLE_EQ(back.texture_hole_max_m, 0.0);
}

}  // namespace
}  // namespace floor_features
