// LowPriorityWorker: jobs run on its own thread at a low priority; offer() never queues behind a job (the
// caller skips), post() always runs; nothing taken is lost at destruction.
#include "floor_features/ros/low_priority_worker.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <future>
#include <thread>
#include <vector>

namespace floor_features
{
namespace
{
int threadNice()
{
  return ::getpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)));
}

TEST(LowPriorityWorker, RunsAnOfferedJobOnItsOwnThreadAtALowPriority)
{
  const int caller_nice = threadNice();
  LowPriorityWorker worker;
  ASSERT_TRUE(worker.lowered());
  std::thread::id ran_on;
  int job_nice = 0;
  ASSERT_TRUE(worker.offer(
      [&]
      {
        ran_on = std::this_thread::get_id();
        job_nice = threadNice();
      }));
  worker.drain();
  EXPECT_NE(ran_on, std::this_thread::get_id());
  EXPECT_EQ(job_nice, std::min(19, caller_nice + LowPriorityWorker::kDefaultNice));
  EXPECT_EQ(threadNice(), caller_nice);  // the caller's thread keeps its priority
}

TEST(LowPriorityWorker, AnOfferWhileAJobRunsOrWaitsIsRefusedAPostIsNot)
{
  LowPriorityWorker worker;
  std::promise<void> started, release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> ran { 0 };
  ASSERT_TRUE(worker.offer(
      [&]
      {
        started.set_value();
        released.wait();
        ++ran;
      }));
  started.get_future().wait();
  EXPECT_FALSE(worker.offer([&] { ran += 100; }));  // busy: skipped, not queued
  worker.post([&] { ran += 10; });                  // must happen: queued
  EXPECT_FALSE(worker.offer([&] { ran += 100; }));  // a job waits: skipped
  release.set_value();
  worker.drain();
  EXPECT_EQ(ran.load(), 11);
  EXPECT_TRUE(worker.offer([&] { ++ran; }));  // idle again
  worker.drain();
  EXPECT_EQ(ran.load(), 12);
}

TEST(LowPriorityWorker, PostedJobsRunInOrderAndAllRunBeforeItIsGone)
{
  std::vector<int> order;
  {
    LowPriorityWorker worker;
    for (int i = 0; i < 5; ++i)
      worker.post([&order, i] { order.push_back(i); });
  }
  EXPECT_EQ(order, (std::vector<int> { 0, 1, 2, 3, 4 }));
}

}  // namespace
}  // namespace floor_features
