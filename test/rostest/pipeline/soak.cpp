// Load and soak: the pipeline at 30 Hz for ~duration s. Samples the manager's resident memory
// from /proc/<pid>/status (the pid asked of the manager over its XML-RPC API) and reads the nodelets'
// diagnostics: frames the player published vs. frames the classifier received, refused frames, stale
// events, latency median/p99. Prints one summary line for reports.
#include <diagnostic_msgs/DiagnosticArray.h>
#include "support/wait_for.h"

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace
{
using floor_features::test::waitFor;

int pidOfNode(const std::string& node)
{
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, true))
    return -1;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port))
    return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue request, response;
  request[0] = ros::this_node::getName();
  if (!client.execute("getPid", request, response) || response.size() != 3)
    return -1;
  return static_cast<int>(response[2]);
}

long rssKiB(int pid)
{
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return std::stol(line.substr(6));
  return -1;
}

// NaN for no samples: every comparison with it fails.
double median(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

class Diagnostics
{
public:
  Diagnostics()
  {
    sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50,
                                                           [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
                                                           {
                                                             std::lock_guard<std::mutex> lock(mutex_);
                                                             for (const auto& s : m->status)
                                                               onStatus(s);
                                                           });
  }
  // The latest value of a key of the status whose name contains `who`; NaN when not seen yet.
  double value(const std::string& who, const std::string& key)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = values_.find(who + "|" + key);
    return it == values_.end() ? std::nan("") : it->second;
  }
  std::string message(const std::string& who)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_[who];
  }
  std::vector<double> latencies(bool p99)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return p99 ? p99_ : medians_;
  }

private:
  void onStatus(const diagnostic_msgs::DiagnosticStatus& s)
  {
    for (const char* who : { "floor_classifier", "scene_player" })
    {
      if (s.name.find(std::string(who) + ": ") == std::string::npos)
        continue;
      messages_[who] = s.message;
      for (const auto& kv : s.values)
      {
        try
        {
          values_[std::string(who) + "|" + kv.key] = std::stod(kv.value);
          if (std::string(who) == "floor_classifier" && kv.key == "latency median [ms]")
            medians_.push_back(std::stod(kv.value));
          if (std::string(who) == "floor_classifier" && kv.key == "latency p99 [ms]")
            p99_.push_back(std::stod(kv.value));
        }
        catch (const std::exception&)
        {
        }
      }
    }
  }
  ros::NodeHandle nh_;
  std::mutex mutex_;
  std::map<std::string, double> values_;
  std::map<std::string, std::string> messages_;
  std::vector<double> medians_, p99_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber sub_;
};

TEST(Soak, SteadyAt30Hz)
{
  double duration_s = 60.0;
  ros::param::get("~duration", duration_s);
  Diagnostics diagnostics;
  int maps = 0;
  std::mutex maps_mutex;
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<nav_msgs::OccupancyGrid>("/camera/floor_classifier/costmap", 10,
                                                              [&](const nav_msgs::OccupancyGrid::ConstPtr&)
                                                              {
                                                                std::lock_guard<std::mutex> lock(maps_mutex);
                                                                ++maps;
                                                              });
  auto mapCount = [&]
  {
    std::lock_guard<std::mutex> lock(maps_mutex);
    return maps;
  };
  ASSERT_TRUE(waitFor([&] { return diagnostics.message("floor_classifier") == "classifying"; }, 120.0))
      << "never classifying: '" << diagnostics.message("floor_classifier") << "'";
  const int pid = pidOfNode("/camera/manager");
  ASSERT_GT(pid, 0) << "no pid for /camera/manager";
  ros::WallDuration(10.0).sleep();  // warm-up: buffers allocated, the player's frames all rendered

  auto snapshot = [&](std::map<std::string, double>& out)
  {
    out["published"] = diagnostics.value("scene_player", "frames published");
    out["received"] = diagnostics.value("floor_classifier", "frames received");
    out["classified"] = diagnostics.value("floor_classifier", "frames classified");
    out["refused"] = diagnostics.value("floor_classifier", "frames refused");
    out["stale"] = diagnostics.value("floor_classifier", "stale events");
    out["maps"] = mapCount();
  };
  std::map<std::string, double> start, end;
  snapshot(start);
  const std::size_t latency_start = diagnostics.latencies(false).size();
  const std::size_t p99_start = diagnostics.latencies(true).size();
  std::vector<long> rss;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(duration_s);
  while (ros::ok() && ros::WallTime::now() < until)
  {
    rss.push_back(rssKiB(pid));
    ros::WallDuration(1.0).sleep();
  }
  snapshot(end);
  ASSERT_GE(rss.size(), 10u);
  ASSERT_GT(rss.front(), 0);

  // Memory: the first samples' median against the largest of the last tenth. A frame leaked per frame
  // would be ~0.6 MB/frame, 18 MB/s; 20 MB over the whole run catches that and far slower leaks.
  const std::vector<double> first(rss.begin(), rss.begin() + 5);
  const long rss_start = static_cast<long>(median(first));
  const long rss_end = *std::max_element(rss.end() - std::max<std::size_t>(1, rss.size() / 10), rss.end());
  const double published = end["published"] - start["published"];
  const double received = end["received"] - start["received"];
  const double classified = end["classified"] - start["classified"];
  const std::vector<double> medians = diagnostics.latencies(false);
  const std::vector<double> p99s = diagnostics.latencies(true);
  // The classifier's diagnostics come at 1 Hz: a latency sample a second during the run (NaN when none).
  const std::size_t latency_samples = medians.size() - latency_start;
  const std::size_t p99_samples = p99s.size() - p99_start;
  const std::size_t half = latency_start + latency_samples / 2;
  const double median_first = median(std::vector<double>(medians.begin() + latency_start, medians.begin() + half));
  const double median_second = median(std::vector<double>(medians.begin() + half, medians.end()));
  const double p99_max = p99_samples == 0 ? std::nan("") : *std::max_element(p99s.begin() + p99_start, p99s.end());
  std::printf(
      "soak %.0f s: rss %ld -> %ld KiB, published %.0f, received %.0f, classified %.0f, refused %.0f, "
      "stale %.0f, maps %.0f, latency median %.1f -> %.1f ms, p99 max %.1f ms\n",
      duration_s, rss_start, rss_end, published, received, classified, end["refused"] - start["refused"],
      end["stale"] - start["stale"], end["maps"] - start["maps"], median_first, median_second, p99_max);
  RecordProperty("rss_start_kib", std::to_string(rss_start));
  RecordProperty("rss_end_kib", std::to_string(rss_end));
  RecordProperty("frames_published", std::to_string(published));
  RecordProperty("frames_received", std::to_string(received));

  EXPECT_LT(rss_end - rss_start, 20 * 1024) << "the manager grew from " << rss_start << " to " << rss_end << " KiB";
  // The player keeps its rate (a starved pipeline would show here first) ...
  EXPECT_GT(published, 0.85 * 30.0 * duration_s);
  // ... and every frame it published reached the classifier: the two counts are read from diagnostics up
  // to 1 s apart, so allow 2 s of frames and 1 %.
  EXPECT_GE(received, published - 60.0 - 0.01 * published) << "dropped frames";
  EXPECT_GE(classified, received - 60.0 - 0.01 * received);
  EXPECT_EQ(end["refused"] - start["refused"], 0.0);
  EXPECT_EQ(end["stale"] - start["stale"], 0.0);
  EXPECT_GT(end["maps"] - start["maps"], 0.85 * published) << "costmaps did not reach a subscriber";
  // Steady latency: the second half no worse than twice the first (plus 10 ms for a busy machine), and no
  // p99 beyond half a second (the stale timeout: a slower map would be as good as none). Without samples
  // (no latency in the diagnostics) there is nothing to judge: that fails, not passes.
  EXPECT_GE(latency_samples, static_cast<std::size_t>(0.5 * duration_s)) << "latency medians in the diagnostics";
  EXPECT_GE(p99_samples, static_cast<std::size_t>(0.5 * duration_s)) << "latency p99s in the diagnostics";
  EXPECT_LE(median_second, 2.0 * median_first + 10.0);
  EXPECT_LT(p99_max, 500.0);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "soak_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
