#include "command_line.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace floor_features
{
namespace tool_common
{
namespace
{
std::vector<Command>& registry()
{
  static std::vector<Command> commands;
  return commands;
}

void printUsage(std::FILE* out, const char* usage_line, const char* usage_footer)
{
  std::fprintf(out, "%s\n\ncommands:\n", usage_line);
  std::vector<Command> sorted = registry();
  std::sort(sorted.begin(), sorted.end(),
            [](const Command& a, const Command& b) { return std::strcmp(a.name, b.name) < 0; });
  for (const Command& c : sorted)
    std::fprintf(out, "  %s %s\n      %s\n", c.name, c.usage, c.summary);
  std::fprintf(out, "\n%s\n", usage_footer);
}
}  // namespace

bool registerCommand(const Command& command)
{
  registry().push_back(command);
  return true;
}

int runCommandLine(const char* tool, const char* usage_line, const char* usage_footer, int argc, char** argv,
                   const std::string& missing_command, const std::string& missing_hint)
{
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)
  {
    printUsage(argc < 2 ? stderr : stdout, usage_line, usage_footer);
    return argc < 2 ? 2 : 0;
  }
  for (const Command& command : registry())
  {
    if (std::strcmp(command.name, argv[1]) != 0)
      continue;
    try
    {
      return command.run(std::vector<std::string>(argv + 2, argv + argc));
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "%s %s: %s\n", tool, command.name, e.what());
      return 1;
    }
  }
  if (!missing_command.empty() && missing_command == argv[1])
  {
    std::fprintf(stderr, "%s: %s\n", tool, missing_hint.c_str());
    return 2;
  }
  std::fprintf(stderr, "%s: unknown command '%s'\n\n", tool, argv[1]);
  printUsage(stderr, usage_line, usage_footer);
  return 2;
}

double parseNumber(const std::string& text, const char* what)
{
  std::size_t used = 0;
  double value = 0.0;
  try
  {
    value = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value))
    throw std::invalid_argument(std::string(what) + " must be a number, not '" + text + "'");
  return value;
}

}  // namespace tool_common
}  // namespace floor_features
