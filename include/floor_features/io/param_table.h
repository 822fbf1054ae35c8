// The nodelets' tunable parameters by their ROS names (cfg/*.cfg: same names, same units, same ranges) onto the
// core's CalibrationParams / ClassifierParams, in one table: dynamic_reconfigure (src/ros/reconfigure.cpp) and
// floor_tool's --params FILE.yaml / --set NAME=VALUE both go through it.
#pragma once

#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/params.h"
#include "floor_features/mapper/floor_map.h"

#include <string>
#include <vector>

namespace floor_features
{
/// Which nodelet's parameters.
enum class ParamNode
{
  kCalibration,  ///< floor_calibration (cfg/Calibration.cfg) -> CalibrationParams
  kClassifier,   ///< floor_classifier (cfg/Classifier.cfg) -> ClassifierParams
  kMapper,       ///< floor_mapper (cfg/Mapper.cfg) -> FloorMapParams
};
const char* paramNodeName(ParamNode node);  ///< "floor_calibration", "floor_classifier", "floor_mapper"

enum class ParamType
{
  kDouble,
  kInt,
  kBool
};

/// One tunable as the table knows it.
struct ParamInfo
{
  std::string name;  ///< the ROS name, e.g. "obstacle_gradient"
  ParamType type = ParamType::kDouble;
  double min = 0.0;  ///< the cfg's range (bools: 0..1)
  double max = 0.0;
  bool core = true;  ///< false: the nodelet's own (e.g. stale_timeout, frames), no core field
};

/// Every parameter of the node's cfg, the core's first, then the nodelet's own.
std::vector<ParamInfo> paramInfos(ParamNode node);
/// True for a cfg parameter that the nodelet uses itself and the core does not have (frames, drift_warn_angle,
/// drift_warn_height, stale_timeout): it means nothing on files.
bool isNodeletOnlyParam(ParamNode node, const std::string& name);

/// Sets one core parameter. False and why when `name` is no core parameter of that node (with a "did you
/// mean" suggestion, or which node it belongs to), when the value is not of its type (an integer for an int,
/// 0/1 for a bool) or when it is outside the cfg's range. `params` is unchanged on failure.
bool setParam(CalibrationParams& params, const std::string& name, double value, std::string* error);
bool setParam(ClassifierParams& params, const std::string& name, double value, std::string* error);
bool setParam(FloorMapParams& params, const std::string& name, double value, std::string* error);
/// The same from text, as on a command line or in YAML: a number, or true/false (also for bools: 1/0).
bool setParamText(CalibrationParams& params, const std::string& name, const std::string& text, std::string* error);
bool setParamText(ClassifierParams& params, const std::string& name, const std::string& text, std::string* error);
bool setParamText(FloorMapParams& params, const std::string& name, const std::string& text, std::string* error);
/// A core parameter's value (bools 0/1); false when `name` is none.
bool getParam(const CalibrationParams& params, const std::string& name, double& value);
bool getParam(const ClassifierParams& params, const std::string& name, double& value);
bool getParam(const FloorMapParams& params, const std::string& name, double& value);

/// A core parameter that differs from its default.
struct ParamChange
{
  std::string name;
  ParamType type = ParamType::kDouble;
  double value = 0.0;
  double default_value = 0.0;
};
std::vector<ParamChange> changedParams(const CalibrationParams& params);
std::vector<ParamChange> changedParams(const ClassifierParams& params);
std::vector<ParamChange> changedParams(const FloorMapParams& params);
/// "obstacle_gradient=0.03 (default 0.035), max_rms=0.002 (default 0.015)"; empty when nothing changed.
std::string describeChanges(const std::vector<ParamChange>& changes);
/// A value as YAML and JSON write it: "0.03", "3", "true".
std::string formatParamValue(ParamType type, double value);

/// What applying a parameter file did.
struct ParamFileReport
{
  std::string section;               ///< the namespace used, e.g. "/camera/floor_classifier"; "/" for a flat file
  std::vector<std::string> applied;  ///< names set from the file
  std::vector<std::string> ignored;  ///< names in that section that are no core tunable (input, groups, ...)
  std::string note;                  ///< e.g. that the file holds only the other node's parameters
};

/// Applies a YAML parameter file as `rosparam dump` or `dynparam dump` writes it (README, Files without ROS):
///  - flat (`obstacle_gradient: 0.02`, as dumped for one node; dynparam's `groups:` and other non-tunable or
///    non-scalar entries are ignored);
///  - nested by namespace (`camera: {floor_classifier: {...}, floor_calibration: {...}}`): the entries of the
///    map whose last path component contains "calibration" (for CalibrationParams), "classifier" (for
///    ClassifierParams) or "mapper" (for FloorMapParams) are used, nothing else; two such maps are an error.
/// A flat file holding only the other node's names applies nothing (see report.note); a flat file holding both
/// nodes' names cannot say whose `max_height` it is: that name is an error there. A tunable with a value of the
/// wrong type or out of range, or an unknown name one or two letters from a tunable (a typo), is an error.
bool applyParamFile(const std::string& path, CalibrationParams& params, std::string* error,
                    ParamFileReport* report = nullptr);
bool applyParamFile(const std::string& path, ClassifierParams& params, std::string* error,
                    ParamFileReport* report = nullptr);
bool applyParamFile(const std::string& path, FloorMapParams& params, std::string* error,
                    ParamFileReport* report = nullptr);
/// The same on YAML text (`source` names it in messages).
bool applyParamYaml(const std::string& yaml, const std::string& source, CalibrationParams& params, std::string* error,
                    ParamFileReport* report = nullptr);
bool applyParamYaml(const std::string& yaml, const std::string& source, ClassifierParams& params, std::string* error,
                    ParamFileReport* report = nullptr);
bool applyParamYaml(const std::string& yaml, const std::string& source, FloorMapParams& params, std::string* error,
                    ParamFileReport* report = nullptr);

}  // namespace floor_features
