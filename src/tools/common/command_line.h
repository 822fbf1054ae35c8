// The sub-command dispatch shared by floor_tool and floor_sim: each command's file registers itself with a
// static initializer, main() hands argv to runCommandLine().
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace floor_features
{
namespace tool_common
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

/// Runs argv[1] with the rest as its arguments: usage on --help (exit 0) or without a command (exit 2), the
/// command's exception text as "TOOL COMMAND: what" (exit 1). `missing_hint` is printed (exit 2) when argv[1]
/// is `missing_command`, a command that exists only in another build of the tool.
int runCommandLine(const char* tool, const char* usage_line, const char* usage_footer, int argc, char** argv,
                   const std::string& missing_command = "", const std::string& missing_hint = "");

/// A finite number from the whole of `text`; throws std::invalid_argument naming `what` otherwise.
double parseNumber(const std::string& text, const char* what);

}  // namespace tool_common
}  // namespace floor_features
