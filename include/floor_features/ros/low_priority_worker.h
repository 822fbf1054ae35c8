// Periodic work beside the frames (the calibration's drift check) on a thread of its own at a low CPU priority, so
// that a frame's classification or fusion never waits for it: on two cores the frame's thread preempts it, and the
// frame's callback only hands the job over (its data as shared pointers to const).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace floor_features
{
class LowPriorityWorker
{
public:
  /// Niceness 10: a frame's thread (nice 0) has about ten times its weight and preempts it on waking, yet on a machine
  /// loaded by other work its jobs still finish within seconds (at 19 or SCHED_IDLE they could wait for minutes).
  static constexpr int kDefaultNice = 10;

  /// Starts the thread `nice` steps nicer than the caller (at most 19).
  explicit LowPriorityWorker(int nice = kDefaultNice);
  /// Runs what was posted, then stops (a job in progress is finished, never cut).
  ~LowPriorityWorker();
  LowPriorityWorker(const LowPriorityWorker&) = delete;
  LowPriorityWorker& operator=(const LowPriorityWorker&) = delete;

  /// Decimated work: takes `job` only when the worker is idle (none running, none waiting), else false and the
  /// caller skips this time (the next due frame offers it again). Never waits for the worker.
  bool offer(std::function<void()> job);
  /// Work that must happen (saving a file): queued behind what is waiting. Never waits for the worker.
  void post(std::function<void()> job);
  /// Blocks until every job taken so far has run (shutdown, tests).
  void drain();
  /// Whether the thread's priority was lowered (false: the system refused; it runs at the caller's priority).
  bool lowered() const;

private:
  void run(int nice);

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<std::function<void()>> jobs_;
  bool running_job_ = false;
  bool stopping_ = false;
  bool lowered_ = false;
  bool started_ = false;
  std::thread thread_;
};

}  // namespace floor_features
