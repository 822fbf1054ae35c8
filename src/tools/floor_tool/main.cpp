// floor_tool: the package's work on files, for people, benchmarks and tests (DESIGN.md, The file tool).
#include "commands.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

namespace floor_features
{
namespace tool
{
namespace
{
std::vector<Command>& registry()
{
  static std::vector<Command> commands;
  return commands;
}

void printUsage(std::FILE* out)
{
  std::fprintf(out, "usage: floor_tool COMMAND [ARGS]\n\ncommands:\n");
  std::vector<Command> sorted = registry();
  std::sort(sorted.begin(), sorted.end(),
            [](const Command& a, const Command& b) { return std::strcmp(a.name, b.name) < 0; });
  for (const Command& c : sorted)
    std::fprintf(out, "  %s %s\n      %s\n", c.name, c.usage, c.summary);
  std::fprintf(out, "\nfloor_tool COMMAND --help shows a command's options.\n");
}
}  // namespace

bool registerCommand(const Command& command)
{
  registry().push_back(command);
  return true;
}

}  // namespace tool
}  // namespace floor_features

int main(int argc, char** argv)
{
  using floor_features::tool::registry;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)
  {
    floor_features::tool::printUsage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const auto& command : registry())
  {
    if (std::strcmp(command.name, argv[1]) == 0)
    {
      try
      {
        return command.run(std::vector<std::string>(argv + 2, argv + argc));
      }
      catch (const std::exception& e)
      {
        std::fprintf(stderr, "floor_tool %s: %s\n", command.name, e.what());
        return 1;
      }
    }
  }
  std::fprintf(stderr, "floor_tool: unknown command '%s'\n\n", argv[1]);
  floor_features::tool::printUsage(stderr);
  return 2;
}
