// A normal demo start-up logs no ERROR (startup_logs.test). The test node may start after the nodelets
// have logged their first lines, so it reads them from the rosout log of this run (rosout writes every node's
// line there), and listens on /rosout as well for what comes after it started.
#include "floor_features/GridMap.h"

#include <gtest/gtest.h>
#include <ros/file_log.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace
{
bool classified(const floor_features::GridMap& map)
{
  const auto layer = std::find(map.layers.begin(), map.layers.end(), "class");
  if (layer == map.layers.end())
    return false;
  for (float value : map.data[static_cast<std::size_t>(layer - map.layers.begin())].data)
    if (std::isfinite(value) && value >= 1.0f)
      return true;
  return false;
}

// rosout.log lines: "<stamp> <LEVEL> <node> [<file>:<line>(<function>)] [topics: ...] <message>".
std::vector<std::string> errorLinesInRosoutLog(std::string* where)
{
  std::vector<std::string> errors;
  const std::string path = ros::file_log::getLogDirectory() + "/rosout.log";
  *where = path;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string stamp, level;
    words >> stamp >> level;
    if (level == "ERROR" || level == "FATAL")
      errors.push_back(line);
  }
  return errors;
}
}  // namespace

TEST(StartupLogs, NormalDemoStartUpLogsNoError)
{
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<std::string> heard;
  ros::Subscriber rosout = nh.subscribe<rosgraph_msgs::Log>("/rosout", 200,
                                                            [&](const rosgraph_msgs::Log::ConstPtr& m)
                                                            {
                                                              if (m->level >= rosgraph_msgs::Log::ERROR)
                                                              {
                                                                std::lock_guard<std::mutex> lock(mutex);
                                                                heard.push_back(m->name + ": " + m->msg);
                                                              }
                                                            });
  std::atomic<bool> got_classified { false };
  ros::Subscriber maps = nh.subscribe<floor_features::GridMap>("/camera/floor_classifier/grid_map", 2,
                                                               [&](const floor_features::GridMap::ConstPtr& m)
                                                               {
                                                                 if (classified(*m))
                                                                   got_classified = true;
                                                               });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const ros::WallTime start = ros::WallTime::now();
  while (!got_classified && (ros::WallTime::now() - start).toSec() < 60.0)
    ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(got_classified) << "no classified map within 60 s: the demo pipeline did not start";
  ros::WallDuration(3.0).sleep();  // the steady state after the calibration
  spinner.stop();

  std::string where;
  const std::vector<std::string> logged = errorLinesInRosoutLog(&where);
  std::ostringstream all;
  for (const std::string& line : logged)
    all << "\n  " << line;
  EXPECT_TRUE(logged.empty()) << logged.size() << " ERROR lines in " << where << ":" << all.str();
  std::lock_guard<std::mutex> lock(mutex);
  std::ostringstream live;
  for (const std::string& line : heard)
    live << "\n  " << line;
  EXPECT_TRUE(heard.empty()) << heard.size() << " ERROR messages on /rosout:" << live.str();
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "startup_logs");
  return RUN_ALL_TESTS();
}
