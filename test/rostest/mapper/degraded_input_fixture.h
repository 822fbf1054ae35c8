// Shared by the mapper's degraded-input rostests (mapper_stale_grids, mapper_tf_lost, mapper_calibration_fault):
// this node is the mapper's whole input, so it can degrade each part of it alone. It publishes a classifier's grid
// at 10 Hz (floor 0.5..3.7 m ahead, 2 m wide, one 20 cm obstacle at x 1.5..1.7 m, y 0.4..0.6 m), the robot's
// odometry (tf odom -> base_footprint, identity, 50 Hz) and, when asked, the calibration's ~plane; it reads the
// mapper's ~grid_map, ~costmap and diagnostics.
#pragma once

#include "floor_features/FloorPlane.h"
#include "floor_features/GridMap.h"
#include "floor_features/common/grid.h"
#include "floor_features/common/types.h"
#include "floor_features/ros/grid_conversions.h"

#include "support/wait_for.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace floor_features
{
namespace test
{
/// The README's times: stale_timeout and tf_lost_timeout (0.5 s), the health check's period (0.1 s).
constexpr double kTimeoutS = 0.5;
constexpr double kCheckPeriodS = 0.1;
/// Scheduling on a shared 2-core machine: the timer may run this late [s].
constexpr double kSlackS = 0.4;
/// degraded_forget_radius (3 m); cells are counted a cell clear of its border.
constexpr double kForgetRadiusM = 3.0;
constexpr double kNearM = kForgetRadiusM - 0.03;
constexpr double kFarM = kForgetRadiusM + 0.03;

/// Cells of a map (its drivable ones, its obstacles) near the robot (odom origin) and far from it.
struct Counts
{
  int drivable_near = 0, drivable_far = 0, obstacle = 0;
  bool valid = false;
};

inline void countCell(double x_m, double y_m, bool drivable, bool obstacle, Counts& counts)
{
  const double distance = std::hypot(x_m, y_m);  // the robot stands at odom's origin
  if (drivable && distance < kNearM)
    ++counts.drivable_near;
  // Far, straight ahead: clear of the obstacle's shadow (the occlusion rule).
  if (drivable && distance > kFarM && std::abs(y_m) < 0.3)
    ++counts.drivable_far;
  if (obstacle)
    ++counts.obstacle;
}

/// A mapper's ~grid_map (class layer: 1..3 drivable, 4 obstacle), counted.
inline Counts countMap(const GridMap& map)
{
  Counts counts;
  const auto it = std::find(map.layers.begin(), map.layers.end(), "class");
  if (it == map.layers.end())
    return counts;
  const std::vector<float>& data = map.data[static_cast<std::size_t>(it - map.layers.begin())].data;
  const double res = map.info.resolution;
  const int rows = static_cast<int>(std::lround(map.info.length_x / res));
  const int cols = static_cast<int>(std::lround(map.info.length_y / res));
  const double top_x = map.info.pose.position.x + 0.5 * map.info.length_x;
  const double left_y = map.info.pose.position.y + 0.5 * map.info.length_y;
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int id = static_cast<int>(std::lround(data[static_cast<std::size_t>(r + c * rows)]));
      countCell(top_x - (r + 0.5) * res, left_y - (c + 0.5) * res, id >= 1 && id <= 3, id == 4, counts);
    }
  counts.valid = true;
  return counts;
}

/// A mapper's ~costmap (0..99 drivable, 100 obstacle, -1 unknown), counted.
inline Counts countCostmap(const nav_msgs::OccupancyGrid& costmap)
{
  Counts counts;
  const double res = costmap.info.resolution;
  for (std::uint32_t iy = 0; iy < costmap.info.height; ++iy)
    for (std::uint32_t ix = 0; ix < costmap.info.width; ++ix)
    {
      const int cost = costmap.data[iy * costmap.info.width + ix];
      countCell(costmap.info.origin.position.x + (ix + 0.5) * res, costmap.info.origin.position.y + (iy + 0.5) * res,
                cost >= 0 && cost < 100, cost == 100, counts);
    }
  counts.valid = true;
  return counts;
}

class DegradedInputTest : public testing::Test
{
protected:
  void SetUp() override
  {
    plane_pub_ = nh_.advertise<FloorPlane>("/floor_calibration/plane", 1, true);
    grid_pub_ = nh_.advertise<GridMap>("/degraded_test/grid_map", 2);
    map_sub_ = nh_.subscribe<GridMap>("/floor_mapper/grid_map", 5,
                                      [this](const GridMap::ConstPtr& m)
                                      {
                                        std::lock_guard<std::mutex> lock(mutex_);
                                        map_ = m;
                                      });
    costmap_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>("/floor_mapper/costmap", 5,
                                                          [this](const nav_msgs::OccupancyGrid::ConstPtr& m)
                                                          {
                                                            std::lock_guard<std::mutex> lock(mutex_);
                                                            costmap_ = m;
                                                          });
    diagnostics_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 50,
        [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
        {
          for (const diagnostic_msgs::DiagnosticStatus& status : m->status)
            if (status.name.find("floor_mapper") != std::string::npos)
            {
              std::lock_guard<std::mutex> lock(mutex_);
              mapper_status_ = status;
            }
        });
    odometry_ = std::thread(
        [this]
        {
          tf2_ros::TransformBroadcaster broadcaster;
          ros::WallRate rate(50.0);
          while (ros::ok() && !stop_)
          {
            if (publish_odometry_)
            {
              geometry_msgs::TransformStamped t;
              t.header.stamp = ros::Time::now();
              t.header.frame_id = "odom";
              t.child_frame_id = "base_footprint";
              t.transform.rotation.w = 1.0;
              broadcaster.sendTransform(t);
            }
            rate.sleep();
          }
        });
    grids_ = std::thread(
        [this]
        {
          LayeredGrid grid = handGrid();
          ros::WallRate rate(10.0);
          while (ros::ok() && !stop_)
          {
            if (publish_grids_)
            {
              std_msgs::Header header;
              header.stamp = ros::Time::now() - ros::Duration(0.03);  // tf has it: no wait for the next one
              header.frame_id = "base_footprint";
              grid_pub_.publish(toGridMapMessage(grid, header));
            }
            rate.sleep();
          }
        });
  }
  void TearDown() override
  {
    stop_ = true;
    odometry_.join();
    grids_.join();
  }

  static LayeredGrid handGrid()
  {
    LayeredGrid grid;
    grid.geometry.resolution_m = 0.02;
    grid.geometry.length_x_m = 3.2;
    grid.geometry.length_y_m = 2.0;
    grid.geometry.center_m = Eigen::Vector2d(2.1, 0.0);
    const int rows = grid.geometry.rows(), cols = grid.geometry.cols();
    Eigen::MatrixXf classes = Eigen::MatrixXf::Constant(rows, cols, static_cast<float>(FloorClass::kFloor));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
      {
        const Eigen::Vector2d p = grid.geometry.cellCenter(r, c);
        if (p.x() > 1.5 && p.x() < 1.7 && p.y() > 0.4 && p.y() < 0.6)
          classes(r, c) = static_cast<float>(FloorClass::kObstacle);
      }
    grid.layer_names = { "class" };
    grid.layers = { classes };
    return grid;
  }

  /// The mapper's latest ~grid_map, counted.
  Counts mapCounts(ros::Time* stamp = nullptr)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (map_ && stamp)
      *stamp = map_->info.header.stamp;
    return map_ ? countMap(*map_) : Counts();
  }

  /// The mapper's latest ~costmap, counted.
  Counts costmapCounts(ros::Time* stamp = nullptr)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (costmap_ && stamp)
      *stamp = costmap_->header.stamp;
    return costmap_ ? countCostmap(*costmap_) : Counts();
  }

  /// The latest diagnostics of the mapper: their message and level.
  std::string diagnosticMessage(unsigned char* level = nullptr)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (level)
      *level = mapper_status_.level;
    return mapper_status_.message;
  }
  bool diagnosticsSay(const std::string& text, unsigned char level, double timeout_s)
  {
    return waitFor(
        [&]
        {
          unsigned char l = 255;
          return diagnosticMessage(&l).find(text) != std::string::npos && l == level;
        },
        timeout_s);
  }

  /// The map before anything degrades: floor near and far, the obstacle a hazard, in both outputs; OK.
  void expectRememberedFloor()
  {
    ASSERT_TRUE(waitFor(
        [&]
        {
          const Counts m = mapCounts(), c = costmapCounts();
          return m.drivable_near > 5000 && m.drivable_far > 200 && m.obstacle >= 80 && c.drivable_near > 5000 &&
                 c.obstacle >= 80;
        },
        30.0))
        << "map: " << mapCounts().drivable_near << " drivable near, " << mapCounts().obstacle << " obstacle; costmap "
        << costmapCounts().drivable_near << " drivable near";
    EXPECT_TRUE(waitFor([&] { return diagnosticMessage() == "mapping"; }, 10.0)) << diagnosticMessage();
  }

  /// After `degraded_at`: the floor near the robot is unknown in ~grid_map and ~costmap within `within_s` (the
  /// map's stamp is when the mapper published it), the hazard is still there; `far_kept`: the floor beyond the
  /// radius stays.
  void expectFloorNearTheRobotUnknown(const ros::Time& degraded_at, double within_s, bool far_kept)
  {
    // With the tf lost the grids are not fused either, so the stale check (near floor only) may come a check period
    // before the lost tf's (all floor): wait for the map that forgets what this cause forgets.
    ASSERT_TRUE(waitFor(
        [&]
        {
          const Counts now = mapCounts();
          return now.drivable_near == 0 && (far_kept || now.drivable_far == 0);
        },
        5.0))
        << mapCounts().drivable_near << " drivable cells near the robot, " << mapCounts().drivable_far
        << " beyond, in ~grid_map, remembered";
    ros::Time map_stamp;
    const Counts m = mapCounts(&map_stamp);
    std::printf("~grid_map: the floor near the robot unknown %.3f s after the input degraded (allowed %.3f s)\n",
                (map_stamp - degraded_at).toSec(), within_s + kSlackS);
    EXPECT_LE((map_stamp - degraded_at).toSec(), within_s + kSlackS);
    EXPECT_GE(m.obstacle, 80) << "the hazard is kept";
    if (far_kept)
      EXPECT_GT(m.drivable_far, 200) << "the floor beyond degraded_forget_radius stays";
    else
      EXPECT_EQ(m.drivable_far, 0);
    ASSERT_TRUE(waitFor([&] { return costmapCounts().drivable_near == 0; }, 5.0))
        << costmapCounts().drivable_near << " drivable cells near the robot in ~costmap, remembered";
    ros::Time costmap_stamp;
    const Counts c = costmapCounts(&costmap_stamp);
    EXPECT_LE((costmap_stamp - degraded_at).toSec(), within_s + kSlackS);
    EXPECT_GE(c.obstacle, 80) << "the hazard is kept in the costmap";
  }

  /// The input is back: OK, and the floor is seen again.
  void expectRecovered()
  {
    EXPECT_TRUE(waitFor([&] { return diagnosticMessage() == "mapping"; }, 10.0)) << diagnosticMessage();
    unsigned char level = 255;
    diagnosticMessage(&level);
    EXPECT_EQ(level, diagnostic_msgs::DiagnosticStatus::OK);
    EXPECT_TRUE(waitFor([&] { return mapCounts().drivable_near > 5000 && costmapCounts().drivable_near > 5000; }, 10.0))
        << mapCounts().drivable_near;
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  GridMap::ConstPtr map_;
  nav_msgs::OccupancyGrid::ConstPtr costmap_;
  diagnostic_msgs::DiagnosticStatus mapper_status_;
  std::atomic<bool> stop_ { false };
  std::atomic<bool> publish_odometry_ { true };
  std::atomic<bool> publish_grids_ { true };
  ros::Publisher plane_pub_, grid_pub_;
  std::thread odometry_, grids_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber map_sub_, costmap_sub_, diagnostics_sub_;
};

}  // namespace test
}  // namespace floor_features
