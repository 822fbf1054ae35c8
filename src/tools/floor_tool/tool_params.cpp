#include "tool_params.h"

#include <cstdio>

namespace floor_features
{
namespace tool
{
namespace
{
/// Whether --set NAME=VALUE is for P: always, unless `only_own` and the name is none of P's tunables.
template <class P>
bool ownsName(const std::string& name)
{
  double unused = 0.0;
  return getParam(P(), name, unused);
}

template <class P>
bool applyParams(const char* command, const ParsedArgs& args, P& params, std::string* error, bool only_own = false)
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
      if (only_own && !ownsName<P>(assignment.substr(0, equals)))
        continue;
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

bool applyToolParams(const char* command, const ParsedArgs& args, ClassifierParams& classifier, FloorMapParams& mapper,
                     std::string* error)
{
  // --set goes to the node whose tunable the name is; a name of neither is the classifier's error message.
  ClassifierParams c = classifier;
  FloorMapParams m = mapper;
  ParsedArgs for_classifier = args;
  const auto sets = args.all_values.find("--set");
  if (sets != args.all_values.end())
  {
    std::vector<std::string>& mine = for_classifier.all_values["--set"];
    mine.clear();
    for (const std::string& assignment : sets->second)
      if (!ownsName<FloorMapParams>(assignment.substr(0, assignment.find('='))))
        mine.push_back(assignment);
  }
  if (!applyParams(command, for_classifier, c, error) || !applyParams(command, args, m, error, true))
    return false;
  classifier = c;
  mapper = m;
  return true;
}

nlohmann::ordered_json changedParamsJson(const std::vector<ParamChange>& changes)
{
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const ParamChange& change : changes)
  {
    if (change.type == ParamType::kBool)
      json[change.name] = change.value != 0.0;
    else if (change.type == ParamType::kInt)
      json[change.name] = static_cast<long>(std::lround(change.value));
    else
      json[change.name] = change.value;
  }
  return json;
}

nlohmann::ordered_json classCountsJson(const std::array<int, kNumFloorClasses>& counts)
{
  nlohmann::ordered_json json;
  for (int k = 0; k < kNumFloorClasses; ++k)
    json[floorClassName(static_cast<FloorClass>(k))] = counts[k];
  return json;
}

void reportChangedParams(const char* command, const std::vector<ParamChange>& changes)
{
  if (!changes.empty())
    std::fprintf(stderr, "floor_tool %s: parameters changed from the defaults: %s\n", command,
                 describeChanges(changes).c_str());
}

}  // namespace tool
}  // namespace floor_features
