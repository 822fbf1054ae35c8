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
                                                               onStatus(s, m->header.stamp);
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
  // The counters as each classifier status arrived, the player's latest beside them. Both updaters tick once a
  // second in one manager at a fixed phase to each other, so between two of these the player's and the
  // classifier's counts cover the same time, whichever lags.
  using Counters = std::map<std::string, double>;
  std::vector<Counters> counters()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_;
  }

private:
  void onStatus(const diagnostic_msgs::DiagnosticStatus& s, const ros::Time& stamp)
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
      if (std::string(who) == "floor_classifier")
      {
        const auto latest = [&](const std::string& key)
        {
          const auto it = values_.find(key);
          return it == values_.end() ? std::nan("") : it->second;
        };
        counters_.push_back({ { "published", latest("scene_player|frames published") },
                              { "received", latest("floor_classifier|frames received") },
                              { "classified", latest("floor_classifier|frames classified") },
                              { "refused", latest("floor_classifier|frames refused") },
                              { "stale", latest("floor_classifier|stale events") },
                              { "stamp_s", stamp.toSec() } });
      }
    }
  }
  ros::NodeHandle nh_;
  std::mutex mutex_;
  std::map<std::string, double> values_;
  std::map<std::string, std::string> messages_;
  std::vector<double> medians_, p99_;
  std::vector<Counters> counters_;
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
  // Warm-up: what is allocated once (buffers sized by the first frames). Over as soon as the
  // manager's memory holds still for kSteadyS (no more than kSteadyGrowthKiB), at most kWarmUpS; a leak never
  // holds still, so its warm-up takes kWarmUpS and the run below sees it grow.
  constexpr double kWarmUpS = 10.0, kSteadyS = 2.0, kSampleS = 0.25;
  constexpr long kSteadyGrowthKiB = 1024;
  {
    std::vector<long> warm;
    const ros::WallTime warm_until = ros::WallTime::now() + ros::WallDuration(kWarmUpS);
    const std::size_t window = static_cast<std::size_t>(kSteadyS / kSampleS);
    while (ros::ok() && ros::WallTime::now() < warm_until)
    {
      warm.push_back(rssKiB(pid));
      if (warm.size() > window &&
          *std::max_element(warm.end() - window, warm.end()) - warm[warm.size() - 1 - window] <= kSteadyGrowthKiB)
        break;
      ros::WallDuration(kSampleS).sleep();
    }
    std::printf("soak warm-up: %.2f s, rss %ld KiB\n", kSampleS * (warm.size() - 1), warm.back());
  }

  const std::size_t counters_start = diagnostics.counters().size();
  const int maps_start = mapCount();
  const std::size_t latency_start = diagnostics.latencies(false).size();
  const std::size_t p99_start = diagnostics.latencies(true).size();
  std::vector<long> rss;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(duration_s);
  while (ros::ok() && ros::WallTime::now() < until)
  {
    rss.push_back(rssKiB(pid));
    ros::WallDuration(1.0).sleep();
  }
  const int maps_end = mapCount();
  const std::vector<Diagnostics::Counters> counters = diagnostics.counters();
  ASSERT_GE(counters.size(), counters_start + 2) << "classifier diagnostics during the run";
  // The first classifier status of the run and the last: whole seconds of both counts between them.
  Diagnostics::Counters start = counters[counters_start], end = counters.back();
  ASSERT_GE(rss.size(), 10u);
  ASSERT_GT(rss.front(), 0);

  // Memory: the first samples' median against the largest of the last tenth. A frame leaked per frame
  // would be ~0.6 MB/frame, 18 MB/s; 0.67 MB/s (22 KB a frame) over the run, 20 MB at most, catches that and far
  // slower leaks (healthy: ~4 KB/s after the warm-up).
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
      end["stale"] - start["stale"], static_cast<double>(maps_end - maps_start), median_first, median_second, p99_max);
  RecordProperty("rss_start_kib", std::to_string(rss_start));
  RecordProperty("rss_end_kib", std::to_string(rss_end));
  RecordProperty("frames_published", std::to_string(published));
  RecordProperty("frames_received", std::to_string(received));

  const double max_growth_kib = std::min(20.0 * 1024.0, 0.67 * 1024.0 * duration_s);
  EXPECT_LT(rss_end - rss_start, max_growth_kib)
      << "the manager grew from " << rss_start << " to " << rss_end << " KiB";
  // The player keeps its rate (a starved pipeline would show here first) ...
  const double span_s = end["stamp_s"] - start["stamp_s"];
  EXPECT_GE(span_s, duration_s - 3.0) << "the classifier's diagnostics stopped during the run";
  EXPECT_GT(published, 0.85 * 30.0 * span_s);
  // ... and every frame it published reached the classifier: the two counts cover the same seconds (their
  // updaters' timers may fire late), so allow 1 s of frames and 1 %.
  EXPECT_GE(received, published - 30.0 - 0.01 * published) << "dropped frames";
  EXPECT_GE(classified, received - 30.0 - 0.01 * received);
  EXPECT_EQ(end["refused"] - start["refused"], 0.0);
  EXPECT_EQ(end["stale"] - start["stale"], 0.0);
  EXPECT_GT(maps_end - maps_start, 0.85 * published) << "costmaps did not reach a subscriber";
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
