// floor_features/scene_player playing a drive (see scene_player_drive.test): tf odom -> base_footprint at every
// image's stamp is the scene's odometry at that frame's time, and a still scene publishes no tf.
#include "floor_features/sim/simulator.h"
#include "support/wait_for.h"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <mutex>
#include <string>
#include <vector>

namespace
{
constexpr double kRateHz = 10.0;  // scene_player_drive.test

struct Stamped
{
  std::uint32_t seq;
  ros::Time stamp;
};

TEST(ScenePlayerDrive, TfFollowsTheTrajectoryWithTheConfiguredDriftAndHoldsTheEnd)
{
  floor_features::Scene scene;
  std::string error;
  ASSERT_TRUE(floor_features::loadSceneFile(
      std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/drives/level_floor_drive.yaml", scene, &error))
      << error;
  scene.odometry.drift_per_m = 0.1;  // as the launch file's ~odometry_drift_per_m
  const int frames = static_cast<int>(std::floor(floor_features::trajectoryDuration(scene) * kRateHz + 1e-9)) + 1;

  ros::NodeHandle nh;
  tf2_ros::Buffer buffer(ros::Duration(60.0));
  tf2_ros::TransformListener listener(buffer, nh);
  std::mutex mutex;
  std::vector<Stamped> images;
  std::vector<std::string> child_frames;
  ros::Subscriber image_sub =
      nh.subscribe<sensor_msgs::Image>("drive/depth/image_raw", 100,
                                       [&](const sensor_msgs::ImageConstPtr& image)
                                       {
                                         std::lock_guard<std::mutex> lock(mutex);
                                         images.push_back({ image->header.seq, image->header.stamp });
                                       });
  ros::Subscriber tf_sub = nh.subscribe<tf2_msgs::TFMessage>("/tf", 100,
                                                             [&](const tf2_msgs::TFMessageConstPtr& tf)
                                                             {
                                                               std::lock_guard<std::mutex> lock(mutex);
                                                               for (const auto& t : tf->transforms)
                                                                 child_frames.push_back(t.child_frame_id);
                                                             });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // The whole drive and a second held at its end.
  const std::size_t wanted = static_cast<std::size_t>(frames) + 10;
  ASSERT_TRUE(floor_features::test::waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(mutex);
        return images.size() >= wanted;
      },
      90.0))
      << "images of the drive";
  ros::WallDuration(0.3).sleep();  // the last tf in the buffer

  std::lock_guard<std::mutex> lock(mutex);
  // Which frame each image is: the one whose pose the tf at its stamp carries, exactly (the drive's poses are
  // 5.5 cm apart). roscpp numbers the messages itself, so header.seq cannot tell.
  std::vector<floor_features::PlanarPose> poses;
  for (int i = 0; i < frames; ++i)
    poses.push_back(floor_features::reportedOdometry(scene, i / kRateHz));
  int checked = 0;
  int last_index = -1;
  for (const Stamped& image : images)
  {
    geometry_msgs::TransformStamped transform;
    try
    {
      transform = buffer.lookupTransform("drive_odom", "drive_base", image.stamp);
    }
    catch (const tf2::TransformException& e)
    {
      ADD_FAILURE() << "no tf at image " << image.seq << ": " << e.what();
      continue;
    }
    int index = -1;
    for (int i = 0; i < frames; ++i)
      if (std::abs(transform.transform.translation.x - poses[i].x_m) < 1e-6)
        index = i;
    EXPECT_GE(index, 0) << "image " << image.seq << ": x " << transform.transform.translation.x
                        << " m is no frame's odometry";
    // One frame after the other, none skipped; without ~loop the last one is held.
    if (last_index >= 0)
      EXPECT_EQ(index, std::min(last_index + 1, frames - 1)) << "image " << image.seq;
    else
      EXPECT_LE(index, 5) << "the first images come from the start of the drive";
    last_index = index;
    EXPECT_NEAR(transform.transform.translation.y, 0.0, 1e-9);
    EXPECT_NEAR(2.0 * std::atan2(transform.transform.rotation.z, transform.transform.rotation.w), 0.0, 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, static_cast<int>(wanted));
  // The drift shows: 1.5 m driven, reported 1.65 m at the end.
  EXPECT_NEAR(floor_features::reportedOdometry(scene, 3.0).x_m, 1.65, 1e-9);
  EXPECT_NEAR(buffer.lookupTransform("drive_odom", "drive_base", images.back().stamp).transform.translation.x, 1.65,
              1e-6);
  // The still scene's player publishes no tf (its defaults would be odom -> base_footprint).
  for (const std::string& child : child_frames)
    EXPECT_EQ(child, "drive_base");
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "scene_player_drive_test");
  return RUN_ALL_TESTS();
}
