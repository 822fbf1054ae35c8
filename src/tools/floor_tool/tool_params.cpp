#include "tool_params.h"

#include <cstdio>

namespace floor_features
{
namespace tool
{
namespace
{
template <class P>
bool applyParams(const char* command, const ParsedArgs& args, P& params, std::string* error)
{
  P result = params;
  if (args.has("--params"))
  {
    ParamFileReport report;
    if (!applyParamFile(args.value("--params"), result, error, &report))
      return false;
    if (!report.note.empty())
      std::fprintf(stderr, "floor_tool %s: %s\n", command, report.note.c_str());
  }
  const auto sets = args.all_values.find("--set");
  if (sets != args.all_values.end())
    for (const std::string& assignment : sets->second)
    {
      const std::size_t equals = assignment.find('=');
      if (equals == std::string::npos || equals == 0)
      {
        *error = "--set wants NAME=VALUE, not '" + assignment + "'";
        return false;
      }
      std::string why;
      if (!setParamText(result, assignment.substr(0, equals), assignment.substr(equals + 1), &why))
      {
        *error = "--set " + assignment + ": " + why;
        return false;
      }
    }
  params = result;
  return true;
}
}  // namespace

std::vector<OptionSpec> paramOptionSpecs()
{
  return { { "--params", true, "FILE.yaml",
             "the nodelet's parameters as `rosparam dump` or `dynparam dump` writes them (ROS names and units)" },
           { "--set", true, "NAME=VALUE", "one parameter by its ROS name, after --params (repeatable)" } };
}

bool applyToolParams(const char* command, const ParsedArgs& args, CalibrationParams& params, std::string* error)
{
  return applyParams(command, args, params, error);
}

bool applyToolParams(const char* command, const ParsedArgs& args, ClassifierParams& params, std::string* error)
{
  return applyParams(command, args, params, error);
}

std::string changedParamsJson(const std::vector<ParamChange>& changes)
{
  std::string out = "{";
  for (std::size_t i = 0; i < changes.size(); ++i)
    out += (i ? ", \"" : "\"") + changes[i].name + "\": " + formatParamValue(changes[i].type, changes[i].value);
  return out + "}";
}

void reportChangedParams(const char* command, const std::vector<ParamChange>& changes)
{
  if (!changes.empty())
    std::fprintf(stderr, "floor_tool %s: parameters changed from the defaults: %s\n", command,
                 describeChanges(changes).c_str());
}

}  // namespace tool
}  // namespace floor_features
