// Faults: reconfigure storms while frames flow, nodelets unloaded and reloaded in a running
// manager, and a manager shut down with SIGINT while frames flow (exit 0, no 'terminate called', no
// boost::lock_error, no sanitizer or segfault report in its output).
#include <dynamic_reconfigure/Reconfigure.h>
#include "support/wait_for.h"

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <ros/ros.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
using floor_features::test::waitFor;

// The latest costmap of a classifier, with how many drivable cells it had.
class CostmapWatch
{
public:
  explicit CostmapWatch(const std::string& topic)
  {
    sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(topic, 5,
                                                  [this](const nav_msgs::OccupancyGrid::ConstPtr& map)
                                                  {
                                                    int drivable = 0;
                                                    for (const std::int8_t cost : map->data)
                                                      drivable += cost >= 0 && cost < 100 ? 1 : 0;
                                                    std::lock_guard<std::mutex> lock(mutex_);
                                                    last_ = map;
                                                    drivable_ = drivable;
                                                    ++count_;
                                                    last_wall_ = ros::WallTime::now();
                                                  });
  }
  int count()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  int drivable()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return drivable_;
  }
  double resolution()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_ ? last_->info.resolution : 0.0;
  }
  // A drivable map that arrived after `after` (wall time).
  bool drivableSince(const ros::WallTime& after)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_ && last_wall_ > after && drivable_ > 500;
  }

private:
  ros::NodeHandle nh_;
  std::mutex mutex_;
  nav_msgs::OccupancyGrid::ConstPtr last_;
  int drivable_ = 0;
  int count_ = 0;
  ros::WallTime last_wall_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber sub_;
};

bool reconfigure(const std::string& node, const std::string& name, double value)
{
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter parameter;
  parameter.name = name;
  parameter.value = value;
  srv.request.config.doubles.push_back(parameter);
  return ros::service::call(node + "/set_parameters", srv);
}

bool unload(const std::string& manager, const std::string& name)
{
  nodelet::NodeletUnload srv;
  srv.request.name = name;
  return ros::service::call(manager + "/unload_nodelet", srv) && srv.response.success;
}

bool load(const std::string& manager, const std::string& name, const std::string& type)
{
  nodelet::NodeletLoad srv;
  srv.request.name = name;
  srv.request.type = type;
  return ros::service::call(manager + "/load_nodelet", srv) && srv.response.success;
}

TEST(Faults, ClassifyingAtAll)
{
  CostmapWatch maps("/camera/floor_classifier/costmap");
  ASSERT_TRUE(waitFor([&] { return maps.drivable() > 500; }, 90.0)) << "no drivable map: calibration or classifier";
}

TEST(Faults, ReconfigureStormWhileFramesFlow)
{
  CostmapWatch maps("/camera/floor_classifier/costmap");
  ASSERT_TRUE(waitFor([&] { return maps.drivable() > 500; }, 30.0));
  const int before = maps.count();
  std::atomic<int> failed { 0 };
  std::atomic<int> calls { 0 };
  // Two clients at once, each changing the grid (new buffers in the classifier) and the thresholds.
  auto storm = [&](int client)
  {
    for (int i = 0; i < 40 && ros::ok(); ++i)
    {
      const bool coarse = (i + client) % 2 == 0;
      failed += reconfigure("/camera/floor_classifier", "resolution", coarse ? 0.04 : 0.02) ? 0 : 1;
      failed += reconfigure("/camera/floor_classifier", "bump_gradient", coarse ? 0.012 : 0.010) ? 0 : 1;
      failed += reconfigure("/camera/floor_classifier", "stale_timeout", coarse ? 0.6 : 0.5) ? 0 : 1;
      calls += 3;
    }
  };
  std::thread first(storm, 0), second(storm, 1);
  first.join();
  second.join();
  EXPECT_EQ(failed, 0) << "of " << calls << " reconfigure calls";
  EXPECT_GT(maps.count() - before, 10) << "maps stopped during the storm";
  // The last word is 2 cm, and the map follows it.
  ASSERT_TRUE(reconfigure("/camera/floor_classifier", "resolution", 0.02));
  EXPECT_TRUE(waitFor([&] { return std::abs(maps.resolution() - 0.02) < 1e-6 && maps.drivable() > 500; }, 10.0));
}

TEST(Faults, ClassifierUnloadedAndReloaded)
{
  CostmapWatch maps("/camera/floor_classifier/costmap");
  ASSERT_TRUE(waitFor([&] { return maps.drivable() > 500; }, 30.0));
  for (int round = 0; round < 3; ++round)
  {
    SCOPED_TRACE("round " + std::to_string(round));
    ASSERT_TRUE(unload("/camera/manager", "/camera/floor_classifier"));
    ros::WallDuration(0.5).sleep();
    const int count = maps.count();
    ros::WallDuration(0.5).sleep();
    EXPECT_EQ(maps.count(), count) << "maps from an unloaded classifier";
    const ros::WallTime reloaded = ros::WallTime::now();
    ASSERT_TRUE(load("/camera/manager", "/camera/floor_classifier", "floor_features/floor_classifier"));
    EXPECT_TRUE(waitFor([&] { return maps.drivableSince(reloaded); }, 20.0)) << "no map after the reload";
  }
}

TEST(Faults, CameraUnloadedAndReloaded)
{
  CostmapWatch maps("/camera/floor_classifier/costmap");
  ASSERT_TRUE(waitFor([&] { return maps.drivable() > 500; }, 30.0));
  ASSERT_TRUE(unload("/camera/manager", "/camera/scene_player"));
  // The camera is gone: within the stale timeout (0.5 s) plus margin, everything unknown.
  EXPECT_TRUE(waitFor([&] { return maps.drivable() == 0; }, 3.0));
  // The parameters of the launch file are still on the server: the same camera comes back.
  const ros::WallTime reloaded = ros::WallTime::now();
  ASSERT_TRUE(load("/camera/manager", "/camera/scene_player", "floor_features/scene_player"));
  EXPECT_TRUE(waitFor([&] { return maps.drivableSince(reloaded); }, 30.0));
}

TEST(Faults, ManagerShutsDownCleanlyWhileFramesFlow)
{
  // Our own manager, so the test can stop it and read everything it printed.
  const std::string log_path = "/tmp/floor_features_faults_manager_" + std::to_string(getpid()) + ".log";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0)
  {
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    setpgid(0, 0);  // not in rostest's process group: only this test signals it
    execlp("rosrun", "rosrun", "nodelet", "nodelet", "manager", "__name:=manager", "__ns:=/shutdown_check",
           static_cast<char*>(nullptr));
    _exit(127);
  }
  // Whatever fails below, the manager does not outlive the test.
  struct KillOnExit
  {
    pid_t pid;
    ~KillOnExit()
    {
      if (pid > 0 && waitpid(pid, nullptr, WNOHANG) == 0)
      {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
      }
    }
  } guard { pid };
  ros::param::set("/shutdown_check/scene_player/scene",
                  std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/level_floor.yaml");
  ros::param::set("/shutdown_check/scene_player/frames", 1);
  ASSERT_TRUE(ros::service::waitForService("/shutdown_check/manager/load_nodelet", ros::Duration(30.0)));
  ASSERT_TRUE(load("/shutdown_check/manager", "/shutdown_check/scene_player", "floor_features/scene_player"));
  ASSERT_TRUE(load("/shutdown_check/manager", "/shutdown_check/floor_classifier", "floor_features/floor_classifier"));
  {
    // The tf comes from the main pipeline's calibration (same camera frame).
    CostmapWatch maps("/shutdown_check/floor_classifier/costmap");
    EXPECT_TRUE(waitFor([&] { return maps.drivable() > 500; }, 30.0)) << "the second manager does not classify";
  }
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  bool exited = false;
  ASSERT_TRUE(waitFor(
      [&]
      {
        exited = exited || waitpid(pid, &status, WNOHANG) == pid;
        return exited;
      },
      20.0))
      << "the manager did not exit within 20 s of SIGINT";
  std::ifstream file(log_path);
  std::stringstream log;
  log << file.rdbuf();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ", signal "
      << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "; log:\n"
      << log.str();
  for (const char* bad : { "terminate called", "lock_error", "Segmentation", "Aborted", "ERROR: AddressSanitizer",
                           "ThreadSanitizer", "pure virtual" })
    EXPECT_EQ(log.str().find(bad), std::string::npos) << "'" << bad << "' in the manager's output:\n" << log.str();
  std::remove(log_path.c_str());
  guard.pid = -1;  // reaped
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "faults_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
