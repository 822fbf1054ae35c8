#include "floor_features/mapper/input_health.h"

#include "floor_features/common/validation.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace floor_features
{
namespace
{
std::string seconds(double s)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << s << " s";
  return text.str();
}

std::string forgetText(double radius_m)
{
  if (radius_m <= 0.0)
    return "remembered floor unknown";
  std::ostringstream text;
  text << "remembered floor within " << std::fixed << std::setprecision(1) << radius_m << " m unknown";
  return text.str();
}
}  // namespace

std::string MapperInputHealthParams::validate() const
{
  Reasons why;
  if (!isWithin(stale_s, 0.0, 3600.0) || stale_s <= 0.0)
    why.add() << "stale_s must be within (0, 3600] s (" << stale_s << ")";
  if (!isWithin(tf_lost_s, 0.0, 3600.0) || tf_lost_s <= 0.0)
    why.add() << "tf_lost_s must be within (0, 3600] s (" << tf_lost_s << ")";
  why.within(forget_radius_m, 0.0, 1000.0, "forget_radius_m", "m");
  return why.str();
}

MapperInputHealth::MapperInputHealth(const MapperInputHealthParams& params)
{
  setParams(params);
}

void MapperInputHealth::setParams(const MapperInputHealthParams& params)
{
  const std::string why = params.validate();
  if (!why.empty())
    throw std::invalid_argument("MapperInputHealth: " + why);
  params_ = params;
}

void MapperInputHealth::gridFused(double now_s)
{
  had_grid_ = true;
  last_grid_s_ = now_s;
}

void MapperInputHealth::transformFound(double now_s)
{
  had_transform_ = true;
  last_transform_s_ = std::max(last_transform_s_, now_s);
}

void MapperInputHealth::calibrationFault(const std::string& source_name, const std::string& fault)
{
  if (fault.empty())
    faults_.erase(source_name);
  else
    faults_[source_name] = fault;
}

MapperInputHealth::Verdict MapperInputHealth::check(double now_s) const
{
  Verdict verdict;
  const double near_m = params_.forget_radius_m;
  if (!faults_.empty())
  {
    verdict.degraded = true;
    verdict.level = Level::kError;
    verdict.forget = Forget::kNearRobot;
    verdict.forget_radius_m = near_m;
    std::string text = "calibration";
    if (faults_.size() > 1 || !faults_.begin()->first.empty())
      text += " " + faults_.begin()->first;
    verdict.reason = text + ": " + faults_.begin()->second + "; " + forgetText(near_m);
    return verdict;
  }
  const double without_tf_s = now_s - last_transform_s_;
  if (had_transform_ && without_tf_s > params_.tf_lost_s)
  {
    verdict.degraded = true;
    verdict.level = Level::kError;
    verdict.forget = Forget::kAll;
    verdict.reason = transform_name_ + " lost for " + seconds(without_tf_s) + " (tf_lost_timeout " +
                     seconds(params_.tf_lost_s) + "): " + forgetText(0.0);
    return verdict;
  }
  const double without_grid_s = now_s - last_grid_s_;
  if (had_grid_ && without_grid_s > params_.stale_s)
  {
    verdict.degraded = true;
    verdict.level = Level::kWarn;
    verdict.forget = Forget::kNearRobot;
    verdict.forget_radius_m = near_m;
    verdict.reason = "no grid for " + seconds(without_grid_s) + " (stale_timeout " + seconds(params_.stale_s) +
                     "): " + forgetText(near_m);
    return verdict;
  }
  return verdict;
}

const char* levelName(MapperInputHealth::Level level)
{
  switch (level)
  {
    case MapperInputHealth::Level::kOk:
      return "OK";
    case MapperInputHealth::Level::kWarn:
      return "WARN";
    case MapperInputHealth::Level::kError:
      return "ERROR";
  }
  return "";
}

}  // namespace floor_features
