// floor_tool: the package's work on files, for people, benchmarks and tests (README, Files, without ROS).
#include "commands.h"

int main(int argc, char** argv)
{
  return floor_features::tool_common::runCommandLine("floor_tool", "usage: floor_tool COMMAND [ARGS]",
                                                     "floor_tool COMMAND --help shows a command's options.", argc,
                                                     argv);
}
