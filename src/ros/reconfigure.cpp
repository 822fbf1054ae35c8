#include "floor_features/ros/reconfigure.h"

#include "floor_features/io/param_table.h"

#include <boost/any.hpp>

#include <stdexcept>
#include <string>

namespace floor_features
{
namespace
{
/// A generated config's value as the table takes it (bools 0/1).
double configValue(const boost::any& value, const std::string& name)
{
  if (const double* d = boost::any_cast<double>(&value))
    return *d;
  if (const int* i = boost::any_cast<int>(&value))
    return *i;
  if (const bool* b = boost::any_cast<bool>(&value))
    return *b ? 1.0 : 0.0;
  throw std::logic_error("cfg parameter '" + name + "' is not a number or a bool");
}

/// Every parameter of the config through the one table (io/param_rows.cpp) by its name; the nodelet-only
/// ones (frames, drift_warn_*, stale_timeout) are the nodelets' to read. dynamic_reconfigure has clamped the
/// values to the cfg's ranges, which param_table_test keeps equal to the table's: nothing here can be refused.
template <class Config, class Params>
Params paramsFromConfig(const Config& config, Params params, ParamNode node)
{
  for (const auto& description : Config::__getParamDescriptions__())
  {
    if (isNodeletOnlyParam(node, description->name))
      continue;
    boost::any value;
    description->getValue(config, value);
    std::string error;
    if (!setParam(params, description->name, configValue(value, description->name), &error))
      throw std::logic_error("cfg/*.cfg and io/param_rows.cpp disagree: " + error);
  }
  return params;
}
}  // namespace

FloorMapParams mapperParamsFromConfig(const MapperConfig& config, FloorMapParams params)
{
  return paramsFromConfig(config, params, ParamNode::kMapper);
}

ClassifierParams classifierParamsFromConfig(const ClassifierConfig& config, ClassifierParams params)
{
  return paramsFromConfig(config, params, ParamNode::kClassifier);
}

CalibrationParams calibrationParamsFromConfig(const CalibrationConfig& config, CalibrationParams params)
{
  return paramsFromConfig(config, params, ParamNode::kCalibration);
}

}  // namespace floor_features
