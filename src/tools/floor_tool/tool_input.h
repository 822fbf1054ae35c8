// Shared by floor_tool's commands: a small command-line parser and the INPUT loader (README, Files, without ROS)
// (an organized .pcd in the optical frame, a 16-bit depth .png/.tif/.tiff with --intrinsics and --depth-scale, or a
// ROS bag's depth image or organized cloud topic with --topic and --frame; bags need the catkin build).
#pragma once

#include "floor_features/common/types.h"
#include "floor_features/mapper/floor_map.h"

#include <Eigen/Core>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
/// One option a command accepts: "--name VALUE" (or "--name=VALUE") when takes_value, else a flag "--name".
struct OptionSpec
{
  std::string name;  ///< with the dashes, e.g. "--json"
  bool takes_value = true;
  std::string value_name;  ///< for the help text, e.g. "OUT"
  std::string help;
};

/// A parsed command line.
struct ParsedArgs
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;                   ///< options given with a value (the last one given)
  std::map<std::string, std::vector<std::string>> all_values;  ///< every value given, in order (--set A=1 --set B=2)
  std::vector<std::string> flags;                              ///< flags given

  bool has(const std::string& name) const;  ///< option or flag given
  std::string value(const std::string& name, const std::string& fallback = std::string()) const;
  /// Parses a number option; `out` keeps its value when the option is absent. False and why when malformed.
  bool number(const std::string& name, double& out, std::string* error) const;
  bool integer(const std::string& name, int& out, std::string* error) const;
};

/// Parses args against the specs ("--help"/"-h" is always accepted as a flag "--help"). False and why on
/// an unknown option or a missing value.
bool parseArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs, ParsedArgs& parsed,
               std::string* error);

/// The options help block, one option a line.
std::string optionsHelp(const std::vector<OptionSpec>& specs);

/// --intrinsics, --depth-scale, --topic and --frame: append these to a command's specs when it takes an INPUT.
std::vector<OptionSpec> inputOptionSpecs();

/// "fx,fy,cx,cy" [px], or a path to a PCL-grabber style intrinsics .xml (<depth><focal_length_x>...).
bool parseIntrinsics(const std::string& text, CameraIntrinsics& intrinsics, std::string* error);

/// Comma-separated numbers of `option` ("1,2.5,3"). False and why when one is not a number.
bool parseNumberList(const std::string& option, const std::string& text, std::vector<double>& numbers,
                     std::string* error);

/// --gravity X,Y,Z: "up" as an accelerometer at rest reads it, in the optical frame, any scale (not zero).
bool parseGravity(const std::string& text, Eigen::Vector3d& up_optical, std::string* error);

/// A loaded INPUT.
struct ToolInput
{
  std::string path;
  bool from_depth_image = false;  ///< true: depthView() and `intrinsics` are set and `cloud` is their back-projection
  DepthImage16 depth;             ///< a depth file's pixels
  /// A bag's depth image: the message that owns the pixels `message_view` shows (16UC1 or 32FC1).
  std::shared_ptr<const void> message;
  DepthImageView message_view;
  CameraIntrinsics intrinsics;
  OrganizedCloud cloud;  ///< optical frame [m], NaN = no return

  DepthImageView depthView() const { return message ? message_view : depth.view(); }
};

/// Loads INPUT by extension (.pcd, .png, .tif, .tiff, .bag; case-insensitive) using --intrinsics / --depth-scale
/// from `args` for depth images, --topic / --frame for a bag (frame 0 by default). False and a reason to print on
/// failure.
bool loadToolInput(const std::string& path, const ParsedArgs& args, ToolInput& input, std::string* error);

/// Whether INPUT names a ROS bag (.bag).
bool isBagPath(const std::string& path);

/// Which frames of a bag to read.
struct BagQuery
{
  /// A sensor_msgs/Image depth topic (16UC1 mm or 32FC1 m; camera_info from its sibling `camera_info`) or an
  /// organized sensor_msgs/PointCloud2 topic; empty: the bag's one depth image topic.
  std::string topic;
  int first_frame = 0;         ///< index among the topic's messages, in the bag's time order
  int frame_count = 1;         ///< negative: to the end
  bool with_odometry = false;  ///< the pose of `base_frame` in `odom_frame` from the bag's /tf at each frame's stamp
  std::string odom_frame = "odom";
  std::string base_frame = "base_footprint";
};

/// One frame of a bag.
struct BagFrame
{
  int index = 0;  ///< among the topic's messages
  std::string topic;
  double stamp_s = 0.0;  ///< the message's header stamp (its bag time when that is zero)
  ToolInput input;
  bool has_pose = false;   ///< with_odometry: tf had the pose at the stamp
  Pose2D pose;             ///< base_frame in odom_frame [m, m, rad]
  std::string pose_error;  ///< why there is no pose
};

/// Hands each frame of `query` to `use` in order; `use` returns false to stop. False and why (naming the topic and
/// the frame) on an unreadable bag, no such topic, no camera_info, a wrong encoding, a frame index out of range.
using BagFrameUse = std::function<bool(BagFrame& frame)>;
using BagReader = bool (*)(const std::string& path, const BagQuery& query, const BagFrameUse& use, std::string* error);

/// The catkin build links the rosbag reader in (src/tools/floor_tool_bag) and registers it at start-up.
bool registerBagReader(BagReader reader);
/// Reads with the registered reader; without one (the core-only build) false, saying the tool was built without ROS.
bool readBagFrames(const std::string& path, const BagQuery& query, const BagFrameUse& use, std::string* error);
/// --topic and --frame of `args` as a query of `frame_count` frames. False and why when --frame is malformed or a
/// depth-file option (--intrinsics, --depth-scale) is given.
bool bagQueryOf(const ParsedArgs& args, int frame_count, BagQuery& query, std::string* error);

}  // namespace tool
}  // namespace floor_features
