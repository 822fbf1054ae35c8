// floor_sim bag: a scene as a rosbag of depth/image_raw (16UC1 mm) + depth/camera_info at 30 Hz, noise
// re-seeded per frame, for replay and the demo. Linked into floor_sim only in the catkin build (librosbag and
// sensor_msgs come from catkin); the core-only floor_sim answers 'bag' with that explanation.
#include "../floor_sim/commands.h"
#include "floor_features/ros/conversions.h"

#include <ros/time.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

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
        "              [--frame-id ID (camera_depth_optical_frame)] [--prefix NS/] [--start-time EPOCH_S] [--lz4]\n"
        "Writes NS/depth/image_raw (sensor_msgs/Image 16UC1 [mm], 0 = no return) and NS/depth/camera_info,\n"
        "one pair per frame, stamps 1/rate apart; frame i uses noise frame index i.\n");
    return 0;
  }
  const SceneOptions options = takeSceneOptions(args);
  const std::string out = takeOption(args, "--out");
  if (out.empty())
    throw std::invalid_argument("missing --out X.bag");
  const std::string seconds_text = takeOption(args, "--seconds");
  const std::string rate_text = takeOption(args, "--rate");
  const std::string frame_id_text = takeOption(args, "--frame-id");
  const std::string prefix = takeOption(args, "--prefix");
  const std::string start_text = takeOption(args, "--start-time");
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
  const double seconds = seconds_text.empty() ? 5.0 : positiveNumber(seconds_text, "--seconds");
  const double rate_hz = rate_text.empty() ? 30.0 : positiveNumber(rate_text, "--rate");
  const std::string frame_id = frame_id_text.empty() ? "camera_depth_optical_frame" : frame_id_text;
  // Stamps start now by default, so a replay next to live data makes sense; --start-time makes bags reproducible.
  const double start_s =
      start_text.empty() ? std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()
                         : positiveNumber(start_text, "--start-time");
  const int frames = std::max(1, static_cast<int>(std::lround(seconds * rate_hz)));

  const Scene scene = loadScene(options);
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
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i)
  {
    renderFrame(scene, frame, static_cast<std::uint64_t>(i));
    const ros::Time stamp(start_s + i / rate_hz);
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
  std::printf("%s: %d frames at %.1f Hz (%.1f s) to %s (%s, %s) in %.1f s\n", scene.name.c_str(), frames, rate_hz,
              frames / rate_hz, out.c_str(), image_topic.c_str(), info_topic.c_str(), elapsed_s);
  return 0;
}

const bool registered = registerCommand(
    { "bag", "SCENE.yaml --out X.bag [--seconds N] [--rate HZ] [--ideal] [--seed N] [--frame-id ID] [--prefix NS/]",
      "a rosbag of depth/image_raw (16UC1) + depth/camera_info at 30 Hz, noise re-seeded per frame", &runBag });

}  // namespace
}  // namespace sim_tool
}  // namespace floor_features
