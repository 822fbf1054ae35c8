// floor_demo_report: watches the running pipeline for ~duration seconds (the demo) or to a replayed bag's last frame
// (replay.launch: ~bag), then writes what it saw and exits: the calibration (JSON), the last class map (map_server
// YAML + class-id PNG + colour PNG), the last fused map of the floor mapper when it runs (fused_map.yaml, in odom)
// and a summary (cells per class, map rates, latency from depth stamp to map and to fused map). The launch ends when
// it exits.
#include "floor_features/FloorPlane.h"
#include "floor_features/GridMap.h"
#include "floor_features/common/types.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/io/class_map.h"
#include "floor_features/ros/calibration_outputs.h"

#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

namespace
{
using floor_features::FloorClass;

double percentile(std::vector<double> values, double fraction)
{
  if (values.empty())
    return NAN;
  std::sort(values.begin(), values.end());
  const std::size_t index = std::min(values.size() - 1, static_cast<std::size_t>(fraction * (values.size() - 1) + 0.5));
  return values[index];
}

/// The class layer of a received grid map written as a map_server map; the cells per class in `counts`.
bool writeMap(const floor_features::GridMap& map, const std::string& path,
              std::array<long, floor_features::kNumFloorClasses>& counts)
{
  floor_features::GridGeometry geometry;
  geometry.resolution_m = map.info.resolution;
  geometry.length_x_m = map.info.length_x;
  geometry.length_y_m = map.info.length_y;
  geometry.center_m = Eigen::Vector2d(map.info.pose.position.x, map.info.pose.position.y);
  const auto layer = std::find(map.layers.begin(), map.layers.end(), "class");
  if (layer == map.layers.end())
  {
    ROS_FATAL("floor_demo_report: the grid map has no 'class' layer");
    return false;
  }
  const std::vector<float>& class_data = map.data[static_cast<std::size_t>(layer - map.layers.begin())].data;
  floor_features::ClassMatrix classes(geometry.rows(), geometry.cols());
  counts.fill(0);
  for (Eigen::Index i = 0; i < classes.size() && static_cast<std::size_t>(i) < class_data.size(); ++i)
  {
    const float value = class_data[static_cast<std::size_t>(i)];
    const int id =
        std::isfinite(value) && value >= 0.0f && value < floor_features::kNumFloorClasses ? static_cast<int>(value) : 0;
    classes(i) = static_cast<std::uint8_t>(id);
    ++counts[id];
  }
  std::string error;
  if (!floor_features::writeClassMap(path, classes, geometry, map.info.header.frame_id, &error))
  {
    ROS_FATAL("floor_demo_report: %s", error.c_str());
    return false;
  }
  return true;
}

// Latency percentiles of one phase (null where it had no map).
nlohmann::ordered_json latencyJson(const std::vector<double>& latencies_ms)
{
  return { { "median", percentile(latencies_ms, 0.5) },
           { "p95", percentile(latencies_ms, 0.95) },
           { "p99", percentile(latencies_ms, 0.99) },
           { "max", percentile(latencies_ms, 1.0) },
           { "maps", latencies_ms.size() } };
}

nlohmann::ordered_json cellsJson(const std::array<long, floor_features::kNumFloorClasses>& counts)
{
  nlohmann::ordered_json json;
  for (int c = 0; c < floor_features::kNumFloorClasses; ++c)
    json[floor_features::floorClassName(static_cast<FloorClass>(c))] = counts[c];
  return json;
}

/// The maps of one topic: how many, when, their latency from the depth stamp.
struct MapWatch
{
  unsigned long maps = 0;
  ros::WallTime first, last;
  std::vector<double> latencies_ms;
  floor_features::GridMap::ConstPtr last_map;

  void add(const floor_features::GridMap::ConstPtr& msg)
  {
    const ros::WallTime now = ros::WallTime::now();
    if (maps == 0)
      first = now;
    last = now;
    ++maps;
    last_map = msg;
    latencies_ms.push_back((ros::Time::now() - msg->info.header.stamp).toSec() * 1000.0);
  }
  double rateHz() const
  {
    const double span_s = (last - first).toSec();
    return maps > 1 && span_s > 0.0 ? (maps - 1) / span_s : 0.0;
  }
};

/// The replayed bag's depth topic: how many frames, the last one's stamp, and when the player reaches it.
struct BagEnd
{
  long frames = 0;
  ros::Time last_stamp;  ///< the last image's header stamp: its maps carry it
  ros::Time end_time;    ///< its bag time: the player's clock passes it at the end
};

bool readBagEnd(const std::string& path, const std::string& topic, BagEnd& end, std::string& error)
{
  try
  {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    // A topic recorded with a relative name is played from the root namespace: "depth/image_raw" is /depth/image_raw.
    const std::string relative = topic.empty() || topic[0] != '/' ? topic : topic.substr(1);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string> { "/" + relative, relative }));
    rosbag::View::iterator last = view.end();
    for (auto it = view.begin(); it != view.end(); ++it)
    {
      last = it;
      ++end.frames;
    }
    if (end.frames == 0)
    {
      error = path + " has no messages on '" + topic + "' (replay.launch's depth_topic)";
      return false;
    }
    const sensor_msgs::Image::ConstPtr image = last->instantiate<sensor_msgs::Image>();
    if (!image)
    {
      error = "'" + topic + "' in " + path + " is a " + last->getDataType() + ", not a sensor_msgs/Image";
      return false;
    }
    end.end_time = last->getTime();
    end.last_stamp = image->header.stamp.isZero() ? end.end_time : image->header.stamp;
    return true;
  }
  catch (const std::exception& e)
  {
    error = "cannot read the bag " + path + ": " + e.what();
    return false;
  }
}

bool makeDirectories(const std::string& path)
{
  std::string partial;
  for (std::size_t i = 0; i <= path.size(); ++i)
  {
    if (i == path.size() || path[i] == '/')
    {
      if (!partial.empty())
        ::mkdir(partial.c_str(), 0755);
    }
    if (i < path.size())
      partial += path[i];
  }
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "floor_demo_report");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::string out_dir;
  double duration_s = 10.0;
  double timeout_s = 120.0;
  pnh.param<std::string>("out_dir", out_dir, "floor_features_demo");
  pnh.param("duration", duration_s, 10.0);
  pnh.param("timeout", timeout_s, 120.0);
  // Replay: stop at the bag's last frame (its classified map, and with ~wait_for_fused its fused map) instead of
  // after `duration`; `grace` wall seconds after the player's clock passed the bag's end, write what came.
  std::string bag_path, depth_topic;
  bool wait_for_fused = false;
  double grace_s = 10.0;
  pnh.param<std::string>("bag", bag_path, "");
  pnh.param<std::string>("depth_topic", depth_topic, "/camera/depth/image_raw");
  pnh.param("wait_for_fused", wait_for_fused, false);
  pnh.param("grace", grace_s, 10.0);
  BagEnd bag_end;
  const bool replay = !bag_path.empty();
  if (replay)
  {
    std::string error;
    if (!readBagEnd(bag_path, depth_topic, bag_end, error))
    {
      ROS_FATAL("floor_demo_report: %s", error.c_str());
      return 1;
    }
  }
  if (!makeDirectories(out_dir))
  {
    ROS_FATAL("floor_demo_report: cannot create the output directory %s", out_dir.c_str());
    return 1;
  }

  std::mutex mutex;
  floor_features::FloorPlane::ConstPtr plane;
  // The classifier's maps: steady state for the frames taken after the calibration's first plane was published,
  // start-up before (the calibration runs in the same manager then, the classifier publishes all-unknown maps and
  // its frames in flight wait for the calibration's tf).
  MapWatch all, classified, startup;
  ros::Time first_plane_stamp;
  const auto steady = [&](const ros::Time& stamp) { return plane && stamp >= first_plane_stamp; };
  // The floor mapper's fused maps (when it runs): steady state only.
  MapWatch fused;
  // Replay: the maps of the bag's last frame arrived.
  bool last_mapped = false, last_fused = false;
  ros::Subscriber map_sub =
      nh.subscribe<floor_features::GridMap>("floor_classifier/grid_map", 5,
                                            [&](const floor_features::GridMap::ConstPtr& msg)
                                            {
                                              std::lock_guard<std::mutex> lock(mutex);
                                              all.add(msg);
                                              (steady(msg->info.header.stamp) ? classified : startup).add(msg);
                                              if (replay && msg->info.header.stamp >= bag_end.last_stamp)
                                                last_mapped = true;
                                            });
  ros::Subscriber fused_sub =
      nh.subscribe<floor_features::GridMap>("floor_mapper/grid_map", 5,
                                            [&](const floor_features::GridMap::ConstPtr& msg)
                                            {
                                              std::lock_guard<std::mutex> lock(mutex);
                                              if (steady(msg->info.header.stamp))
                                                fused.add(msg);
                                              if (replay && msg->info.header.stamp >= bag_end.last_stamp)
                                                last_fused = true;
                                            });
  ros::Subscriber plane_sub =
      nh.subscribe<floor_features::FloorPlane>("floor_calibration/plane", 1,
                                               [&](const floor_features::FloorPlane::ConstPtr& msg)
                                               {
                                                 std::lock_guard<std::mutex> lock(mutex);
                                                 if (!plane)
                                                   first_plane_stamp = msg->header.stamp;
                                                 plane = msg;
                                               });

  ros::AsyncSpinner spinner(2);
  spinner.start();
  const ros::WallTime started = ros::WallTime::now();
  if (replay)
    ROS_INFO("floor_demo_report: watching the pipeline to the last of the %ld frames of %s in %s", bag_end.frames,
             depth_topic.c_str(), bag_path.c_str());
  else
    ROS_INFO("floor_demo_report: watching the pipeline for %.0f s after the first map", duration_s);
  ros::WallTime bag_played;  // when the player's clock passed the bag's end
  ros::WallTime last_map_at = started;
  ros::Time last_clock;  // the player's clock, and when it last moved
  ros::WallTime clock_moved_at = started;
  unsigned long maps_seen = 0;
  while (ros::ok())
  {
    const ros::WallTime now = ros::WallTime::now();
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (all.maps != maps_seen)
      {
        maps_seen = all.maps;
        last_map_at = now;
      }
      if (!replay && all.maps > 0 && (now - all.first).toSec() >= duration_s)
        break;
      if (replay && last_mapped && (last_fused || !wait_for_fused))
        break;
      const ros::Time clock = ros::Time::now();
      if (clock != last_clock)
      {
        last_clock = clock;
        clock_moved_at = now;
      }
      // The bag is played when the player's clock passes its last frame's time, or stops short of it: the clock runs
      // up to a message's time, not always onto it, and stops when the player ends.
      const bool played = clock >= bag_end.end_time || (now - clock_moved_at).toSec() > grace_s;
      if (replay && all.maps > 0 && played)
      {
        if (bag_played.isZero())
          bag_played = now;
        else if ((now - bag_played).toSec() > grace_s)
        {
          ROS_WARN("floor_demo_report: the bag ended %.0f s ago without the %s of its last frame: writing what came",
                   grace_s, last_mapped ? "fused map" : "class map");
          break;
        }
      }
      else
        bag_played = ros::WallTime();
    }
    // The demo: no map at all within the timeout. A replay: no new map for that long (the player stopped).
    if ((now - (replay ? last_map_at : started)).toSec() > timeout_s && (replay || all.maps == 0))
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (all.maps > 0)
        ROS_FATAL("floor_demo_report: no new class map for %.0f s before the bag's last frame (%lu maps so far)",
                  timeout_s, all.maps);
      else
        ROS_FATAL("floor_demo_report: %s within %.0f s", plane ? "no class map" : "no calibration and no class map",
                  timeout_s);
      return 1;
    }
    ros::WallDuration(0.05).sleep();
  }
  spinner.stop();
  if (!ros::ok())
    return 1;

  std::lock_guard<std::mutex> lock(mutex);
  std::array<long, floor_features::kNumFloorClasses> counts {};
  const std::string map_path = out_dir + "/map.yaml";
  if (!writeMap(*all.last_map, map_path, counts))
    return 1;
  std::array<long, floor_features::kNumFloorClasses> fused_counts {};
  const std::string fused_path = out_dir + "/fused_map.yaml";
  if (fused.last_map && !writeMap(*fused.last_map, fused_path, fused_counts))
    return 1;

  // The calibration as the file tool reads it (floor_tool classify --calibration).
  const std::string calibration_path = out_dir + "/calibration.json";
  if (plane)
  {
    std::ofstream json(calibration_path);
    json << floor_features::calibrationToJson(floor_features::calibrationFromMessage(*plane));
  }

  const double rate_hz = all.rateHz();
  const std::string summary_path = out_dir + "/summary.json";
  {
    nlohmann::ordered_json summary;
    summary["maps"] = all.maps;
    summary["map_rate_hz"] = rate_hz;
    summary["latency_ms"] = latencyJson(classified.latencies_ms);
    summary["startup_latency_ms"] = latencyJson(startup.latencies_ms);
    summary["cells"] = cellsJson(counts);
    if (replay)
      summary["bag"] = { { "path", bag_path },
                         { "topic", depth_topic },
                         { "frames", bag_end.frames },
                         { "last_frame_mapped", last_mapped },
                         { "last_frame_fused", last_fused } };
    summary["calibration"] = plane ? calibration_path : std::string("none");
    summary["map"] = map_path;
    if (fused.last_map)
      summary["fused"] = { { "maps", fused.maps },
                           { "map_rate_hz", fused.rateHz() },
                           { "latency_ms", latencyJson(fused.latencies_ms) },
                           { "cells", cellsJson(fused_counts) },
                           { "map", fused_path } };
    else
      summary["fused"] = nullptr;
    std::ofstream(summary_path) << summary.dump(2) << "\n";
  }

  std::printf(
      "\nfloor_features demo: %lu maps at %.1f Hz, latency (after calibration) median %.1f ms, p95 %.1f ms, "
      "p99 %.1f ms; %zu start-up maps before it (p99 %.1f ms)\n",
      all.maps, rate_hz, percentile(classified.latencies_ms, 0.5), percentile(classified.latencies_ms, 0.95),
      percentile(classified.latencies_ms, 0.99), startup.latencies_ms.size(), percentile(startup.latencies_ms, 0.99));
  if (plane)
    std::printf("  calibration: pitch %.2f deg, roll %.2f deg, height %.3f m, rms %.2f mm -> %s\n",
                plane->pitch * 180.0 / M_PI, plane->roll * 180.0 / M_PI, plane->height, plane->rms * 1000.0,
                calibration_path.c_str());
  std::printf("  cells: unknown %ld, floor %ld, ramp %ld, bump %ld, obstacle %ld\n", counts[0], counts[1], counts[2],
              counts[3], counts[4]);
  if (fused.last_map)
    std::printf("  fused map (floor mapper, odom): %lu maps at %.1f Hz, latency median %.1f ms, p99 %.1f ms -> %s\n",
                fused.maps, fused.rateHz(), percentile(fused.latencies_ms, 0.5), percentile(fused.latencies_ms, 0.99),
                fused_path.c_str());
  std::printf("  map: %s (+ map.png class ids, map_colour.png)\n  summary: %s\n\n", map_path.c_str(),
              summary_path.c_str());
  std::fflush(stdout);
  return 0;
}
