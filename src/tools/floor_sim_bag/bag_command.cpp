// floor_sim bag: a scene as a rosbag of depth/image_raw (16UC1 mm) + depth/camera_info at 30 Hz, noise
// re-seeded per frame, for replay and the demo. A scene that moves is written as a drive: frame i
// shows the scene at t = i / rate, and /tf carries odom -> base_footprint (the scene's odometry) at each stamp. Linked
// into floor_sim only in the catkin build (librosbag and sensor_msgs come from catkin); the core-only floor_sim answers
// 'bag' with that explanation.
#include "../floor_sim/commands.h"
#include "floor_features/ros/conversions.h"

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace floor_features
{
namespace sim_tool
{
namespace
{
double positiveNumber(const std::string& text, const char* what)
{
  const double v = tool_common::parseNumber(text, what);
  if (!(v > 0.0))
    throw std::invalid_argument(std::string(what) + " must be a positive number, not '" + text + "'");
  return v;
}

int runBag(const std::vector<std::string>& args_in)
{
  std::vector<std::string> args = args_in;
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h"))
  {
    std::printf(
        "floor_sim bag SCENE.yaml --out X.bag [--seconds N (5)] [--rate HZ (30)] [--ideal] [--seed N]\n"
        "              [--frame-id ID (camera_depth_optical_frame)] [--prefix NS/ (/camera/)] [--start-time EPOCH_S] "
        "[--lz4]\n"
        "              [--odom-frame F (odom)] [--base-frame F (base_footprint)]\n"
        "Writes NS/depth/image_raw (sensor_msgs/Image 16UC1 [mm], 0 = no return) and NS/depth/camera_info,\n"
        "one pair per frame, stamps 1/rate apart; frame i uses noise frame index i. The default NS is /camera/, as\n"
        "rosbag record names the camera's topics and replay.launch plays them.\n"
        "A scene with a trajectory or moving objects is a drive: frame i shows it at t = i / rate, --seconds\n"
        "defaults to the trajectory's length, and /tf carries --odom-frame (odom) -> --base-frame (base_footprint)\n"
        "at every stamp, the scene's odometry (drift and noise as its `odometry:` block says).\n");
    return 0;
  }
  const SceneOptions options = takeSceneOptions(args);
  const std::string out = takeOption(args, "--out");
  if (out.empty())
    throw std::invalid_argument("missing --out X.bag");
  const std::string seconds_text = takeOption(args, "--seconds");
  const std::string rate_text = takeOption(args, "--rate");
  const std::string frame_id_text = takeOption(args, "--frame-id");
  const bool has_prefix = std::find(args.begin(), args.end(), "--prefix") != args.end();
  const std::string prefix_text = takeOption(args, "--prefix");
  const std::string prefix = has_prefix ? prefix_text : "/camera/";
  const std::string start_text = takeOption(args, "--start-time");
  const std::string odom_frame_text = takeOption(args, "--odom-frame");
  const std::string base_frame_text = takeOption(args, "--base-frame");
  bool lz4 = false;
  for (auto it = args.begin(); it != args.end(); ++it)
  {
    if (*it == "--lz4")
    {
      lz4 = true;
      args.erase(it);
      break;
    }
  }
  if (!args.empty())
    throw std::invalid_argument("unexpected argument '" + args[0] + "'");
  const Scene scene = loadScene(options);
  const bool drive = scene.moves();
  const double trajectory_s = trajectoryDuration(scene);
  const double seconds = !seconds_text.empty()           ? positiveNumber(seconds_text, "--seconds")
                         : (drive && trajectory_s > 0.0) ? trajectory_s
                                                         : 5.0;
  const double rate_hz = rate_text.empty() ? 30.0 : positiveNumber(rate_text, "--rate");
  const std::string odom_frame = odom_frame_text.empty() ? "odom" : odom_frame_text;
  const std::string base_frame = base_frame_text.empty() ? "base_footprint" : base_frame_text;
  const std::string frame_id = frame_id_text.empty() ? "camera_depth_optical_frame" : frame_id_text;
  // Stamps start now by default, so a replay next to live data makes sense; --start-time makes bags reproducible.
  const double start_s =
      start_text.empty() ? std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()
                         : positiveNumber(start_text, "--start-time");
  // A drive includes its end pose (t = 0 .. seconds); a still scene keeps its seconds x rate frames.
  DriveRecordingOptions recording;
  recording.rate_hz = rate_hz;
  recording.seconds = seconds;
  const int frames =
      drive ? recording.frameCount(scene) : std::max(1, static_cast<int>(std::lround(seconds * rate_hz)));
  rosbag::Bag bag;
  bag.open(out, rosbag::bagmode::Write);  // throws rosbag::BagException with the reason
  if (lz4)
    bag.setCompression(rosbag::compression::LZ4);

  const std::string image_topic = prefix + "depth/image_raw";
  const std::string info_topic = prefix + "depth/camera_info";
  // the simulator's camera is an ideal pinhole
  sensor_msgs::CameraInfo info = *cameraInfoFromIntrinsics(scene.camera.intrinsics, ros::Time(), frame_id);
  sensor_msgs::Image image;
  image.header.frame_id = frame_id;
  image.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  image.is_bigendian = 0;
  SimulatedFrame frame;
  Scene at;
  tf2_msgs::TFMessage tf;
  tf.transforms.resize(1);
  geometry_msgs::TransformStamped& odometry = tf.transforms[0];
  odometry.header.frame_id = odom_frame;
  odometry.child_frame_id = base_frame;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i)
  {
    const double t_s = i / rate_hz;
    const ros::Time stamp(start_s + t_s);
    if (drive)
    {
      std::string error;
      if (!sceneAt(scene, t_s, at, &error))
        throw std::runtime_error(error);
      renderFrame(at, frame, static_cast<std::uint64_t>(i));
      // tf before the image at the same stamp, as the scene player sends it.
      const PlanarPose pose = reportedOdometry(scene, t_s);
      odometry.header.stamp = stamp;
      odometry.header.seq = static_cast<std::uint32_t>(i);
      odometry.transform.translation.x = pose.x_m;
      odometry.transform.translation.y = pose.y_m;
      odometry.transform.translation.z = 0.0;
      odometry.transform.rotation.x = 0.0;
      odometry.transform.rotation.y = 0.0;
      odometry.transform.rotation.z = std::sin(0.5 * pose.yaw_rad);
      odometry.transform.rotation.w = std::cos(0.5 * pose.yaw_rad);
      bag.write("/tf", stamp, tf);
    }
    else
      renderFrame(scene, frame, static_cast<std::uint64_t>(i));
    image.header.stamp = stamp;
    image.header.seq = static_cast<std::uint32_t>(i);
    image.width = static_cast<std::uint32_t>(frame.depth.width);
    image.height = static_cast<std::uint32_t>(frame.depth.height);
    image.step = image.width * 2u;
    image.data.resize(frame.depth.data.size() * 2u);
    std::memcpy(image.data.data(), frame.depth.data.data(), image.data.size());  // host order is little-endian
    info.header.stamp = stamp;
    info.header.seq = static_cast<std::uint32_t>(i);
    bag.write(image_topic, stamp, image);
    bag.write(info_topic, stamp, info);
  }
  bag.close();
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: %d frames at %.1f Hz (%.1f s) to %s (%s, %s%s) in %.1f s\n", scene.name.c_str(), frames, rate_hz,
              frames / rate_hz, out.c_str(), image_topic.c_str(), info_topic.c_str(),
              drive ? (", /tf " + odom_frame + " -> " + base_frame).c_str() : "", elapsed_s);
  return 0;
}

const bool registered = registerCommand(
    { "bag",
      "SCENE.yaml --out X.bag [--seconds N] [--rate HZ] [--ideal] [--seed N] [--frame-id ID] [--prefix NS/ (/camera/)] "
      "[--odom-frame F] [--base-frame F]",
      "a rosbag of depth/image_raw (16UC1) + depth/camera_info at 30 Hz, noise re-seeded per frame; a drive adds /tf "
      "odom -> base_footprint",
      &runBag });

}  // namespace
}  // namespace sim_tool
}  // namespace floor_features
