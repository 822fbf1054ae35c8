// Shared by floor_tool's commands: a small command-line parser and the INPUT loader (README, Files, without ROS)
// (an organized .pcd in the optical frame, or a 16-bit depth .png/.tif/.tiff with --intrinsics and --depth-scale).
#pragma once

#include "floor_features/common/types.h"

#include <Eigen/Core>

#include <map>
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

/// --intrinsics and --depth-scale: append these to a command's specs when it takes an INPUT.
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
  bool from_depth_image = false;  ///< true: `depth` and `intrinsics` are set and `cloud` is their back-projection
  DepthImage16 depth;
  CameraIntrinsics intrinsics;
  OrganizedCloud cloud;  ///< optical frame [m], NaN = no return
};

/// Loads INPUT by extension (.pcd, .png, .tif, .tiff; case-insensitive) using --intrinsics / --depth-scale
/// from `args` for depth images. False and a reason to print on failure.
bool loadToolInput(const std::string& path, const ParsedArgs& args, ToolInput& input, std::string* error);

}  // namespace tool
}  // namespace floor_features
