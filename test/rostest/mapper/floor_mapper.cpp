// floor_mapper in the running pipeline: this node plays the robot's odometry (tf odom -> base_footprint at 50 Hz).
#include "floor_features/GridMap.h"
#include "floor_features/common/types.h"

#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;

class FloorMapperTest : public testing::Test
{
protected:
  void SetUp() override
  {
    map_sub_ = nh_.subscribe<GridMap>("/camera/floor_mapper/grid_map", 2,
                                      [this](const GridMap::ConstPtr& m)
                                      {
                                        std::lock_guard<std::mutex> lock(mutex_);
                                        map_ = m;
                                        ++maps_;
                                      });
    costmap_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>("/camera/floor_mapper/costmap", 2,
                                                          [this](const nav_msgs::OccupancyGrid::ConstPtr& m)
                                                          {
                                                            std::lock_guard<std::mutex> lock(mutex_);
                                                            costmap_ = m;
                                                          });
    updates_sub_ = nh_.subscribe<map_msgs::OccupancyGridUpdate>("/camera/floor_mapper/costmap_updates", 10,
                                                                [this](const map_msgs::OccupancyGridUpdate::ConstPtr& m)
                                                                {
                                                                  std::lock_guard<std::mutex> lock(mutex_);
                                                                  update_ = m;
                                                                  ++updates_;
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
              ++statuses_;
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
              t.transform.translation.x = odom_x_;
              t.transform.rotation.w = 1.0;
              broadcaster.sendTransform(t);
            }
            rate.sleep();
          }
        });
  }
  void TearDown() override
  {
    stop_ = true;
    odometry_.join();
  }

  GridMap::ConstPtr map()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return map_;
  }
  /// Cells of a class in the latest map; -1 without one.
  int count(FloorClass c)
  {
    const GridMap::ConstPtr m = map();
    if (!m)
      return -1;
    const auto it = std::find(m->layers.begin(), m->layers.end(), "class");
    if (it == m->layers.end())
      return -1;
    const std::vector<float>& data = m->data[static_cast<std::size_t>(it - m->layers.begin())].data;
    return static_cast<int>(std::count(data.begin(), data.end(), static_cast<float>(c)));
  }
  /// A value of the mapper's latest diagnostics ("" when absent).
  std::string diagnostic(const std::string& key, unsigned char* level = nullptr)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (level)
      *level = mapper_status_.level;
    if (key == "message")
      return mapper_status_.message;
    for (const diagnostic_msgs::KeyValue& kv : mapper_status_.values)
      if (kv.key == key)
        return kv.value;
    return std::string();
  }
  unsigned long statuses()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return statuses_;
  }
  bool freshDiagnostics(double timeout_s)
  {
    const unsigned long before = statuses();
    return waitFor([&] { return statuses() >= before + 2; }, timeout_s);
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  GridMap::ConstPtr map_;
  nav_msgs::OccupancyGrid::ConstPtr costmap_;
  map_msgs::OccupancyGridUpdate::ConstPtr update_;
  diagnostic_msgs::DiagnosticStatus mapper_status_;
  unsigned long maps_ = 0, updates_ = 0, statuses_ = 0;
  std::thread odometry_;
  std::atomic<bool> stop_ { false };
  std::atomic<bool> publish_odometry_ { true };
  std::atomic<double> odom_x_ { 0.0 };
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber map_sub_, costmap_sub_, updates_sub_, diagnostics_sub_;
};

TEST_F(FloorMapperTest, MapInOdomRemembersClearsAndHolds)
{
  // The pipeline calibrates, classifies; the mapper fuses: the stairwell is obstacle, the floor before it floor.
  ASSERT_TRUE(waitFor([&] { return count(FloorClass::kFloor) > 5000 && count(FloorClass::kObstacle) > 100; }, 60.0))
      << "floor " << count(FloorClass::kFloor) << ", obstacle " << count(FloorClass::kObstacle);
  const GridMap::ConstPtr m = map();
  EXPECT_EQ(m->info.header.frame_id, "odom");
  for (const char* layer : { "class", "elevation", "variance", "age", "evidence" })
    EXPECT_NE(std::find(m->layers.begin(), m->layers.end(), layer), m->layers.end()) << layer;
  EXPECT_NEAR(m->info.length_x, 8.0, 1e-9);
  EXPECT_NEAR(m->info.resolution, 0.02, 1e-9);
  ASSERT_TRUE(waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(mutex_);
        return costmap_ && updates_ > 0;
      },
      10.0));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(costmap_->header.frame_id, "odom");
    EXPECT_EQ(costmap_->info.width, 400u);
    // An update is a rectangle of the costmap, with its cells.
    EXPECT_EQ(update_->data.size(), static_cast<std::size_t>(update_->width) * update_->height);
    EXPECT_LE(update_->x + update_->width, costmap_->info.width);
    EXPECT_LE(update_->y + update_->height, costmap_->info.height);
  }
  ASSERT_TRUE(freshDiagnostics(5.0));
  unsigned char level = 255;
  EXPECT_EQ(diagnostic("message", &level), "mapping");
  EXPECT_EQ(level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_GE(std::stod(diagnostic("rate [Hz]")), 20.0);
  // Grids fused in a second, of a 30 Hz camera: more would be diagnostics that skip a second.
  EXPECT_LE(std::stod(diagnostic("rate [Hz]")), 36.0);

  // dynamic_reconfigure: floor needs 20 frames of evidence now, more than evidence_decay 0.8 can ever sum (5):
  // the floor fades from the map as it is seen again, but under the chair, which stands on it (the default
  // footprint, 1.1 m x 0.7 m: 55 x 35 cells of 2 cm, a row and a column more on the cell borders); back to 1.5, it
  // returns.
  auto setMinEvidence = [&](double value)
  {
    dynamic_reconfigure::Reconfigure srv;
    dynamic_reconfigure::DoubleParameter p;
    p.name = "min_evidence";
    p.value = value;
    srv.request.config.doubles.push_back(p);
    return ros::service::call("/camera/floor_mapper/set_parameters", srv);
  };
  ASSERT_TRUE(setMinEvidence(20.0));
  constexpr int kFootprintCells = 56 * 36;
  EXPECT_TRUE(waitFor([&] { return count(FloorClass::kFloor) <= kFootprintCells; }, 10.0)) << count(FloorClass::kFloor);
  ASSERT_TRUE(setMinEvidence(1.5));
  EXPECT_TRUE(waitFor([&] { return count(FloorClass::kFloor) > 5000; }, 10.0));

  // ~clear forgets everything and says so.
  const unsigned long clears_before = std::stoul(diagnostic("map clears"));
  std_srvs::Trigger clear;
  ASSERT_TRUE(ros::service::call("/camera/floor_mapper/clear", clear));
  EXPECT_TRUE(clear.response.success);
  ASSERT_TRUE(freshDiagnostics(5.0));
  EXPECT_EQ(std::stoul(diagnostic("map clears")), clears_before + 1);
  EXPECT_NE(diagnostic("odometry").find("~clear"), std::string::npos) << diagnostic("odometry");
  EXPECT_TRUE(waitFor([&] { return count(FloorClass::kFloor) > 5000; }, 10.0)) << "rebuilt from the next frames";

  // An odometry jump (3 m at once) clears the map and says why; the map moves to the new pose.
  odom_x_ = 3.0;
  EXPECT_TRUE(waitFor([&] { return diagnostic("odometry").find("jumped") != std::string::npos; }, 10.0))
      << diagnostic("odometry");
  EXPECT_TRUE(waitFor([&] { return map() && std::abs(map()->info.pose.position.x - 3.0) < 0.05; }, 5.0));

  // Odometry lost: grids are not fused, the diagnostics say why (ERROR); after tf_lost_timeout the remembered floor
  // turns unknown (one map, published then: mapper_tf_lost.test), and no map is published from the grids.
  publish_odometry_ = false;
  ros::WallDuration(0.5).sleep();  // tf's buffer still interpolates the last transforms for a moment
  EXPECT_TRUE(waitFor(
      [&]
      {
        unsigned char l = 0;
        const std::string message = diagnostic("message", &l);
        return message.find("no transform odom") != std::string::npos &&
               message.find("tf odom -> base_footprint lost") != std::string::npos &&
               l == diagnostic_msgs::DiagnosticStatus::ERROR;
      },
      10.0))
      << diagnostic("message");
  unsigned long maps_now = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    maps_now = maps_;
  }
  ros::WallDuration(1.0).sleep();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(maps_, maps_now) << "no map from grids without odometry";
  }
  publish_odometry_ = true;
  EXPECT_TRUE(waitFor([&] { return diagnostic("message") == "mapping"; }, 10.0)) << diagnostic("message");
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_floor_mapper");
}
