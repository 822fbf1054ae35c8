// A knocked camera found by the calibration (a level IMU on the robot, the floor 3 deg off the saved calibration):
// the fault on ~plane makes the mapper's remembered floor near the robot unknown; a new calibration, OK.
#include "mapper/degraded_input_fixture.h"

#include "support/rostest_main.h"

#include <sensor_msgs/Imu.h>
#include <std_srvs/Trigger.h>

namespace floor_features
{
namespace test
{
namespace
{
constexpr double kG = 9.80665;
/// Drivable cells remembered near the robot before the knock: at least the driven-over floor under the chair (56 x
/// 36 cells; what the knocked camera sees, read with the 40 deg calibration, is a 3 deg slope).
constexpr int kRemembered = 1500;

class MapperKnockTest : public testing::Test
{
protected:
  void SetUp() override
  {
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("/camera/imu", 50);
    map_sub_ = nh_.subscribe<GridMap>("/camera/floor_mapper/grid_map", 5,
                                      [this](const GridMap::ConstPtr& m)
                                      {
                                        const Counts counts = countMap(*m);
                                        std::lock_guard<std::mutex> lock(mutex_);
                                        map_counts_ = counts;
                                        map_stamp_ = m->info.header.stamp;
                                      });
    costmap_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>("/camera/floor_mapper/costmap", 5,
                                                          [this](const nav_msgs::OccupancyGrid::ConstPtr& m)
                                                          {
                                                            const Counts counts = countCostmap(*m);
                                                            std::lock_guard<std::mutex> lock(mutex_);
                                                            costmap_counts_ = counts;
                                                          });
    plane_sub_ = nh_.subscribe<FloorPlane>("/camera/floor_calibration/plane", 2,
                                           [this](const FloorPlane::ConstPtr& m)
                                           {
                                             std::lock_guard<std::mutex> lock(mutex_);
                                             plane_ = m;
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
  }
  void TearDown() override
  {
    imu_running_ = false;
    if (imu_thread_.joinable())
      imu_thread_.join();
  }

  /// A level accelerometer on the robot at 100 Hz: gravity did not move.
  void startLevelImu()
  {
    imu_running_ = true;
    imu_thread_ = std::thread(
        [this]
        {
          ros::WallRate rate(100.0);
          while (imu_running_ && ros::ok())
          {
            sensor_msgs::ImuPtr imu(new sensor_msgs::Imu);
            imu->header.stamp = ros::Time::now();
            imu->header.frame_id = "base_footprint";
            imu->orientation_covariance[0] = -1.0;
            imu->linear_acceleration.z = kG;
            imu_pub_.publish(imu);
            rate.sleep();
          }
        });
  }

  FloorPlane::ConstPtr plane()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return plane_;
  }
  Counts mapCounts(ros::Time* stamp = nullptr)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stamp)
      *stamp = map_stamp_;
    return map_counts_;
  }
  Counts costmapCounts()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return costmap_counts_;
  }
  std::string diagnosticMessage(unsigned char* level = nullptr)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (level)
      *level = mapper_status_.level;
    return mapper_status_.message;
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  Counts map_counts_, costmap_counts_;
  ros::Time map_stamp_;
  FloorPlane::ConstPtr plane_;
  diagnostic_msgs::DiagnosticStatus mapper_status_;
  ros::Publisher imu_pub_;
  std::atomic<bool> imu_running_ { false };
  std::thread imu_thread_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber map_sub_, costmap_sub_, plane_sub_, diagnostics_sub_;
};

TEST_F(MapperKnockTest, TheCalibrationsKnockMakesTheFloorNearTheRobotUnknown)
{
  // The saved calibration in use; the mapper remembers the floor in view and under the chair.
  ASSERT_TRUE(waitFor([this] { return plane() != nullptr; }, 30.0)) << "no ~plane";
  ASSERT_TRUE(waitFor(
      [this] { return mapCounts().drivable_near > kRemembered && costmapCounts().drivable_near > kRemembered; }, 60.0))
      << mapCounts().drivable_near << " drivable cells near the robot";
  std::printf("before the knock: %d drivable cells near the robot, %d obstacle cells\n", mapCounts().drivable_near,
              mapCounts().obstacle);
  EXPECT_TRUE(waitFor([this] { return diagnosticMessage() == "mapping"; }, 10.0)) << diagnosticMessage();

  startLevelImu();
  ASSERT_TRUE(waitFor([this] { return !plane()->fault.empty(); }, 10.0)) << "no fault on ~plane";
  const FloorPlane::ConstPtr knocked = plane();
  EXPECT_NE(knocked->fault.find("camera knocked"), std::string::npos) << knocked->fault;
  ASSERT_TRUE(waitFor([this] { return mapCounts().drivable_near == 0 && costmapCounts().drivable_near == 0; }, 5.0))
      << mapCounts().drivable_near << " drivable cells near the robot, remembered after the knock";
  ros::Time map_stamp;
  mapCounts(&map_stamp);
  // From the fault's stamp: its delivery through the manager the whole pipeline shares is in it too.
  constexpr double kDeliveryS = 0.6;
  std::printf("~grid_map: the floor near the robot unknown %.3f s after the fault on ~plane (allowed %.3f s)\n",
              (map_stamp - knocked->header.stamp).toSec(), kCheckPeriodS + kSlackS + kDeliveryS);
  EXPECT_LE((map_stamp - knocked->header.stamp).toSec(), kCheckPeriodS + kSlackS + kDeliveryS);
  EXPECT_TRUE(waitFor(
      [this]
      {
        unsigned char level = 255;
        const std::string message = diagnosticMessage(&level);
        return message.find("calibration /camera/floor_calibration/plane: camera knocked") != std::string::npos &&
               level == diagnostic_msgs::DiagnosticStatus::ERROR;
      },
      5.0))
      << diagnosticMessage();

  // Recalibrated at the knocked pose: the fault is gone, the mapper is OK and sees the floor again.
  std_srvs::Trigger calibrate;
  ASSERT_TRUE(ros::service::call("/camera/floor_calibration/calibrate", calibrate));
  ASSERT_TRUE(calibrate.response.success) << calibrate.response.message;
  ASSERT_TRUE(waitFor([this] { return plane()->fault.empty(); }, 5.0)) << plane()->fault;
  EXPECT_TRUE(waitFor([this] { return diagnosticMessage() == "mapping"; }, 10.0)) << diagnosticMessage();
  EXPECT_TRUE(waitFor([this] { return mapCounts().drivable_near > kRemembered; }, 10.0)) << mapCounts().drivable_near;
}

}  // namespace
}  // namespace test
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_mapper_knock");
}
