// Another driver's topics (any_driver.test): with driver:=none and a depth_topic that gets nothing, the pipeline is
// not quietly blind: both nodelets warn on /rosout naming the topic and that it has no publisher, and the
// classifier's diagnostics name it. Names the launch files do not know stop roslaunch with an error that names them
// and lists the valid ones.
#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <sys/wait.h>
#include <array>
#include <atomic>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;
const char* const kTopic = "/elsewhere/depth/image_rect_raw";

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

class NoFramesTest : public testing::Test
{
protected:
  void SetUp() override
  {
    log_sub_ =
        nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100,
                                          [this](const rosgraph_msgs::Log::ConstPtr& m)
                                          {
                                            if (m->level != rosgraph_msgs::Log::WARN || !contains(m->msg, kTopic))
                                              return;
                                            std::lock_guard<std::mutex> lock(mutex_);
                                            warnings_[m->file] = m->msg;
                                          });
    diagnostics_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 20,
        [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& array)
        {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& status : array->status)
            if (status.name.find("floor_classifier") != std::string::npos)
              for (const auto& kv : status.values)
                if (kv.key == "input topic")
                  classifier_input_ = kv.value;
        });
    // The classifier subscribes its input only while someone wants its output.
    costmap_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(
        "/camera/floor_classifier/costmap", 1, [this](const nav_msgs::OccupancyGrid::ConstPtr& /*map*/) { ++maps_; });
  }

  /// The warning logged from the source file whose name contains `file`, or "".
  std::string warningFrom(const std::string& file)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& entry : warnings_)
      if (contains(entry.first, file))
        return entry.second;
    return "";
  }
  std::string classifierInput()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return classifier_input_;
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  std::map<std::string, std::string> warnings_;  // source file -> message
  std::string classifier_input_;
  std::atomic<int> maps_ { 0 };  // none expected: no frame, no map (the stale check needs a first frame)
  // Subscribers last: destroyed first, so no callback runs on the members above once they are gone.
  ros::Subscriber log_sub_;
  ros::Subscriber diagnostics_sub_;
  ros::Subscriber costmap_sub_;
};

TEST_F(NoFramesTest, BothNodeletsSayWhichTopicTheyWaitOn)
{
  // The warning comes 5 s after subscribing and every 30 s after: the second covers a test node that came late.
  EXPECT_TRUE(waitFor([this] { return !warningFrom("floor_calibration").empty(); }, 45.0))
      << "no warning from the calibration naming " << kTopic;
  EXPECT_TRUE(waitFor([this] { return !warningFrom("floor_classifier").empty(); }, 45.0))
      << "no warning from the classifier naming " << kTopic;
  for (const char* nodelet : { "floor_calibration", "floor_classifier" })
  {
    const std::string warning = warningFrom(nodelet);
    EXPECT_TRUE(contains(warning, "no message on " + std::string(kTopic))) << nodelet << ": " << warning;
    EXPECT_TRUE(contains(warning, "no publisher")) << nodelet << ": " << warning;
    EXPECT_TRUE(contains(warning, "depth_topic")) << nodelet << " names the launch arg: " << warning;
  }
  EXPECT_TRUE(waitFor([this] { return contains(classifierInput(), kTopic); }, 10.0)) << classifierInput();
  EXPECT_TRUE(contains(classifierInput(), "nothing yet")) << classifierInput();
  EXPECT_EQ(maps_.load(), 0) << "maps without a frame";
}

struct LaunchRun
{
  int exit_code = -1;
  std::string output;
};

/// `roslaunch --nodes` parses the launch file as a launch would (no master, no nodes started).
LaunchRun roslaunchNodes(const std::string& arguments)
{
  LaunchRun run;
  const std::string command = "roslaunch --nodes floor_features " + arguments + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe)
    return run;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0)
    run.output.append(buffer.data(), n);
  const int status = pclose(pipe.release());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

TEST(LaunchNames, AValidDriverNameParses)
{
  for (const char* driver : { "floor_features", "openni2_camera", "none" })
  {
    const LaunchRun run = roslaunchNodes(std::string("floor_features.launch driver:=") + driver);
    EXPECT_EQ(run.exit_code, 0) << driver << ": " << run.output;
    EXPECT_TRUE(contains(run.output, "/camera/floor_classifier")) << run.output;
    EXPECT_EQ(contains(run.output, "/camera/driver"), std::string(driver) != "none") << driver << ": " << run.output;
  }
}

TEST(LaunchNames, AWrongDriverStopsTheLaunchNamingItAndTheDrivers)
{
  for (const char* file : { "floor_features.launch", "calibrate.launch" })
  {
    const LaunchRun run = roslaunchNodes(std::string(file) + " driver:=kinect");
    EXPECT_NE(run.exit_code, 0) << file << ": " << run.output;
    EXPECT_TRUE(contains(run.output, "driver:=kinect is unknown")) << file << ": " << run.output;
    EXPECT_TRUE(contains(run.output, "floor_features, openni2_camera and none")) << file << ": " << run.output;
    EXPECT_FALSE(contains(run.output, "/camera/floor_classifier")) << "nodes listed after the error: " << run.output;
  }
}

TEST(LaunchNames, AWrongSensorProfileOrInputStopsTheLaunchNamingIt)
{
  LaunchRun run = roslaunchNodes("realsense.launch sensor_profile:=d435");
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "sensor_profile:=d435 is unknown")) << run.output;
  EXPECT_TRUE(contains(run.output, "kinect_v1, realsense_d4xx, tof, measured, custom")) << run.output;

  run = roslaunchNodes("floor_features.launch input:=pointcloud");
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "input:=pointcloud is unknown; the inputs are: depth, cloud")) << run.output;
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "any_driver_test");
}
