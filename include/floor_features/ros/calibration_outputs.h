// What the calibration nodelet publishes, apart from the nodelet: the static transform that puts the camera on the
// robot (README, Frames), the ~plane message, and where an IMU's frame hangs in tf. Plain functions of tf and
// the calibration, tested without a master (test/ros/conversions_test.cpp).
#pragma once

#include "floor_features/FloorPlane.h"
#include "floor_features/calibration/calibration.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2_ros/buffer.h>
#include <Eigen/Geometry>

#include <string>

namespace floor_features
{
enum class MountTransform
{
  kReady,  ///< `transform` is filled
  kWait,   ///< the camera frame's parent may not be known yet: try again with a later frame
  kError,  ///< the parent is known but tf has no transform to it (`why`)
};

/// The calibration's one static transform: base_frame -> camera_frame, or base_frame -> the camera frame's parent
/// (`parent_frame`, or the one tf knows when it is empty), composed with tf's parent -> camera, so the camera frame
/// keeps its single parent. `may_wait`: with no parent known yet, kWait instead of attaching the camera frame
/// itself (a driver's camera_link -> optical transform may arrive after the first frame). Stamp left to the caller.
MountTransform mountTransform(const tf2_ros::Buffer& tf, const Eigen::Isometry3d& base_from_camera,
                              const std::string& base_frame, const std::string& camera_frame,
                              const std::string& parent_frame, bool may_wait,
                              geometry_msgs::TransformStamped& transform, std::string* why);

/// Whether `frame` is in the camera's own part of tf: the camera frame, or a frame below the top of the camera
/// frame's chain of parents (stopping below base_frame), e.g. a camera's IMU frame under camera_link. A frame on
/// the robot's side reaches the camera only through the calibration's own transform.
bool frameOnCamera(const tf2_ros::Buffer& tf, const std::string& frame, const std::string& camera_frame,
                   const std::string& base_frame);

/// ~plane for a calibration in use (FloorPlane.msg): `source` "live" or its file, gravity "up" read at it (zero:
/// none), `fault` (empty: none).
FloorPlanePtr floorPlaneMessage(const CalibrationResult& calibration, const std::string& source,
                                const Eigen::Vector3d& gravity_up, const std::string& fault,
                                const std::string& camera_frame, const ros::Time& stamp);

/// The depth noise model ~plane carries, in both directions (the classifier reads what the calibration wrote).
void noiseToMessage(const DepthNoiseModel& noise, FloorPlane& plane);
DepthNoiseModel noiseFromMessage(const FloorPlane& plane);

}  // namespace floor_features
