// What the calibration nodelet publishes, apart from the nodelet: the static transform that puts the camera on the
// robot (README, Frames) and where it attaches to the camera's own tf, the ~plane message, and where an IMU's frame
// hangs in tf. Plain functions of tf and the calibration, tested without a master
// (test/ros/calibration_outputs_test.cpp).
#pragma once

#include "floor_features/FloorPlane.h"
#include "floor_features/calibration/calibration.h"

#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace floor_features
{
/// One link of tf: `child`'s pose in `parent`.
struct FrameLink
{
  std::string child;
  std::string parent;
  Eigen::Isometry3d parent_from_child = Eigen::Isometry3d::Identity();
};

/// The camera frame's chain of parents as tf has it: links[0] goes from the camera frame to its parent, and so on up
/// to the top of the chain, a frame tf knows no parent of, or the link into base_frame (`reaches_base`, that link
/// the last one). A driver publishes camera_link -> camera_depth_frame -> camera_depth_optical_frame; a robot
/// description may already link camera_link to base_footprint.
struct CameraChain
{
  std::string camera_frame;
  std::vector<FrameLink> links;
  bool reaches_base = false;
  std::string why;  ///< not empty: tf names a parent it has no transform to, or the chain loops; the chain stops there

  /// The highest frame of the camera's own part: the frame below base_frame, or the one with no parent.
  const std::string& top() const;
  /// "[base_footprint -> ]camera_link -> camera_depth_frame -> camera_depth_optical_frame" (parent -> child), for
  /// people.
  std::string describe() const;
};

/// Reads the chain of parents of `camera_frame` from tf (the latest transforms).
CameraChain readCameraChain(const tf2_ros::Buffer& tf, const std::string& camera_frame, const std::string& base_frame);

/// The calibration's one static transform, as it publishes it: base_frame -> `child` (empty: none published).
struct MountLink
{
  std::string child;
  Eigen::Isometry3d base_from_child = Eigen::Isometry3d::Identity();
};

enum class MountAction
{
  kPublish,  ///< publish `link` (latched), in place of the one published before, if any
  kKeep,     ///< what is published is still right
  kWait,     ///< the camera frame's parents may not be known yet: decide again with a later frame
  kError,    ///< `why`: the frame asked for cannot be attached (yet); decide again later
};

struct MountDecision
{
  MountAction action = MountAction::kWait;
  MountLink link;    ///< kPublish, kKeep: where the calibration attaches, and base_frame's pose of it
  std::string tree;  ///< kPublish, kKeep: "base_footprint -> camera_link -> ... -> the camera frame", for people
  std::string note;  ///< kPublish: a link of another publisher the calibration's replaces (a WARN), else empty
  std::string why;   ///< kError, kWait: why not
};

/// Where the calibration's static transform goes, so the camera's frames and the robot are one tree whichever of the
/// driver's tf and the calibration comes first. `base_from_camera`: the calibration (the optical frame in
/// base_frame). Attaches base_frame -> the top of the camera frame's chain (CameraChain::top), composed with the
/// chain's links (base_from_camera * top_from_camera^-1), so every link of the driver's stays its own; with
/// `parent_frame`, base_frame -> that frame, which must be the camera frame or one of its ancestors (kError naming
/// it, kWait while `may_wait`). A chain that grows above the frame attached before (a driver's tf arriving after
/// the calibration) moves the attachment to its new top; a chain that shrank (tf lost its links) keeps what is
/// published. A chain that reaches base_frame through a link another publisher owns (a robot description's
/// base_footprint -> camera_link) keeps that parent: the calibration's link replaces it (`note`). `published`: what
/// is published now; kKeep when the decision is that, to 1 um and 1 urad. `may_wait`: with no parent known and
/// nothing published yet, kWait instead of attaching the camera frame itself (the driver's tf may be on its way).
MountDecision decideMount(const CameraChain& chain, const Eigen::Isometry3d& base_from_camera,
                          const std::string& base_frame, const std::string& parent_frame, const MountLink& published,
                          bool may_wait);

/// The whole set the calibration latches on /tf_static: only `link`, so a link published before (a frame the tree
/// has since given another parent) is no longer latched for new listeners.
tf2_msgs::TFMessagePtr mountMessage(const MountLink& link, const std::string& base_frame, const ros::Time& stamp);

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
/// The other way: the calibration a ~plane carries (a fault: not ok, the fault as its reason). What the message
/// does not carry (the region's points, the estimates, the fit's nearest floor) stays at its default.
CalibrationResult calibrationFromMessage(const FloorPlane& plane);

/// The depth noise model ~plane carries, in both directions (the classifier reads what the calibration wrote).
void noiseToMessage(const DepthNoiseModel& noise, FloorPlane& plane);
DepthNoiseModel noiseFromMessage(const FloorPlane& plane);

}  // namespace floor_features
