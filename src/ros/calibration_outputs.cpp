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

MountTransform mountTransform(const tf2_ros::Buffer& tf, const Eigen::Isometry3d& base_from_camera,
                              const std::string& base_frame, const std::string& camera_frame,
                              const std::string& parent_frame, bool may_wait,
                              geometry_msgs::TransformStamped& transform, std::string* why)
{
  std::string parent = parent_frame;
  if (parent.empty())
  {
    std::string found;
    const bool known = tf._getParent(camera_frame, ros::Time(0), found);
    if (known && found != base_frame)
      parent = found;
    if (!known && may_wait)
      return MountTransform::kWait;
  }
  if (parent.empty())
  {
    transform = tf2::eigenToTransform(base_from_camera);
    transform.child_frame_id = camera_frame;
  }
  else
  {
    try
    {
      const Eigen::Isometry3d parent_from_camera =
          tf2::transformToEigen(tf.lookupTransform(parent, camera_frame, ros::Time(0)));
      transform = tf2::eigenToTransform(base_from_camera * parent_from_camera.inverse());
      transform.child_frame_id = parent;
    }
    catch (const tf2::TransformException& e)
    {
      if (why)
        *why = "camera frame " + camera_frame + " has parent " + parent + " but no transform to it (" + e.what() + ")";
      return MountTransform::kError;
    }
  }
  transform.header.frame_id = base_frame;
  return MountTransform::kReady;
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
