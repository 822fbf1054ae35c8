// The classifier's input is the publisher's own object (pointer identity), read from both diagnostics, for
// three frames. The player publishes a frame every 2 s and both nodelets report at 1 Hz, so one frame's
// addresses are seen several times: a match counts only when the address differs from the last match's.
// Two frames in a row never share an address (the player holds a frame until the next one is made); a frame
// whose address an earlier one had is counted too few times, never too many.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <string>

namespace
{
std::string valueOf(const diagnostic_msgs::DiagnosticStatus& status, const std::string& key)
{
  for (const auto& kv : status.values)
  {
    if (kv.key == key)
      return kv.value;
  }
  return "";
}
}  // namespace

TEST(ZeroCopy, ClassifierGetsThePublishedObject)
{
  ros::NodeHandle nh;
  std::string published, received, last_match;
  int matches = 0, comparisons = 0, equal = 0;
  ros::Subscriber diagnostics = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 20,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array)
      {
        for (const auto& status : array->status)
        {
          if (status.name.find("scene player") != std::string::npos)
            published = valueOf(status, "last published address");
          if (status.name.find("classifier") != std::string::npos)
            received = valueOf(status, "last input address");
        }
        if (!published.empty() && published != "0" && !received.empty() && received != "0")
        {
          ++comparisons;
          equal += published == received ? 1 : 0;
          if (published == received && published != last_match)
          {
            ++matches;
            last_match = published;
          }
        }
      });
  // Someone must want the classifier's output, or it does not subscribe (lazy).
  int maps = 0;
  ros::Subscriber costmap = nh.subscribe<nav_msgs::OccupancyGrid>(
      "/camera/floor_classifier/costmap", 1, [&](const nav_msgs::OccupancyGrid::ConstPtr&) { ++maps; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() && matches < 3 && ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  EXPECT_GT(maps, 0) << "the classifier published nothing";
  EXPECT_GE(matches, 3) << "frames matched; " << comparisons << " comparisons, " << equal << " equal; last published "
                        << published << ", last received " << received;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "zero_copy_test");
  return RUN_ALL_TESTS();
}
