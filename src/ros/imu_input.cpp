#include "floor_features/ros/imu_input.h"

#include <tf2_eigen/tf2_eigen.h>

#include <stdexcept>

namespace floor_features
{
namespace
{
// How long a looked-up IMU -> optical rotation is used before it is looked up again [s]: the IMU is mounted
// rigidly, but a base-mounted one reaches the camera through the calibration, which a recalibration changes.
constexpr double kRotationCacheS = 1.0;
}  // namespace

void ImuInput::start(ros::NodeHandle& nh, const GravityEstimatorParams& params, const tf2_ros::Buffer* tf)
{
  try
  {
    estimator_.setParams(params);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR("%s: bad IMU parameters (%s); using the defaults", nh.getNamespace().c_str(), e.what());
  }
  tf_ = tf;
  // Small messages at up to 400 Hz: a queue of a tenth of a second, so a busy moment drops none.
  sub_ = nh.subscribe("imu", 40, &ImuInput::onImu, this);
  topic_ = sub_.getTopic();
}

void ImuInput::setCameraFrame(const std::string& frame)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (frame != camera_frame_)
  {
    camera_frame_ = frame;
    cached_frame_.clear();
  }
}

void ImuInput::onImu(const sensor_msgs::Imu::ConstPtr& imu)
{
  std::lock_guard<std::mutex> lock(mutex_);
  frame_id_ = imu->header.frame_id;
  if (camera_frame_.empty())
  {
    last_error_ = "waiting for the camera's first frame (its optical frame)";
    return;
  }
  const ros::WallTime now = ros::WallTime::now();
  if (imu->header.frame_id != cached_frame_ || (now - cached_at_).toSec() > kRotationCacheS)
  {
    if (imu->header.frame_id.empty() || imu->header.frame_id == camera_frame_)
      optical_from_imu_.setIdentity();
    else
    {
      try
      {
        optical_from_imu_ = Eigen::Quaterniond(
            tf2::transformToEigen(tf_->lookupTransform(camera_frame_, imu->header.frame_id, ros::Time(0))).rotation());
      }
      catch (const tf2::TransformException& e)
      {
        last_error_ = "no tf from the IMU's frame " + imu->header.frame_id + " to " + camera_frame_ + ": " + e.what();
        cached_frame_.clear();
        return;
      }
    }
    cached_frame_ = imu->header.frame_id;
    cached_at_ = now;
  }
  ImuSample sample;
  sample.stamp_s = imu->header.stamp.toSec();
  sample.accel_optical = optical_from_imu_ * Eigen::Vector3d(imu->linear_acceleration.x, imu->linear_acceleration.y,
                                                             imu->linear_acceleration.z);
  // sensor_msgs/Imu: a covariance of -1 in the first element means the field is not provided.
  sample.rate_known = imu->angular_velocity_covariance[0] != -1.0;
  sample.rate_optical =
      optical_from_imu_ * Eigen::Vector3d(imu->angular_velocity.x, imu->angular_velocity.y, imu->angular_velocity.z);
  if (imu->linear_acceleration_covariance[0] == -1.0)
  {
    last_error_ = "the IMU gives no linear acceleration (linear_acceleration_covariance[0] = -1)";
    return;
  }
  std::string why;
  if (estimator_.add(sample, &why))
    last_error_.clear();
  else
    last_error_ = why;
}

ImuInput::State ImuInput::state(const ros::Time& now) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  State state;
  const double now_s = now.toSec();
  state.received = estimator_.received();
  state.fresh = estimator_.fresh(now_s);
  state.not_at_rest = estimator_.notAtRestReason(now_s);
  state.at_rest = state.not_at_rest.empty();
  state.settling = estimator_.settling(now_s);
  state.up = estimator_.up();
  state.rest_up = estimator_.restUp();
  state.last_error = last_error_;
  state.frame_id = frame_id_;
  return state;
}

}  // namespace floor_features
