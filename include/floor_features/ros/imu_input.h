// The optional IMU of a nodelet: subscribes `imu` (sensor_msgs/Imu, in any frame with tf to the
// camera's optical frame), rotates each sample into the optical frame and feeds a GravityEstimator, under its own
// lock (the IMU's callbacks run beside the depth callbacks). Without a publisher on `imu` nothing changes.
#pragma once

#include "floor_features/imu/gravity_estimator.h"

#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/buffer.h>
#include <Eigen/Geometry>

#include <mutex>
#include <string>

namespace floor_features
{
class ImuInput
{
public:
  /// What the nodelet reads of the IMU at one moment.
  struct State
  {
    bool received = false;  ///< a usable sample ever arrived
    bool fresh = false;     ///< and the last is younger than imu_timeout_s
    bool at_rest = false;
    bool settling = false;                         ///< fresh, but too few samples yet to tell rest (no sign of motion)
    Eigen::Vector3d up = Eigen::Vector3d::Zero();  ///< low-passed, unit, optical frame (zero: none)
    Eigen::Vector3d rest_up = Eigen::Vector3d::Zero();  ///< the rest window's mean (meaningful when at_rest)
    std::string not_at_rest;                            ///< why not at rest (empty when at rest)
    std::string last_error;  ///< the last sample refused, and why (no tf to the camera, not gravity, ...)
    std::string frame_id;    ///< the IMU's frame
  };

  /// Subscribes `nh`'s "imu". Bad `params` are said (ROS_ERROR) and the defaults used. `tf` outlives this.
  void start(ros::NodeHandle& nh, const GravityEstimatorParams& params, const tf2_ros::Buffer* tf);
  void shutdown() { sub_.shutdown(); }
  /// The camera's optical frame (known from the first depth frame); until then samples wait (are refused).
  void setCameraFrame(const std::string& frame);
  State state(const ros::Time& now) const;
  const std::string& topic() const { return topic_; }

private:
  void onImu(const sensor_msgs::Imu::ConstPtr& imu);

  ros::Subscriber sub_;
  std::string topic_;
  const tf2_ros::Buffer* tf_ = nullptr;
  mutable std::mutex mutex_;
  GravityEstimator estimator_;
  std::string camera_frame_;
  std::string cached_frame_;  // the IMU frame optical_from_imu_ is for
  Eigen::Quaterniond optical_from_imu_ = Eigen::Quaterniond::Identity();
  ros::WallTime cached_at_;
  std::string last_error_;
  std::string frame_id_;
};

}  // namespace floor_features
