#include "floor_features/imu/knock_detector.h"
#include "floor_features/common/angles.h"

#include "floor_features/common/validation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace floor_features
{
namespace
{
}

std::string KnockDetectorParams::validate() const
{
  Reasons why;
  why.check(min_floor_drift_rad > 0.0 && min_floor_drift_rad < 0.5, "min_floor_drift_rad must be in (0, 0.5) rad");
  why.check(max_gravity_share > 0.0 && max_gravity_share < 1.0, "max_gravity_share must be in (0, 1)");
  why.check(confirmations >= 1, "confirmations must be >= 1");
  return why.str();
}

KnockDetector::KnockDetector(const KnockDetectorParams& params)
{
  setParams(params);
}

void KnockDetector::setParams(const KnockDetectorParams& params)
{
  const std::string why = params.validate();
  if (!why.empty())
    throw std::invalid_argument(why);
  params_ = params;
}

bool KnockDetector::check(double floor_drift_rad, double gravity_move_rad)
{
  if (knocked_)
    return true;
  const bool looks_knocked = std::isfinite(floor_drift_rad) && std::isfinite(gravity_move_rad) &&
                             floor_drift_rad > params_.min_floor_drift_rad &&
                             gravity_move_rad < params_.max_gravity_share * floor_drift_rad;
  in_a_row_ = looks_knocked ? in_a_row_ + 1 : 0;
  if (in_a_row_ >= params_.confirmations)
  {
    knocked_ = true;
    std::ostringstream text;
    text.precision(3);
    text << "camera knocked: the floor moved " << floor_drift_rad * kRadToDeg << " deg from the calibration while "
         << "gravity moved " << gravity_move_rad * kRadToDeg << " deg";
    reason_ = text.str();
  }
  return knocked_;
}

void KnockDetector::reset()
{
  in_a_row_ = 0;
  knocked_ = false;
  reason_.clear();
}

}  // namespace floor_features
