#include "floor_features/imu/gravity_estimator.h"

#include "floor_features/common/angles.h"
#include "floor_features/common/validation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace floor_features
{
std::string GravityEstimatorParams::validate() const
{
  Reasons why;
  why.check(rest_window_s > 0.0 && rest_window_s <= 10.0, "rest_window_s must be in (0, 10] s");
  why.check(max_rest_rate_rad_s > 0.0, "max_rest_rate_rad_s must be > 0");
  why.check(max_rest_accel_error_m_s2 > 0.0, "max_rest_accel_error_m_s2 must be > 0");
  why.check(max_rest_spread_rad > 0.0 && max_rest_spread_rad < 0.5, "max_rest_spread_rad must be in (0, 0.5) rad");
  why.check(imu_timeout_s > 0.0, "imu_timeout_s must be > 0");
  why.check(smoothing_s >= 0.0, "smoothing_s must be >= 0");
  why.check(gravity_m_s2 > 1.0 && gravity_m_s2 < 20.0, "gravity_m_s2 must be in (1, 20) m/s^2");
  return why.str();
}

GravityEstimator::GravityEstimator(const GravityEstimatorParams& params)
{
  setParams(params);
}

void GravityEstimator::setParams(const GravityEstimatorParams& params)
{
  const std::string why = params.validate();
  if (!why.empty())
    throw std::invalid_argument(why);
  params_ = params;
}

void GravityEstimator::reset()
{
  window_.clear();
  smoothed_.setZero();
  last_stamp_s_ = 0.0;
  samples_seen_ = 0;
}

bool GravityEstimator::add(const ImuSample& sample, std::string* why)
{
  auto refuse = [&](const std::string& text)
  {
    if (why)
      *why = text;
    return false;
  };
  if (!std::isfinite(sample.stamp_s) || !sample.accel_optical.allFinite() ||
      (sample.rate_known && !sample.rate_optical.allFinite()))
    return refuse("IMU sample not finite");
  const double magnitude = sample.accel_optical.norm();
  if (magnitude < 0.5 * params_.gravity_m_s2 || magnitude > 2.0 * params_.gravity_m_s2)
    return refuse("IMU acceleration of " + std::to_string(magnitude) +
                  " m/s^2 is far from gravity (free fall, a crash, or not in m/s^2)");
  if (samples_seen_ > 0 && sample.stamp_s < last_stamp_s_)
  {
    // Time went backwards (a bag looping, a restarted driver): the old window says nothing about now.
    window_.clear();
    smoothed_.setZero();
  }
  const Eigen::Vector3d up = sample.accel_optical / magnitude;
  if (smoothed_.isZero() || params_.smoothing_s <= 0.0)
    smoothed_ = up;
  else
  {
    const double dt = std::max(0.0, sample.stamp_s - last_stamp_s_);
    const double alpha = 1.0 - std::exp(-dt / params_.smoothing_s);
    smoothed_ = (smoothed_ + alpha * (up - smoothed_)).normalized();
  }
  window_.push_back(sample);
  const double oldest_kept_s = sample.stamp_s - params_.rest_window_s;
  // The window keeps one sample at or before its start, so "full" means it spans rest_window_s.
  std::size_t drop = 0;
  while (drop + 1 < window_.size() && window_[drop + 1].stamp_s <= oldest_kept_s)
    ++drop;
  window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(drop));
  last_stamp_s_ = sample.stamp_s;
  ++samples_seen_;
  return true;
}

bool GravityEstimator::fresh(double now_s) const
{
  return samples_seen_ > 0 && now_s - last_stamp_s_ <= params_.imu_timeout_s;
}

bool GravityEstimator::settling(double now_s) const
{
  return fresh(now_s) && (window_.empty() || last_stamp_s_ - window_.front().stamp_s < params_.rest_window_s);
}

Eigen::Vector3d GravityEstimator::up() const
{
  return smoothed_;
}

Eigen::Vector3d GravityEstimator::restUp() const
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const ImuSample& s : window_)
    sum += s.accel_optical.normalized();
  return sum.isZero() ? sum : sum.normalized();
}

std::string GravityEstimator::notAtRestReason(double now_s) const
{
  if (samples_seen_ == 0)
    return "no IMU sample";
  if (!fresh(now_s))
  {
    std::ostringstream text;
    text.precision(2);
    text << "IMU lost (no sample for " << now_s - last_stamp_s_ << " s)";
    return text.str();
  }
  if (settling(now_s))
    return "not enough IMU samples yet to tell rest";
  const Eigen::Vector3d mean = restUp();
  // Rate and acceleration: the worst sample (a turn or a start shows in each sample). The direction: the rms
  // spread about the mean, so per-sample noise (a MEMS accelerometer's ~0.1 deg) averages out while a rocking
  // seat does not.
  double worst_rate = 0.0, worst_accel = 0.0, spread_sq = 0.0;
  for (const ImuSample& s : window_)
  {
    if (s.rate_known)
      worst_rate = std::max(worst_rate, s.rate_optical.norm());
    worst_accel = std::max(worst_accel, std::abs(s.accel_optical.norm() - params_.gravity_m_s2));
    const Eigen::Vector3d up = s.accel_optical.normalized();
    const double angle = angleBetweenVectors(up, mean);
    spread_sq += angle * angle;
  }
  const double worst_spread = std::sqrt(spread_sq / static_cast<double>(window_.size()));
  std::ostringstream text;
  text.precision(3);
  if (worst_rate > params_.max_rest_rate_rad_s)
    text << "moving: turning at " << worst_rate << " rad/s (at rest below " << params_.max_rest_rate_rad_s << ")";
  else if (worst_accel > params_.max_rest_accel_error_m_s2)
    text << "moving: accelerating, |a| off g by " << worst_accel << " m/s^2 (at rest within "
         << params_.max_rest_accel_error_m_s2 << ")";
  else if (worst_spread > params_.max_rest_spread_rad)
    text << "moving: gravity's direction wanders by " << worst_spread << " rad rms (at rest within "
         << params_.max_rest_spread_rad << ")";
  return text.str();
}

bool GravityEstimator::atRest(double now_s) const
{
  return notAtRestReason(now_s).empty();
}

void GravityCollector::add(const Frame& frame)
{
  if (!frame.received)
    return;
  received_ = true;
  rest_last_ = frame.at_rest;
  settling_last_ = frame.settling;
  if (ruled_out_)
    return;
  if (!frame.on_camera)
  {
    ruled_out_ = true;
    why_not_ = "the IMU (" + frame.frame_id +
               ") is on the robot: it reaches the camera through this calibration's own transform, so it cannot "
               "give the camera's pitch and roll";
  }
  else if (frame.at_rest)
  {
    sum_ += frame.rest_up;
    ++rest_frames_;
  }
  else if (!frame.settling)
  {
    ruled_out_ = true;
    why_not_ = frame.not_at_rest;
  }
}

Eigen::Vector3d GravityCollector::up() const
{
  if (ruled_out_ || !rest_last_ || rest_frames_ == 0 || sum_.isZero())
    return Eigen::Vector3d::Zero();
  return sum_.normalized();
}

std::string GravityCollector::note() const
{
  if (!received_)
    return "no IMU";
  if (!up().isZero())
    return "used: pitch and roll from gravity";
  if (ruled_out_)
    return "not used: " + why_not_;
  return "not used: the IMU was not at rest at the last frame";
}

}  // namespace floor_features
