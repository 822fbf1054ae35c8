// The mapper's costmap as costmap_2d's static layer sees it (the last full map with the updates applied) against
// the mapper's own map (its grid_map's class layer), at every grid of a drive.
#include "floor_features/GridMap.h"

#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <gtest/gtest.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <mutex>
#include <vector>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;

constexpr int kFrames = 49;  // stairs_down_approach, 4.8 s at 10 Hz

/// The costs the README gives each class (floor 0, ramp 30, bump 60, obstacle 100, unknown -1).
std::int8_t costOf(float class_id)
{
  switch (static_cast<int>(std::lround(class_id)))
  {
    case 1:
      return 0;
    case 2:
      return 30;
    case 3:
      return 60;
    case 4:
      return 100;
    default:
      return -1;
  }
}

/// The mapper's map at one stamp: its class layer and where it lies.
struct MapperMap
{
  double top_x_m = 0.0, left_y_m = 0.0, resolution_m = 0.0;
  int rows = 0, cols = 0;
  std::vector<float> classes;  // column-major rows x cols, cell (0,0) at the +x,+y corner

  /// The cost of the cell holding odom point (x, y); unknown outside.
  std::int8_t costAt(double x_m, double y_m) const
  {
    const double r = std::floor((top_x_m - x_m) / resolution_m), c = std::floor((left_y_m - y_m) / resolution_m);
    if (r < 0 || c < 0 || r >= rows || c >= cols)
      return -1;
    return costOf(classes[static_cast<std::size_t>(r) + static_cast<std::size_t>(c) * static_cast<std::size_t>(rows)]);
  }
};

class CostmapUpdatesTest : public testing::Test
{
protected:
  void SetUp() override
  {
    depth_sub_ = nh_.subscribe<sensor_msgs::Image>("/camera/depth/image_raw", 100,
                                                   [this](const sensor_msgs::Image::ConstPtr& m)
                                                   {
                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                     stamps_.push_back(m->header.stamp);
                                                   });
    map_sub_ =
        nh_.subscribe<GridMap>("/camera/floor_mapper/grid_map", 100, [this](const GridMap::ConstPtr& m) { onMap(m); });
    full_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>("/camera/floor_mapper/costmap", 100,
                                                       [this](const nav_msgs::OccupancyGrid::ConstPtr& m)
                                                       {
                                                         std::lock_guard<std::mutex> lock(mutex_);
                                                         fulls_[m->header.stamp] = m;
                                                       });
    updates_sub_ = nh_.subscribe<map_msgs::OccupancyGridUpdate>("/camera/floor_mapper/costmap_updates", 100,
                                                                [this](const map_msgs::OccupancyGridUpdate::ConstPtr& m)
                                                                {
                                                                  std::lock_guard<std::mutex> lock(mutex_);
                                                                  updates_[m->header.stamp] = m;
                                                                });
  }

  void onMap(const GridMap::ConstPtr& m)
  {
    const auto it = std::find(m->layers.begin(), m->layers.end(), "class");
    if (it == m->layers.end())
      return;
    MapperMap map;
    map.resolution_m = m->info.resolution;
    map.rows = static_cast<int>(std::lround(m->info.length_x / m->info.resolution));
    map.cols = static_cast<int>(std::lround(m->info.length_y / m->info.resolution));
    map.top_x_m = m->info.pose.position.x + 0.5 * m->info.length_x;
    map.left_y_m = m->info.pose.position.y + 0.5 * m->info.length_y;
    map.classes = m->data[static_cast<std::size_t>(it - m->layers.begin())].data;
    std::lock_guard<std::mutex> lock(mutex_);
    maps_[m->info.header.stamp] = std::move(map);
  }

  bool driveDone()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(stamps_.size()) >= kFrames && maps_.count(stamps_[kFrames - 1]) > 0;
  }

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_ { tf_ };
  std::mutex mutex_;
  std::vector<ros::Time> stamps_;
  std::map<ros::Time, MapperMap> maps_;
  std::map<ros::Time, nav_msgs::OccupancyGrid::ConstPtr> fulls_;
  std::map<ros::Time, map_msgs::OccupancyGridUpdate::ConstPtr> updates_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber depth_sub_, map_sub_, full_sub_, updates_sub_;
};

TEST_F(CostmapUpdatesTest, FullMapPlusUpdatesIsTheMappersMapAtEveryGrid)
{
  ASSERT_TRUE(waitFor([&] { return driveDone(); }, 180.0)) << "no map for the drive's last frame";
  ros::WallDuration(0.5).sleep();  // the last costmap messages, published with the last map
  std::lock_guard<std::mutex> lock(mutex_);
  ASSERT_FALSE(fulls_.empty());
  // The grids' maps: once the drive has ended, the mapper's health check makes the floor near the robot unknown
  // (stale grids, mapper_stale_grids.test) in a map of its own stamp, not a grid's.
  for (auto it = maps_.begin(); it != maps_.end();)
    it = std::find(stamps_.begin(), stamps_.end(), it->first) == stamps_.end() ? maps_.erase(it) : std::next(it);

  // The static layer's copy, replayed in stamp order: a full map replaces it, an update writes its box.
  nav_msgs::OccupancyGrid layer;
  bool has_layer = false;
  int compared = 0, differ = 0, known = 0, updates_applied = 0, window_moves = 0;
  double first_origin_x = 0.0, last_origin_x = 0.0;
  std::size_t full_bytes = 0, update_bytes = 0;
  for (const auto& entry : maps_)
  {
    const ros::Time& stamp = entry.first;
    const auto full = fulls_.find(stamp);
    if (full != fulls_.end())
    {
      if (has_layer && full->second->info.origin.position.x != layer.info.origin.position.x)
        ++window_moves;
      layer = *full->second;
      if (!has_layer)
        first_origin_x = layer.info.origin.position.x;
      has_layer = true;
      full_bytes += layer.data.size();
    }
    const auto update = updates_.find(stamp);
    if (update != updates_.end() && has_layer)
    {
      const map_msgs::OccupancyGridUpdate& u = *update->second;
      ASSERT_LE(u.x + u.width, layer.info.width);
      ASSERT_LE(u.y + u.height, layer.info.height);
      ASSERT_EQ(u.data.size(), static_cast<std::size_t>(u.width) * u.height);
      std::size_t k = 0;
      for (std::uint32_t y = 0; y < u.height; ++y)
        for (std::uint32_t x = 0; x < u.width; ++x)
          layer.data[(u.y + y) * layer.info.width + u.x + x] = u.data[k++];
      ++updates_applied;
      update_bytes += u.data.size();
    }
    if (!has_layer)
      continue;
    last_origin_x = layer.info.origin.position.x;
    const MapperMap& map = entry.second;
    const double res = layer.info.resolution;
    for (std::uint32_t iy = 0; iy < layer.info.height; ++iy)
      for (std::uint32_t ix = 0; ix < layer.info.width; ++ix)
      {
        const std::int8_t expected = map.costAt(layer.info.origin.position.x + (ix + 0.5) * res,
                                                layer.info.origin.position.y + (iy + 0.5) * res);
        const std::int8_t got = layer.data[iy * layer.info.width + ix];
        differ += expected != got ? 1 : 0;
        known += got >= 0 ? 1 : 0;
      }
    ++compared;
  }
  // Under the chair (the mapper's default footprint, 0.3 m ahead, 0.8 m behind, 0.7 m wide; a cell in from its
  // border) the static layer sees driven-over floor, never unknown: a planner takes the footprint as free.
  const geometry_msgs::TransformStamped robot =
      tf_.lookupTransform("odom", "base_footprint", maps_.rbegin()->first, ros::Duration(1.0));
  int footprint_cells = 0, footprint_not_floor = 0;
  for (double bx = -0.78; bx <= 0.28; bx += 0.02)
    for (double by = -0.33; by <= 0.33; by += 0.02)
    {
      // The drive goes straight along odom x (yaw 0).
      const double x = robot.transform.translation.x + bx, y = robot.transform.translation.y + by;
      const long ix = static_cast<long>(std::floor((x - layer.info.origin.position.x) / layer.info.resolution));
      const long iy = static_cast<long>(std::floor((y - layer.info.origin.position.y) / layer.info.resolution));
      ASSERT_TRUE(ix >= 0 && iy >= 0 && ix < layer.info.width && iy < layer.info.height);
      ++footprint_cells;
      footprint_not_floor += layer.data[static_cast<std::size_t>(iy * layer.info.width + ix)] != 0 ? 1 : 0;
    }
  EXPECT_EQ(footprint_not_floor, 0) << "of " << footprint_cells << " cells under the chair";
  const double duration_s = (maps_.rbegin()->first - maps_.begin()->first).toSec();
  const std::size_t cells = layer.data.size();
  std::printf(
      "costmap_updates: %d grids compared, %zu full maps (%d window moves), %d updates; %.1f s of drive; "
      "costmap %.0f bytes/s, every grid in full %.0f bytes/s; window moved %.2f m; %d of %d cells under the chair "
      "not floor\n",
      compared, fulls_.size(), window_moves, updates_applied, duration_s,
      (full_bytes + update_bytes) / std::max(duration_s, 1e-3), maps_.size() * cells / std::max(duration_s, 1e-3),
      last_origin_x - first_origin_x, footprint_not_floor, footprint_cells);
  EXPECT_EQ(differ, 0) << "cells that differ over " << compared << " grids";
  EXPECT_GE(compared, kFrames - 5);
  EXPECT_GT(known / std::max(compared, 1), 10000) << "the costmap is nearly empty";
  EXPECT_GT(updates_applied, static_cast<int>(fulls_.size())) << "updates between the full maps";
  EXPECT_GT(window_moves, 0) << "the drive moves the window";
  // Full maps: at full_rate (1 Hz: at most one per second of the drive and the first) and one per window move.
  EXPECT_LE(static_cast<int>(fulls_.size()), static_cast<int>(duration_s) + 2 + window_moves);
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_costmap_updates", 3);
}
