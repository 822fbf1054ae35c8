// See low_priority_worker.h.
#include "floor_features/ros/low_priority_worker.h"

#include <algorithm>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace floor_features
{
LowPriorityWorker::LowPriorityWorker(int nice)
{
  thread_ = std::thread([this, nice] { run(nice); });
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return started_; });  // lowered() is known once constructed
}

LowPriorityWorker::~LowPriorityWorker()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool LowPriorityWorker::offer(std::function<void()> job)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_job_ || !jobs_.empty() || stopping_)
      return false;
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
  return true;
}

void LowPriorityWorker::post(std::function<void()> job)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
}

void LowPriorityWorker::drain()
{
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return jobs_.empty() && !running_job_; });
}

bool LowPriorityWorker::lowered() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return lowered_;
}

void LowPriorityWorker::run(int nice)
{
  // Linux: a thread's niceness is its own (setpriority on its thread id), the process's other threads keep theirs.
  // Relative to the creator's, which the thread inherited: a manager started at nice 5 has its worker at 15.
  const id_t thread_id = static_cast<id_t>(::syscall(SYS_gettid));
  const int inherited = ::getpriority(PRIO_PROCESS, thread_id);
  const bool lowered = ::setpriority(PRIO_PROCESS, thread_id, std::min(19, inherited + nice)) == 0;
  std::unique_lock<std::mutex> lock(mutex_);
  lowered_ = lowered;
  started_ = true;
  idle_.notify_all();
  while (true)
  {
    wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
    if (jobs_.empty())
      return;  // stopping, everything posted has run
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    running_job_ = true;
    lock.unlock();
    job();
    lock.lock();
    running_job_ = false;
    if (jobs_.empty())
      idle_.notify_all();
  }
}

}  // namespace floor_features
