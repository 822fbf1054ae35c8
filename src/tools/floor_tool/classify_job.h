// What floor_tool's classify, benchmark and fuse share: the calibration, the classifier's parameters and the
// frame (README, Files, without ROS).
#pragma once

#include "tool_input.h"

#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"
#include "floor_features/common/robot_tilt.h"
#include "floor_features/mapper/floor_map.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

/// --calibration, --plane, --resolution, the input options and --params / --set.
std::vector<OptionSpec> classifyOptions();

/// Everything a classifying command needs: the frame, the floor plane, the classifier's parameters.
struct Job
{
  ToolInput input;
  Plane plane;
  ClassifierParams params;
  FloorMapParams map_params;  ///< fuse only (prepareJob's with_mapper)
  /// "Up" at calibration time in the optical frame: a calibration made with gravity has its plane normal to it;
  /// zero for one without gravity and for --plane (robotTilt then takes base z as up at calibration).
  Eigen::Vector3d gravity_reference = Eigen::Vector3d::Zero();
  /// Where params.noise.measured_noise came from, for sensorProfileWhy: "the calibration file" or "--plane".
  std::string noise_source = "--plane";
};

/// The noise model the classifier uses on `job`'s frames, for classify's JSON summary: the profile in use (auto
/// resolved), the one set, why, and the model's numbers at the input's focal length.
nlohmann::ordered_json noiseSummaryJson(const Job& job);

/// --gravity X,Y,Z for classify and benchmark: classify against gravity.
OptionSpec gravityOption();
/// With --gravity: `tilt` = robotTilt(the calibration's base_from_camera, X,Y,Z, job.gravity_reference) and true in
/// `given`. False (and a message on stderr) when --gravity is malformed.
bool gravityTilt(const char* command, const ParsedArgs& parsed, const Job& job, RobotTilt& tilt, bool& given);

/// Parses `args`, loads the calibration (or --plane) and the parameters into `job`, and with `input_name`
/// (e.g. "INPUT") the one positional INPUT; without it the positional arguments are left to the caller.
/// With `with_mapper` the mapper's parameters too (--set routes each name to its node). False with `exit_code`
/// set (0 after --help) when the command must stop; messages go to stderr.
bool prepareJob(const char* command, const char* usage, const std::vector<std::string>& args,
                const std::vector<OptionSpec>& specs, bool load_input, ParsedArgs& parsed, Job& job, int& exit_code,
                bool with_mapper = false);

/// The frame of `input` through the classifier.
const ClassifiedGrid& classifyInput(FloorClassifier& classifier, const ToolInput& input,
                                    const Eigen::Isometry3d& base_from_camera, const RobotTilt* tilt = nullptr);

}  // namespace tool
}  // namespace floor_features
