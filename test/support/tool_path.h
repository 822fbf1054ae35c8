// The path of a tool a test runs.
#pragma once

#include <cstdlib>
#include <string>

namespace floor_features
{
namespace test
{
/// The environment's `name` where it is set, else `built` (the path compiled in). The sanitizer build runs its own,
/// sanitized tool this way, with the test's object file from the catkin build, whose compiled-in path is the catkin
/// build's tool (CMakeLists.txt, FLOOR_FEATURES_TEST_OBJECTS_FROM).
inline std::string toolPath(const char* name, const char* built)
{
  const char* set = std::getenv(name);
  return set && *set ? std::string(set) : std::string(built);
}

/// The environment's `name` ("1" true, any other value false) where it is set, else `built`: what the tool of
/// toolPath() was built with.
inline bool toolFeature(const char* name, bool built)
{
  return toolPath(name, built ? "1" : "0") == "1";
}
}  // namespace test
}  // namespace floor_features
