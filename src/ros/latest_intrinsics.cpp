#include "floor_features/ros/latest_intrinsics.h"

#include "floor_features/ros/conversions.h"

namespace floor_features
{
void LatestIntrinsics::setTopic(const std::string& topic)
{
  std::lock_guard<std::mutex> lock(mutex_);
  topic_ = topic;
}

void LatestIntrinsics::update(const sensor_msgs::CameraInfo& info)
{
  CameraIntrinsics intrinsics;
  std::string why;
  const bool valid = intrinsicsFromCameraInfo(info, intrinsics, &why);
  std::lock_guard<std::mutex> lock(mutex_);
  received_ = true;
  valid_ = valid;
  if (valid)
    intrinsics_ = intrinsics;
  refusal_ = why;
}

bool LatestIntrinsics::get(CameraIntrinsics& intrinsics, std::string* why, bool* none_yet) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (none_yet)
    *none_yet = !received_;
  if (valid_)
  {
    intrinsics = intrinsics_;
    return true;
  }
  if (why)
    *why = received_ ? refusal_ : "no camera_info received on " + topic_;
  return false;
}

}  // namespace floor_features
