#include "floor_features/ros/calibration_outputs.h"

#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>
#include <tuple>

namespace floor_features
{
namespace
{
// Longer chains than this are a loop in a broken tree, not a robot.
constexpr int kMaxTreeDepth = 64;

/// The top of the camera frame's chain of parents below base_frame (the camera frame itself when it has none).
std::string cameraRoot(const tf2_ros::Buffer& tf, const std::string& camera_frame, const std::string& base_frame)
{
  std::string root = camera_frame;
  std::string parent;
  for (int depth = 0; depth < kMaxTreeDepth && tf._getParent(root, ros::Time(0), parent) && parent != base_frame;
       ++depth)
    root = parent;
  return root;
}
}  // namespace

const std::string& CameraChain::top() const
{
  if (links.empty())
    return camera_frame;
  return reaches_base ? links.back().child : links.back().parent;
}

std::string CameraChain::describe() const
{
  std::string text;
  for (auto link = links.rbegin(); link != links.rend(); ++link)
    text += link->parent + " -> ";
  return text + camera_frame;
}

CameraChain readCameraChain(const tf2_ros::Buffer& tf, const std::string& camera_frame, const std::string& base_frame)
{
  CameraChain chain;
  chain.camera_frame = camera_frame;
  std::string child = camera_frame;
  for (int depth = 0; depth < kMaxTreeDepth; ++depth)
  {
    FrameLink link;
    if (!tf._getParent(child, ros::Time(0), link.parent))
      return chain;
    link.child = child;
    try
    {
      link.parent_from_child = tf2::transformToEigen(tf.lookupTransform(link.parent, child, ros::Time(0)));
    }
    catch (const tf2::TransformException& e)
    {
      chain.why = "tf has " + link.parent + " as the parent of " + child + " but no transform to it (" + e.what() + ")";
      return chain;
    }
    chain.links.push_back(link);
    if (link.parent == base_frame)
    {
      chain.reaches_base = true;
      return chain;
    }
    child = link.parent;
  }
  chain.why = "the chain of parents of " + camera_frame + " loops: " + chain.describe();
  return chain;
}

namespace
{
// The published link is still right within these: tf's doubles, composed the same way each time, repeat exactly;
// a new calibration or a driver's changed link moves it by far more.
constexpr double kSameLinkM = 1e-6;
constexpr double kSameLinkRad = 1e-6;

bool sameLink(const MountLink& a, const MountLink& b)
{
  if (a.child != b.child)
    return false;
  const Eigen::Isometry3d delta = a.base_from_child.inverse() * b.base_from_child;
  return delta.translation().norm() <= kSameLinkM && Eigen::AngleAxisd(delta.linear()).angle() <= kSameLinkRad;
}

/// Where in the chain a frame is: its pose of the camera frame and its parent in tf ("" none, or base_frame).
struct ChainPlace
{
  bool found = false;
  Eigen::Isometry3d frame_from_camera = Eigen::Isometry3d::Identity();
  std::string parent;
};

/// `frame` among the camera frame and its ancestors below base_frame.
ChainPlace placeInChain(const CameraChain& chain, const std::string& frame, const std::string& base_frame)
{
  ChainPlace place;
  if (frame == chain.camera_frame)
  {
    place.found = true;
    place.parent = chain.links.empty() ? std::string() : chain.links.front().parent;
    return place;
  }
  for (std::size_t i = 0; i < chain.links.size() && chain.links[i].parent != base_frame; ++i)
  {
    place.frame_from_camera = chain.links[i].parent_from_child * place.frame_from_camera;
    if (chain.links[i].parent == frame)
    {
      place.found = true;
      place.parent = i + 1 < chain.links.size() ? chain.links[i + 1].parent : std::string();
      return place;
    }
  }
  place.found = false;
  return place;
}
}  // namespace

MountDecision decideMount(const CameraChain& chain, const Eigen::Isometry3d& base_from_camera,
                          const std::string& base_frame, const std::string& parent_frame, const MountLink& published,
                          bool may_wait)
{
  MountDecision decision;
  std::string attach;
  if (!parent_frame.empty())
  {
    if (parent_frame == base_frame)
    {
      decision.action = MountAction::kError;
      decision.why = "camera_parent_frame is the base frame " + base_frame +
                     " itself: name a frame of the camera's tf (e.g. camera_link), or leave it empty";
      return decision;
    }
    if (!placeInChain(chain, parent_frame, base_frame).found)
    {
      decision.action = may_wait ? MountAction::kWait : MountAction::kError;
      decision.why = "camera_parent_frame " + parent_frame + " is not an ancestor of the camera frame " +
                     chain.camera_frame + " in tf (" +
                     (chain.links.empty() ? chain.camera_frame + " has no parent" : "its chain: " + chain.describe()) +
                     (chain.why.empty() ? "" : "; " + chain.why) + ")";
      return decision;
    }
    attach = parent_frame;
  }
  else
  {
    if (!chain.why.empty())
    {
      decision.action = MountAction::kError;
      decision.why = chain.why;
      return decision;
    }
    if (chain.links.empty() && (may_wait || !published.child.empty()))
    {
      // Published but not even the calibration's own link is back from tf yet: nothing to decide on.
      decision.why = "tf knows no parent of the camera frame " + chain.camera_frame + " yet";
      return decision;
    }
    if (!published.child.empty() && !placeInChain(chain, published.child, base_frame).found)
    {
      decision.why = "the camera frame's chain in tf (" + chain.describe() + ") no longer holds " + published.child +
                     ", where the calibration is attached: keeping that";
      return decision;
    }
    attach = chain.top();
  }
  const ChainPlace place = placeInChain(chain, attach, base_frame);
  decision.link.child = attach;
  decision.link.base_from_child = base_from_camera * place.frame_from_camera.inverse();
  decision.action = sameLink(decision.link, published) ? MountAction::kKeep : MountAction::kPublish;
  decision.tree = base_frame;
  for (auto link = chain.links.rbegin(); link != chain.links.rend(); ++link)
  {
    if (link->parent != base_frame && (link->parent == attach || decision.tree != base_frame))
      decision.tree += " -> " + link->parent;
  }
  decision.tree += " -> " + chain.camera_frame;
  const bool own_link = place.parent == base_frame && published.child == attach;
  if (decision.action == MountAction::kPublish && !place.parent.empty() && !own_link)
    decision.note = "tf already has " + place.parent + " -> " + attach + " from another publisher" +
                    (place.parent == base_frame ? " (a robot description?)" : "") + "; the calibration's " +
                    base_frame + " -> " + attach + " replaces it: publish only one of them";
  return decision;
}

tf2_msgs::TFMessagePtr mountMessage(const MountLink& link, const std::string& base_frame, const ros::Time& stamp)
{
  tf2_msgs::TFMessagePtr message(new tf2_msgs::TFMessage);
  geometry_msgs::TransformStamped transform = tf2::eigenToTransform(link.base_from_child);
  transform.header.frame_id = base_frame;
  transform.header.stamp = stamp;
  transform.child_frame_id = link.child;
  message->transforms.push_back(transform);
  return message;
}

bool frameOnCamera(const tf2_ros::Buffer& tf, const std::string& frame, const std::string& camera_frame,
                   const std::string& base_frame)
{
  if (frame.empty() || frame == camera_frame)
    return true;
  const std::string root = cameraRoot(tf, camera_frame, base_frame);
  std::string current = frame;
  for (int depth = 0; depth < kMaxTreeDepth; ++depth)
  {
    if (current == root || current == camera_frame)
      return true;
    std::string parent;
    if (current == base_frame || !tf._getParent(current, ros::Time(0), parent))
      return false;
    current = parent;
  }
  return false;
}

FloorPlanePtr floorPlaneMessage(const CalibrationResult& calibration, const std::string& source,
                                const Eigen::Vector3d& gravity_up, const std::string& fault,
                                const std::string& camera_frame, const ros::Time& stamp)
{
  FloorPlanePtr plane(new FloorPlane);
  plane->header.stamp = stamp;
  plane->header.frame_id = camera_frame;
  plane->plane = { calibration.plane.normal.x(), calibration.plane.normal.y(), calibration.plane.normal.z(),
                   calibration.plane.d };
  plane->pitch = calibration.pitch_rad;
  plane->roll = calibration.roll_rad;
  plane->height = calibration.height_m;
  plane->rms = calibration.rms_m;
  plane->inlier_fraction = calibration.inlier_fraction;
  plane->floor_points = static_cast<std::uint32_t>(calibration.floor_points);
  plane->frames = calibration.frames;
  plane->calibrated = ros::Time(std::max(0.0, calibration.stamp_s));
  plane->source = source;
  noiseToMessage(calibration.noise, *plane);
  plane->gravity_up = { gravity_up.x(), gravity_up.y(), gravity_up.z() };
  plane->gravity_used = calibration.gravity_used;
  plane->gravity_angle = calibration.gravity_angle_rad;
  plane->fault = fault;
  return plane;
}

CalibrationResult calibrationFromMessage(const FloorPlane& plane)
{
  CalibrationResult calibration;
  calibration.ok = plane.fault.empty();
  calibration.reason = plane.fault;
  calibration.plane.normal = Eigen::Vector3d(plane.plane[0], plane.plane[1], plane.plane[2]);
  calibration.plane.d = plane.plane[3];
  calibration.pitch_rad = plane.pitch;
  calibration.roll_rad = plane.roll;
  calibration.height_m = plane.height;
  calibration.rms_m = plane.rms;
  calibration.inlier_fraction = plane.inlier_fraction;
  calibration.floor_points = plane.floor_points;
  calibration.frames = plane.frames;
  calibration.stamp_s = plane.calibrated.toSec();
  calibration.noise = noiseFromMessage(plane);
  calibration.gravity_used = plane.gravity_used;
  calibration.gravity_angle_rad = plane.gravity_angle;
  return calibration;
}

namespace
{
// The fields ~plane carries of a noise model, in one order on both sides (const or not).
template <class Plane>
auto planeNoiseFields(Plane& plane)
{
  return std::tie(plane.noise_measured, plane.noise_a, plane.noise_b, plane.noise_quantisation,
                  plane.noise_correlation_px);
}
template <class Noise>
auto modelNoiseFields(Noise& noise)
{
  return std::tie(noise.measured, noise.a_m, noise.b_per_m, noise.quantisation_per_m, noise.correlation_px);
}
}  // namespace

void noiseToMessage(const DepthNoiseModel& noise, FloorPlane& plane)
{
  planeNoiseFields(plane) = modelNoiseFields(noise);
}

DepthNoiseModel noiseFromMessage(const FloorPlane& plane)
{
  DepthNoiseModel noise;
  modelNoiseFields(noise) = planeNoiseFields(plane);
  return noise;
}

}  // namespace floor_features
