// An input topic that nothing arrives on, said with its name.
#pragma once

#include <atomic>
#include <mutex>
#include <sstream>
#include <string>

namespace floor_features
{
/// With another driver (launch driver:=none) the commonest set-up fault is an input topic nothing publishes on: a
/// wrong depth_topic, a driver in another namespace, a transport nobody sends. The pipeline then stays quiet and
/// blind, so after `warn_after_s` without a message, and then every `warn_period_s`, check() returns a warning that
/// names the topic, its publishers and what to check. The first message ends the wait for good (until the topic
/// is subscribed again): a camera that stops later is the staleness checks' business.
class TopicWait
{
public:
  explicit TopicWait(double warn_after_s = 5.0, double warn_period_s = 30.0)
    : warn_after_s_(warn_after_s), warn_period_s_(warn_period_s)
  {
  }

  /// The wait begins: `topic` as subscribed (resolved, with its transport's suffix), `hint` what follows and what to
  /// check (e.g. the launch args that name the topic), at `now_s` [s, any steady clock].
  void subscribed(const std::string& topic, const std::string& hint, double now_s)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    topic_ = topic;
    hint_ = hint;
    since_s_ = now_s;
    next_warn_s_ = now_s + warn_after_s_;
    waiting_ = true;
    received_ = false;
  }

  /// The subscription is dropped (a lazy nodelet without subscribers): nothing to say until subscribed again.
  void unsubscribed()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    waiting_ = false;
  }

  /// A message arrived: cheap, for every frame.
  void received() { received_.store(true, std::memory_order_relaxed); }

  /// The warning to log now, or "" (called periodically; `publishers` the topic has now).
  std::string check(double now_s, int publishers)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!waiting_ || received_.load(std::memory_order_relaxed))
    {
      waiting_ = waiting_ && !received_.load(std::memory_order_relaxed);
      return "";
    }
    if (now_s < next_warn_s_)
      return "";
    next_warn_s_ = now_s + warn_period_s_;
    std::ostringstream text;
    text.precision(0);
    text << std::fixed << "no message on " << topic_ << " in the " << (now_s - since_s_) << " s since subscribing ("
         << (publishers == 0 ? std::string("no publisher")
                             : std::to_string(publishers) + (publishers == 1 ? " publisher" : " publishers") +
                                   ", but nothing arrived")
         << "): " << hint_;
    return text.str();
  }

  /// Whether the topic is subscribed and nothing has arrived yet.
  bool waiting() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return waiting_ && !received_.load(std::memory_order_relaxed);
  }

  std::string topic() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return topic_;
  }

private:
  const double warn_after_s_;
  const double warn_period_s_;
  mutable std::mutex mutex_;
  std::string topic_, hint_;
  double since_s_ = 0.0;
  double next_warn_s_ = 0.0;
  bool waiting_ = false;
  std::atomic<bool> received_ { false };
};

}  // namespace floor_features
