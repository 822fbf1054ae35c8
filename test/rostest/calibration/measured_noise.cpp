// The classifier's noise model under sensor_profile measured is the one the calibration published on ~plane.
#include "floor_features/FloorPlane.h"
#include "floor_features/GridMap.h"

#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <mutex>
#include <string>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;

TEST(MeasuredNoise, TheClassifierUsesTheNoiseTheCalibrationMeasured)
{
  ros::NodeHandle nh;
  std::mutex mutex;
  FloorPlane::ConstPtr plane;
  std::string model;
  // Someone must want the classifier's output, or it does not run.
  ros::Subscriber map_sub =
      nh.subscribe<GridMap>("/camera/floor_classifier/grid_map", 1,
                            [&](const GridMap::ConstPtr&) { std::lock_guard<std::mutex> lock(mutex); });
  ros::Subscriber plane_sub = nh.subscribe<FloorPlane>("/camera/floor_calibration/plane", 1,
                                                       [&](const FloorPlane::ConstPtr& m)
                                                       {
                                                         std::lock_guard<std::mutex> lock(mutex);
                                                         plane = m;
                                                       });
  ros::Subscriber diagnostics_sub =
      nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50,
                                                     [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
                                                     {
                                                       for (const diagnostic_msgs::DiagnosticStatus& status : m->status)
                                                         if (status.name.find("floor_classifier") != std::string::npos)
                                                           for (const diagnostic_msgs::KeyValue& kv : status.values)
                                                             if (kv.key == "noise model")
                                                             {
                                                               std::lock_guard<std::mutex> lock(mutex);
                                                               model = kv.value;
                                                             }
                                                     });
  ASSERT_TRUE(waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(mutex);
        return plane && plane->noise_measured;
      },
      60.0))
      << "the calibration published no measured noise model";
  // "measured: sigma_z = A mm + B z^2, patch P px" once the classifier has the plane's model.
  double a_mm = -1.0, b = -1.0, patch_px = -1.0;
  ASSERT_TRUE(waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(mutex);
        return model.find("measured: sigma_z = ") == 0 && model.find("no measured model") == std::string::npos &&
               std::sscanf(model.c_str(), "measured: sigma_z = %lf mm + %lf z^2, patch %lf", &a_mm, &b, &patch_px) == 3;
      },
      20.0))
      << "the classifier's noise model: '" << model << "'";
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_NEAR(a_mm, plane->noise_a * 1000.0, 1e-3 * (1.0 + plane->noise_a * 1000.0)) << model;
  EXPECT_NEAR(b, plane->noise_b, 1e-4 * (1e-3 + plane->noise_b)) << model;
  // The noise's correlation came with it: the simulator's pixels are independent (about 1 px).
  EXPECT_GE(plane->noise_correlation_px, 1.0);
  EXPECT_LE(plane->noise_correlation_px, 1.5);
  EXPECT_NEAR(patch_px, plane->noise_correlation_px, 1e-3 * plane->noise_correlation_px) << model;
  // Not the Kinect v1 default (a 0, b 1.6e-3): the model came from the floor.
  EXPECT_FALSE(a_mm == 0.0 && std::abs(b - 1.6e-3) < 1e-9) << model;
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_measured_noise");
}
