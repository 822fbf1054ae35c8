// floor_tool's sub-commands register themselves here; main.cpp dispatches by name.
#pragma once

#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
struct Command
{
  const char* name;
  const char* usage;  ///< one line: the arguments after the command name
  const char* summary;
  int (*run)(const std::vector<std::string>& args);  ///< returns the process exit code
};

/// Called from a static initializer in each command's file.
bool registerCommand(const Command& command);

}  // namespace tool
}  // namespace floor_features
