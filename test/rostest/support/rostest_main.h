// Shared by the rostest nodes whose callbacks run beside the test body: gtest and ROS set up, an async spinner
// serving the subscriptions while the tests run, then a clean shutdown.
#pragma once

#include <gtest/gtest.h>
#include <ros/ros.h>

namespace floor_features
{
namespace test
{
/// The whole main() of such a node: returns RUN_ALL_TESTS()'s result.
inline int runRostestNode(int argc, char** argv, const char* node_name, int spinner_threads = 2)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node_name);
  ros::AsyncSpinner spinner(spinner_threads);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}

}  // namespace test
}  // namespace floor_features
