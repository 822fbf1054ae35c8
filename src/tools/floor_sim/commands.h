// floor_sim's sub-commands register themselves here; main.cpp dispatches by name. The rosbag command lives in
// src/tools/floor_sim_bag/ and is linked in only when the package is built with catkin.
#pragma once

#include "../common/command_line.h"
#include "floor_features/sim/simulator.h"

#include <string>
#include <vector>

namespace floor_features
{
namespace sim_tool
{
using tool_common::Command;
using tool_common::registerCommand;

/// Options every command shares: the scene and how to change its sensor model.
struct SceneOptions
{
  std::string scene_path;
  bool ideal = false;     ///< --ideal: every sensor effect off
  bool has_seed = false;  ///< --seed N
  std::uint64_t seed = 0;
};

/// Takes the scene path (first positional argument) and --ideal / --seed N out of `args`, leaving the rest.
/// Throws std::invalid_argument on a bad option.
SceneOptions takeSceneOptions(std::vector<std::string>& args);
/// Loads and adjusts the scene; throws std::runtime_error with the loader's reason.
Scene loadScene(const SceneOptions& options);
/// Takes "--name VALUE" out of args; empty when absent. Throws when the value is missing.
std::string takeOption(std::vector<std::string>& args, const std::string& name);

}  // namespace sim_tool
}  // namespace floor_features
