// An expected wait at start-up, said as such.
#pragma once

#include <chrono>
#include <mutex>

namespace floor_features
{
/// Waiting for the first camera_info or the first calibration is the normal start of a pipeline, not a fault:
/// said once at INFO, then as a WARN (every `warn_period_s`) only when it lasts longer than `warn_after_s`. ERROR
/// stays for faults (a camera_info that stops coming, a transform lost after it was there).
class StartupWait
{
public:
  enum class Say
  {
    kNothing,
    kInfo,  ///< the first time
    kWarn   ///< it lasts unusually long
  };

  explicit StartupWait(double warn_after_s = 30.0, double warn_period_s = 10.0)
    : warn_after_s_(warn_after_s), warn_period_s_(warn_period_s)
  {
  }

  /// Called each time the wait shows (a frame that cannot be used for it): what to log now.
  Say tick()
  {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!started_)
    {
      started_ = true;
      since_ = now;
      return Say::kInfo;
    }
    if (seconds(now - since_) < warn_after_s_ || (warned_ && seconds(now - last_warn_) < warn_period_s_))
      return Say::kNothing;
    warned_ = true;
    last_warn_ = now;
    return Say::kWarn;
  }

  /// How long it has lasted [s] (0 before the first tick).
  double waitedS() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return started_ ? seconds(std::chrono::steady_clock::now() - since_) : 0.0;
  }

private:
  static double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

  const double warn_after_s_;
  const double warn_period_s_;
  mutable std::mutex mutex_;
  bool started_ = false;
  bool warned_ = false;
  std::chrono::steady_clock::time_point since_, last_warn_;
};

}  // namespace floor_features
