// A log throttle per nodelet instance.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace floor_features
{
/// rosconsole's *_THROTTLE macros keep one timer per call site for the whole process, so two instances of a
/// nodelet in one manager (a front and a rear camera) would silence each other's errors. Each instance keeps
/// one of these instead, with a timer per kind of message.
class LogThrottle
{
public:
  /// True when `kind` was let through `period_s` or more ago, or never: the caller logs then.
  bool pass(const std::string& kind, double period_s)
  {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = last_.find(kind);
    if (it != last_.end() && now - it->second < std::chrono::duration<double>(period_s))
      return false;
    last_[kind] = now;
    return true;
  }

private:
  std::mutex mutex_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace floor_features
