// The IMU through the nodelets, on a camera knocked from 40 deg (the saved calibration) to 43 deg:
// - without an IMU the drift is only a warning;
// - a level IMU on the robot reveals the knock: ~plane carries the fault and the classifier's cells are all unknown
//   within 1.5 s of the IMU's first sample;
// - ~calibrate clears it (the robot's IMU is not used for the camera's pitch and roll: it reaches the camera through
//   the calibration itself);
// - the camera's own accelerometer (in the optical frame) gives the next calibration its pitch and roll;
// - the robot on a 7 deg cross slope: an error, no knock;
// - the IMU stops: the classifier says so and classifies on.
#include "floor_features/FloorPlane.h"
#include "floor_features/common/angles.h"

#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <std_srvs/Trigger.h>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;

constexpr double kG = 9.80665;

class ImuFixture : public testing::Test
{
protected:
  void SetUp() override
  {
    costmap_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(
        "/camera/floor_classifier/costmap", 2,
        [this](const nav_msgs::OccupancyGrid::ConstPtr& m)
        {
          const bool known = std::any_of(m->data.begin(), m->data.end(), [](std::int8_t v) { return v >= 0; });
          std::lock_guard<std::mutex> lock(mutex_);
          ++costmaps_;
          last_known_ = known;
          if (!known && watching_unknown_ && first_all_unknown_.isZero())
            first_all_unknown_ = m->header.stamp;
        });
    plane_sub_ = nh_.subscribe<FloorPlane>("/camera/floor_calibration/plane", 2,
                                           [this](const FloorPlane::ConstPtr& m)
                                           {
                                             std::lock_guard<std::mutex> lock(mutex_);
                                             plane_ = m;
                                             if (!m->fault.empty() && fault_at_.isZero())
                                               fault_at_ = m->header.stamp;
                                           });
    diagnostics_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 50,
        [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
        {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const diagnostic_msgs::DiagnosticStatus& status : m->status)
          {
            diagnostics_[status.name] = status;
          }
        });
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("/camera/imu", 50);
  }

  void TearDown() override { stopImu(); }

  /// Publishes `up` (unit, in `frame`) scaled to g at 100 Hz until stopImu().
  void startImu(const std::string& frame, const Eigen::Vector3d& up)
  {
    stopImu();
    imu_running_ = true;
    imu_thread_ = std::thread(
        [this, frame, up]
        {
          ros::WallRate rate(100.0);
          while (imu_running_ && ros::ok())
          {
            sensor_msgs::ImuPtr imu(new sensor_msgs::Imu);
            imu->header.stamp = ros::Time::now();
            imu->header.frame_id = frame;
            imu->orientation_covariance[0] = -1.0;  // no orientation, as a plain accelerometer + gyro
            imu->linear_acceleration.x = up.x() * kG;
            imu->linear_acceleration.y = up.y() * kG;
            imu->linear_acceleration.z = up.z() * kG;
            imu_pub_.publish(imu);
            rate.sleep();
          }
        });
  }

  void stopImu()
  {
    imu_running_ = false;
    if (imu_thread_.joinable())
      imu_thread_.join();
  }

  FloorPlane::ConstPtr plane()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return plane_;
  }

  /// The latest status of the nodelet whose name contains `nodelet`, and whether one arrived.
  bool status(const std::string& nodelet, diagnostic_msgs::DiagnosticStatus& out)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& named : diagnostics_)
      if (named.first.find(nodelet) != std::string::npos)
      {
        out = named.second;
        return true;
      }
    return false;
  }

  static std::string value(const diagnostic_msgs::DiagnosticStatus& status, const std::string& key)
  {
    for (const diagnostic_msgs::KeyValue& kv : status.values)
      if (kv.key == key)
        return kv.value;
    return "";
  }

  bool calibrate(std::string& message)
  {
    std_srvs::Trigger call;
    if (!ros::service::call("/camera/floor_calibration/calibrate", call))
    {
      message = "the service call failed";
      return false;
    }
    message = call.response.message;
    return call.response.success;
  }

  bool classifierKnows(double timeout_s)
  {
    return waitFor(
        [this]
        {
          std::lock_guard<std::mutex> lock(mutex_);
          return costmaps_ > 0 && last_known_;
        },
        timeout_s);
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  ros::Publisher imu_pub_;
  std::thread imu_thread_;
  std::atomic<bool> imu_running_ { false };
  int costmaps_ = 0;
  bool last_known_ = false;
  bool watching_unknown_ = false;
  ros::Time first_all_unknown_;  // message stamps (ros::Time is wall time here): the pipeline, not this node
  ros::Time fault_at_;
  FloorPlane::ConstPtr plane_;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber costmap_sub_, plane_sub_, diagnostics_sub_;
};

// imu.test.
TEST_F(ImuFixture, AKnockedCameraTheCalibrationWithGravityAndALostImu)
{
  // The saved 40 deg calibration is in use, and the classifier maps with it.
  ASSERT_TRUE(waitFor([this] { return plane() != nullptr; }, 30.0)) << "no ~plane";
  EXPECT_NE(plane()->source.find("calibration_40deg.yaml"), std::string::npos) << plane()->source;
  ASSERT_TRUE(classifierKnows(30.0)) << "the classifier maps nothing";

  // Without an IMU the 3 deg drift is a warning, no fault (drift_check_period 1 s: two checks).
  diagnostic_msgs::DiagnosticStatus calibration;
  ASSERT_TRUE(waitFor(
      [&] { return status("floor_calibration", calibration) && !value(calibration, "drift angle [deg]").empty(); },
      10.0));
  ros::WallDuration(2.5).sleep();
  ASSERT_TRUE(status("floor_calibration", calibration));
  EXPECT_NEAR(std::stod(value(calibration, "drift angle [deg]")), 3.0, 0.5);
  EXPECT_EQ(calibration.level, diagnostic_msgs::DiagnosticStatus::WARN) << calibration.message;
  EXPECT_TRUE(plane()->fault.empty()) << plane()->fault;
  EXPECT_TRUE(classifierKnows(1.0));

  // A level IMU on the robot: gravity did not move, the floor did: knocked, soon all cells unknown.
  const ros::Time imu_start = ros::Time::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    watching_unknown_ = true;  // the all-unknown maps of the start-up (before the calibration's tf) do not count
  }
  startImu("base_footprint", Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(waitFor([this] { return !plane()->fault.empty(); }, 5.0)) << "no fault on ~plane";
  EXPECT_NE(plane()->fault.find("camera knocked"), std::string::npos) << plane()->fault;
  ASSERT_TRUE(waitFor(
      [this]
      {
        std::lock_guard<std::mutex> lock(mutex_);
        return !first_all_unknown_.isZero();
      },
      5.0))
      << "the classifier still maps after the knock";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double fault_s = (fault_at_ - imu_start).toSec();
    const double unknown_s = (first_all_unknown_ - imu_start).toSec();
    std::printf("knocked camera: fault on ~plane after %.3f s, all cells unknown after %.3f s of IMU\n", fault_s,
                unknown_s);
    // The knock checks come ten times a second (the drift checks here once a second); the bound leaves room for the
    // test command's background builds, which slow the pipeline (README, the knocked camera).
    EXPECT_GT(unknown_s, 0.0);
    EXPECT_LT(unknown_s, 1.5);
    EXPECT_FALSE(last_known_);
  }
  ASSERT_TRUE(waitFor(
      [&] {
        return status("floor_calibration", calibration) &&
               calibration.message.find("camera knocked") != std::string::npos;
      },
      5.0))
      << calibration.message;
  EXPECT_EQ(calibration.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  diagnostic_msgs::DiagnosticStatus classifier;
  ASSERT_TRUE(waitFor(
      [&] {
        return status("floor_classifier", classifier) && classifier.message.find("camera knocked") != std::string::npos;
      },
      5.0))
      << classifier.message;

  // Recalibrated: the fault is gone, the floor found at the knocked 43 deg; the robot's IMU gave nothing to it.
  std::string message;
  ASSERT_TRUE(calibrate(message)) << message;
  ASSERT_TRUE(waitFor([this] { return plane()->source == "live"; }, 5.0));
  EXPECT_TRUE(plane()->fault.empty()) << plane()->fault;
  EXPECT_NEAR(plane()->pitch * kRadToDeg, 43.0, 0.5);
  EXPECT_FALSE(plane()->gravity_used);
  ASSERT_TRUE(waitFor(
      [&]
      {
        return status("floor_calibration", calibration) &&
               value(calibration, "gravity in the calibration").find("on the robot") != std::string::npos;
      },
      5.0))
      << value(calibration, "gravity in the calibration");
  EXPECT_TRUE(classifierKnows(5.0)) << "the classifier does not map again after the recalibration";

  // The camera's own accelerometer: "up" in the optical frame (the true one: the new floor's normal, tilted by
  // 0.5 deg about the optical axis as a factory-calibrated IMU may be).
  const Eigen::Vector3d floor_up(plane()->plane[0], plane()->plane[1], plane()->plane[2]);
  const double bias_rad = 0.5 / kRadToDeg;
  const Eigen::Vector3d imu_up =
      Eigen::Vector3d(floor_up.x() * std::cos(bias_rad) - floor_up.y() * std::sin(bias_rad),
                      floor_up.x() * std::sin(bias_rad) + floor_up.y() * std::cos(bias_rad), floor_up.z())
          .normalized();
  startImu(plane()->header.frame_id, imu_up);
  ros::WallDuration(1.0).sleep();  // the rest window fills
  ASSERT_TRUE(calibrate(message)) << message;
  ASSERT_TRUE(waitFor([this] { return plane()->gravity_used; }, 5.0)) << "gravity not used in the calibration";
  const FloorPlane::ConstPtr with_gravity = plane();
  std::printf("calibration with the camera's IMU: pitch %.3f deg, roll %.3f deg, floor %.3f deg off gravity\n",
              with_gravity->pitch * kRadToDeg, with_gravity->roll * kRadToDeg, with_gravity->gravity_angle * kRadToDeg);
  // The fitted floor is off gravity by the IMU's error: 0.5 deg about the optical axis, of which the floor normal
  // (mostly along y and z) shows the part off that axis.
  const double imu_error_rad = angleBetweenVectors(floor_up, imu_up);
  EXPECT_NEAR(with_gravity->gravity_angle, imu_error_rad, 0.1 / kRadToDeg);
  const Eigen::Vector3d recorded(with_gravity->gravity_up[0], with_gravity->gravity_up[1], with_gravity->gravity_up[2]);
  EXPECT_LT((recorded - imu_up).norm(), 1e-3);
  EXPECT_TRUE(with_gravity->fault.empty());
  ASSERT_TRUE(waitFor(
      [&]
      {
        return status("floor_classifier", classifier) && value(classifier, "gravity").find("in use") == 0 &&
               classifier.level == diagnostic_msgs::DiagnosticStatus::OK;
      },
      5.0))
      << classifier.message << " / " << value(classifier, "gravity");
  EXPECT_TRUE(classifierKnows(5.0));

  // The robot rolled 7 deg, its left side up (an IMU on the robot, read through the calibration): beyond
  // max_cross_slope (5 deg), an error; the camera has not moved against the robot, so no knock.
  const double roll_rad = 7.0 / kRadToDeg;
  startImu("base_footprint", Eigen::Vector3d(0.0, std::sin(roll_rad), std::cos(roll_rad)));
  // The roll is low-passed (0.2 s): the error comes once it passes 5 deg, the reading settles at 7 after.
  auto roll_deg = [&]
  {
    const std::string text = value(classifier, "robot roll [deg]");
    return text.empty() ? std::nan("") : std::stod(text);
  };
  ASSERT_TRUE(waitFor(
      [&]
      {
        return status("floor_classifier", classifier) && classifier.message.find("cross slope") != std::string::npos &&
               std::abs(roll_deg() - 7.0) < 0.2;
      },
      5.0))
      << classifier.message << " / roll " << value(classifier, "robot roll [deg]");
  EXPECT_EQ(classifier.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_NEAR(roll_deg(), 7.0, 0.2) << value(classifier, "robot roll [deg]");
  EXPECT_TRUE(plane()->fault.empty()) << plane()->fault;

  // The IMU stops: the classifier says so and goes on mapping, relative to the robot.
  stopImu();
  ASSERT_TRUE(waitFor(
      [&]
      { return status("floor_classifier", classifier) && classifier.message.find("IMU lost") != std::string::npos; },
      5.0))
      << classifier.message;
  EXPECT_EQ(classifier.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_TRUE(classifierKnows(2.0));
}

// imu_auto_recalibrate.test: the same knock with ~auto_recalibrate: the fault, then a new calibration by itself
// as soon as the view is clean floor (here at once: the knocked camera still sees level floor).
TEST_F(ImuFixture, AutoRecalibrateAfterAKnock)
{
  ASSERT_TRUE(waitFor([this] { return plane() != nullptr; }, 30.0)) << "no ~plane";
  ASSERT_TRUE(classifierKnows(30.0)) << "the classifier maps nothing";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    watching_unknown_ = true;
  }
  startImu("base_footprint", Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(waitFor([this] { return !plane()->fault.empty(); }, 5.0)) << "no fault on ~plane";
  EXPECT_NE(plane()->fault.find("camera knocked"), std::string::npos) << plane()->fault;
  ASSERT_TRUE(waitFor([this] { return plane()->source == "live" && plane()->fault.empty(); }, 10.0))
      << "no new calibration after the knock: " << plane()->fault;
  EXPECT_NEAR(plane()->pitch * kRadToDeg, 43.0, 0.5);
  EXPECT_TRUE(classifierKnows(5.0)) << "the classifier does not map again after the recalibration";
  // The new calibration is the knocked pose: no second knock.
  ros::WallDuration(1.0).sleep();
  EXPECT_TRUE(plane()->fault.empty()) << plane()->fault;
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_imu");
}
