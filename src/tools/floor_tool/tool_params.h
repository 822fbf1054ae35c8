// floor_tool's --params FILE.yaml and --set NAME=VALUE: the nodelets' tunables by their ROS names
// (io/param_table.h), so a robot tuned live is reproduced on files.
#pragma once

#include "tool_input.h"

#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/io/param_table.h"
#include "floor_features/mapper/floor_map.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
/// --params FILE.yaml and --set NAME=VALUE (repeatable): append these to a command's specs.
std::vector<OptionSpec> paramOptionSpecs();

/// Applies --params, then every --set in order, to `params` (which holds the defaults or what the command
/// set before). Notes (e.g. "the file holds only the other node's parameters") go to stderr as
/// "floor_tool COMMAND: ..."; false and why on an unreadable file, an unknown name in --set, a bad value.
bool applyToolParams(const char* command, const ParsedArgs& args, CalibrationParams& params, std::string* error);
bool applyToolParams(const char* command, const ParsedArgs& args, ClassifierParams& params, std::string* error);
/// fuse: the classifier's and the mapper's parameters from one --params (each node its own names or namespace)
/// and --set (each name to the node it belongs to).
bool applyToolParams(const char* command, const ParsedArgs& args, ClassifierParams& classifier, FloorMapParams& mapper,
                     std::string* error);

/// The parameters that differ from the defaults, as a JSON object: {"max_rms": 0.002, ...} ({} when none).
nlohmann::ordered_json changedParamsJson(const std::vector<ParamChange>& changes);
/// Cells per class by name: {"unknown": n, "floor": n, ...}.
nlohmann::ordered_json classCountsJson(const std::array<int, kNumFloorClasses>& counts);
/// Prints "floor_tool COMMAND: parameters changed from the defaults: ..." to stderr when any are.
void reportChangedParams(const char* command, const std::vector<ParamChange>& changes);

}  // namespace tool
}  // namespace floor_features
