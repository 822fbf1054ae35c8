// Shared by the rostest nodes: poll a condition on wall time (the nodes under test may run a sim clock).
#pragma once

#include <ros/ros.h>

#include <functional>

namespace floor_features
{
namespace test
{
/// True as soon as `condition` holds, false when `timeout_s` passes (or ROS shuts down) first.
inline bool waitFor(const std::function<bool()>& condition, double timeout_s, double poll_s = 0.02)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline)
  {
    if (condition())
      return true;
    ros::WallDuration(poll_s).sleep();
  }
  return condition();
}

}  // namespace test
}  // namespace floor_features
