// floor_features/openni2_camera on OpenNI2's DummyDevice: idle without subscribers, real 16UC1 frames and a
// matching camera_info with them, idle again when they leave, and a clean unload while streaming.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletUnload.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <mutex>
#include <string>

namespace
{
// Spins until `done` holds or `timeout_s` passes.
bool spinUntil(const std::function<bool()>& done, double timeout_s)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && !done() && ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

class CameraDiagnostics
{
public:
  explicit CameraDiagnostics(ros::NodeHandle& nh)
    : sub_(nh.subscribe("/diagnostics", 20, &CameraDiagnostics::onDiagnostics, this))
  {
  }
  // Waits for a fresh camera status whose message contains `text`.
  bool waitForMessage(const std::string& text, double timeout_s)
  {
    message_.clear();
    return spinUntil([&] { return message_.find(text) != std::string::npos; }, timeout_s);
  }
  std::string last() const { return message_; }

private:
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& array)
  {
    for (const auto& status : array->status)
    {
      if (status.name.find("camera") != std::string::npos)
        message_ = std::to_string(status.level) + " " + status.message;
    }
  }
  std::string message_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber sub_;
};

std::uint16_t pixel(const sensor_msgs::Image& image, int u, int v)
{
  std::uint16_t value;
  std::memcpy(&value, &image.data[v * image.step + 2 * u], 2);
  return value;
}
}  // namespace

TEST(Openni2CameraDummy, StreamsOnlyWhileSubscribedAndUnloadsCleanly)
{
  ros::NodeHandle nh;
  CameraDiagnostics diagnostics(nh);
  // Opened, but no subscriber: the stream is off.
  ASSERT_TRUE(diagnostics.waitForMessage("idle (no subscribers)", 30.0)) << diagnostics.last();

  for (int round = 0; round < 2; ++round)
  {
    int images = 0;
    int infos = 0;
    sensor_msgs::Image::ConstPtr image;
    sensor_msgs::CameraInfo::ConstPtr info;
    ros::Subscriber image_sub = nh.subscribe<sensor_msgs::Image>("/depth/image_raw", 5,
                                                                 [&](const sensor_msgs::Image::ConstPtr& msg)
                                                                 {
                                                                   image = msg;
                                                                   ++images;
                                                                 });
    ros::Subscriber info_sub = nh.subscribe<sensor_msgs::CameraInfo>("/depth/camera_info", 5,
                                                                     [&](const sensor_msgs::CameraInfo::ConstPtr& msg)
                                                                     {
                                                                       info = msg;
                                                                       ++infos;
                                                                     });
    ASSERT_TRUE(spinUntil([&] { return images >= 10 && infos >= 10; }, 20.0))
        << round << ": " << images << " images, " << infos << " camera_infos";
    EXPECT_TRUE(diagnostics.waitForMessage("streaming", 5.0)) << diagnostics.last();

    EXPECT_EQ(image->encoding, sensor_msgs::image_encodings::TYPE_16UC1);
    EXPECT_EQ(image->width, 320u);
    EXPECT_EQ(image->height, 240u);
    EXPECT_EQ(image->step, 640u);
    EXPECT_EQ(image->header.frame_id, "dummy_depth_optical_frame");
    EXPECT_EQ(pixel(*image, 0, 0), 2000);  // the DummyDevice's row 0
    EXPECT_EQ(pixel(*image, 319, 0), 2000);
    EXPECT_EQ(info->width, 320u);
    EXPECT_EQ(info->height, 240u);
    EXPECT_EQ(info->header.frame_id, image->header.frame_id);
    EXPECT_GT(info->K[0], 100.0);
    EXPECT_LT(info->K[0], 1000.0);
    EXPECT_TRUE(spinUntil([&] { return image->header.stamp == info->header.stamp; }, 2.0))
        << "image and camera_info of one frame carry one stamp";

    image_sub.shutdown();
    info_sub.shutdown();
    EXPECT_TRUE(diagnostics.waitForMessage("idle (no subscribers)", 10.0)) << round << ": " << diagnostics.last();
  }

  // Unload while streaming: the destructor stops the SDK's threads before the driver goes.
  int images = 0;
  ros::Subscriber image_sub =
      nh.subscribe<sensor_msgs::Image>("/depth/image_raw", 5, [&](const sensor_msgs::Image::ConstPtr&) { ++images; });
  ASSERT_TRUE(spinUntil([&] { return images >= 3; }, 20.0));
  nodelet::NodeletUnload unload;
  unload.request.name = "/camera";
  ASSERT_TRUE(ros::service::call("/manager/unload_nodelet", unload));
  EXPECT_TRUE(unload.response.success);
  ros::WallDuration(1.0).sleep();
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call("/manager/list", list)) << "the manager died after unloading the camera";
  EXPECT_EQ(std::count(list.response.nodelets.begin(), list.response.nodelets.end(), "/camera"), 0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "openni2_camera_dummy_test");
  return RUN_ALL_TESTS();
}
