// floor_sim: renders simulator scenes to files (and, in the catkin build, to rosbags) for tests, benchmarks
// and the demo.
#include "commands.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace floor_features
{
namespace sim_tool
{
std::string takeOption(std::vector<std::string>& args, const std::string& name)
{
  const auto it = std::find(args.begin(), args.end(), name);
  if (it == args.end())
    return std::string();
  if (it + 1 == args.end())
    throw std::invalid_argument(name + " needs a value");
  const std::string value = *(it + 1);
  args.erase(it, it + 2);
  return value;
}

SceneOptions takeSceneOptions(std::vector<std::string>& args)
{
  SceneOptions options;
  const auto ideal = std::find(args.begin(), args.end(), "--ideal");
  if (ideal != args.end())
  {
    options.ideal = true;
    args.erase(ideal);
  }
  const std::string seed = takeOption(args, "--seed");
  if (!seed.empty())
  {
    std::size_t used = 0;
    options.seed = std::stoull(seed, &used);
    if (used != seed.size())
      throw std::invalid_argument("--seed must be a whole number");
    options.has_seed = true;
  }
  const auto positional =
      std::find_if(args.begin(), args.end(), [](const std::string& a) { return a.rfind("--", 0) != 0; });
  if (positional == args.end())
    throw std::invalid_argument("missing SCENE.yaml");
  options.scene_path = *positional;
  args.erase(positional);
  return options;
}

Scene loadScene(const SceneOptions& options)
{
  Scene scene;
  std::string error;
  if (!loadSceneFile(options.scene_path, scene, &error))
    throw std::runtime_error(error);
  if (options.ideal)
    scene.sensor = SensorModel::ideal();
  if (options.has_seed)
    scene.sensor.seed = options.seed;
  return scene;
}

}  // namespace sim_tool
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::tool_common::runCommandLine(
      "floor_sim", "usage: floor_sim COMMAND SCENE.yaml [ARGS]",
      "common options: --ideal (every sensor effect off), --seed N (noise seed)\n"
      "scenes: src/sim/scenes/*.yaml, format in src/sim/scenes/README.md",
      argc, argv, "bag", "'bag' needs the catkin build of the package (this one is core-only)");
}
