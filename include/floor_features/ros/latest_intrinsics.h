// The intrinsics of the latest camera_info, for a nodelet whose depth callback runs on another thread.
#pragma once

#include "floor_features/common/types.h"

#include <sensor_msgs/CameraInfo.h>

#include <mutex>
#include <string>

namespace floor_features
{
/// Converts each camera_info on arrival and keeps only the result, so the depth callback copies a small
/// struct under a lock instead of sharing the message across threads (its last release would then happen on
/// whichever thread let go last, racing with roscpp's, whose reference counts ThreadSanitizer cannot see).
class LatestIntrinsics
{
public:
  /// `topic` names the camera_info topic in the "none received" reason.
  explicit LatestIntrinsics(std::string topic = "camera_info") : topic_(std::move(topic)) {}

  void setTopic(const std::string& topic);

  /// Keeps the intrinsics of `info`, or why it was refused (a refused info replaces a good one: the camera
  /// changed, and its old intrinsics no longer describe the frames).
  void update(const sensor_msgs::CameraInfo& info);

  /// The latest good intrinsics; false and why when none arrived or the latest was refused. `none_yet`: whether none
  /// had arrived (the normal start-up; one refused is a fault), read under the same lock as the answer, so a
  /// camera_info arriving meanwhile cannot make "none received" look like a refusal.
  bool get(CameraIntrinsics& intrinsics, std::string* why, bool* none_yet = nullptr) const;

private:
  mutable std::mutex mutex_;
  std::string topic_;
  bool received_ = false;
  bool valid_ = false;
  CameraIntrinsics intrinsics_;
  std::string refusal_;
};

}  // namespace floor_features
