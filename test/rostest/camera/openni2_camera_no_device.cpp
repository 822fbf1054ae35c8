// The camera nodelet without a device reports it on /diagnostics (ERROR, "no device"), publishes no depth,
// and the depth topics are advertised (onInit finished without blocking).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <atomic>
#include <string>

namespace
{
bool topicAdvertised(const std::string& name)
{
  ros::master::V_TopicInfo topics;
  ros::master::getTopics(topics);
  for (const auto& topic : topics)
  {
    if (topic.name == name)
      return true;
  }
  return false;
}
}  // namespace

TEST(Openni2CameraNoDevice, ReportsMissingDeviceAndKeepsRunning)
{
  ros::NodeHandle nh;
  std::atomic<int> errors { 0 };
  std::string message;
  ros::Subscriber diagnostics =
      nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10,
                                                     [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array)
                                                     {
                                                       for (const auto& status : array->status)
                                                       {
                                                         if (status.name.find("camera") != std::string::npos &&
                                                             status.level == diagnostic_msgs::DiagnosticStatus::ERROR)
                                                         {
                                                           message = status.message;
                                                           ++errors;
                                                         }
                                                       }
                                                     });
  std::atomic<int> images { 0 };
  ros::Subscriber depth =
      nh.subscribe<sensor_msgs::Image>("/depth/image_raw", 1, [&](const sensor_msgs::Image::ConstPtr&) { ++images; });

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && errors < 2 && ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GE(errors.load(), 2) << "no repeated ERROR diagnostics from the camera nodelet";
  EXPECT_NE(message.find("no device"), std::string::npos) << message;
  EXPECT_NE(message.find("NO-SUCH-SERIAL-0000"), std::string::npos) << message;
  EXPECT_TRUE(topicAdvertised("/depth/image_raw"));
  EXPECT_TRUE(topicAdvertised("/depth/camera_info"));
  EXPECT_EQ(images.load(), 0);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "openni2_camera_no_device_test");
  return RUN_ALL_TESTS();
}
