// The pipeline end to end: calibration from the player's frames, the tf, the map's layout and content
// (cell for cell what the core computes for the same frame and transform), and live reconfiguration.
#include "floor_features/FloorPlane.h"
#include "floor_features/GridMap.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/sim/simulator.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include "support/wait_for.h"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;

const std_msgs::Float32MultiArray* layerOf(const GridMap& map, const std::string& name)
{
  const auto it = std::find(map.layers.begin(), map.layers.end(), name);
  return it == map.layers.end() ? nullptr : &map.data[static_cast<std::size_t>(it - map.layers.begin())];
}

class PipelineTest : public testing::Test
{
protected:
  void SetUp() override
  {
    plane_sub_ = nh_.subscribe<FloorPlane>("/camera/floor_calibration/plane", 1,
                                           [this](const FloorPlane::ConstPtr& m)
                                           {
                                             std::lock_guard<std::mutex> lock(mutex_);
                                             plane_ = m;
                                           });
    map_sub_ = nh_.subscribe<GridMap>("/camera/floor_classifier/grid_map", 2,
                                      [this](const GridMap::ConstPtr& m)
                                      {
                                        const bool classified = anyCellKnown(*m);
                                        std::lock_guard<std::mutex> lock(mutex_);
                                        map_ = m;
                                        ++maps_;
                                        if (classified)
                                          classified_times_.push_back(ros::WallTime::now());
                                        else if (!classified_times_.empty())
                                          ++unknown_after_classified_;
                                      });
  }

  FloorPlane::ConstPtr plane()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return plane_;
  }
  GridMap::ConstPtr map()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return map_;
  }

  // A map with a known cell: the classifier had a calibration (before it, every map is all unknown).
  static bool anyCellKnown(const GridMap& map)
  {
    const std_msgs::Float32MultiArray* classes = layerOf(map, "class");
    return classes != nullptr && std::any_of(classes->data.begin(), classes->data.end(),
                                             [](float c) { return c != static_cast<float>(FloorClass::kUnknown); });
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  FloorPlane::ConstPtr plane_;
  GridMap::ConstPtr map_;
  int maps_ = 0;
  std::vector<ros::WallTime> classified_times_;  // arrival of each map with a known cell
  int unknown_after_classified_ = 0;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber plane_sub_;
  ros::Subscriber map_sub_;
};

// The classified maps come at the camera's 30 Hz (25-35 Hz over 10 s, as hztest would judge it); the
// all-unknown maps of before the calibration do not count, and none comes once the classifier classifies.
TEST_F(PipelineTest, ClassifiedMapsAt30Hz)
{
  ASSERT_TRUE(waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(mutex_);
        return !classified_times_.empty();
      },
      60.0))
      << "no classified map (" << maps_ << " maps, all unknown)";
  ros::WallTime first;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    first = classified_times_.front();
  }
  const double window_s = 10.0;
  ros::WallDuration(1.0 + window_s).sleep();
  std::lock_guard<std::mutex> lock(mutex_);
  // From 1 s after the first classified map (the pipeline settled), over the window.
  const ros::WallTime from = first + ros::WallDuration(1.0);
  const ros::WallTime to = from + ros::WallDuration(window_s);
  const long in_window = std::count_if(classified_times_.begin(), classified_times_.end(),
                                       [&](const ros::WallTime& t) { return t >= from && t < to; });
  const double hz = static_cast<double>(in_window) / window_s;
  EXPECT_GE(hz, 25.0) << in_window << " classified maps in " << window_s << " s";
  EXPECT_LE(hz, 35.0) << in_window << " classified maps in " << window_s << " s";
  EXPECT_EQ(unknown_after_classified_, 0) << "all-unknown maps after the first classified one";
}

TEST_F(PipelineTest, CalibratesPublishesTheTfAndClassifiesAsTheCore)
{
  // 1. The calibration finds the scene's camera: 1.0 m, 40 deg, no roll.
  ASSERT_TRUE(waitFor([&] { return plane() != nullptr; }, 40.0)) << "no ~plane from the calibration";
  const FloorPlane::ConstPtr floor = plane();
  EXPECT_NEAR(floor->pitch * 180.0 / M_PI, 40.0, 0.5);
  EXPECT_NEAR(floor->roll * 180.0 / M_PI, 0.0, 0.5);
  EXPECT_NEAR(floor->height, 1.0, 0.01);
  EXPECT_LT(floor->rms, 0.01);
  EXPECT_EQ(floor->header.frame_id, "camera_depth_optical_frame");

  // 2. The static transform is there.
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  geometry_msgs::TransformStamped transform;
  ASSERT_TRUE(waitFor(
      [&]
      {
        try
        {
          transform = buffer.lookupTransform("base_footprint", "camera_depth_optical_frame", ros::Time(0));
          return true;
        }
        catch (const tf2::TransformException&)
        {
          return false;
        }
      },
      10.0));
  EXPECT_NEAR(transform.transform.translation.z, 1.0, 0.01);
  const Eigen::Isometry3d base_from_camera = tf2::transformToEigen(transform);

  // 3. A map made after the calibration: grid_map's layout, the design's layers.
  const ros::Time calibrated = floor->header.stamp;
  ASSERT_TRUE(waitFor([&] { return map() && map()->info.header.stamp > calibrated + ros::Duration(0.2); }, 20.0));
  const GridMap::ConstPtr grid = map();
  EXPECT_EQ(grid->info.header.frame_id, "base_footprint");
  for (const char* name : { "elevation", "elevation_filled", "gradient", "elevation_smooth", "slope", "class" })
    EXPECT_NE(layerOf(*grid, name), nullptr) << "no layer " << name;
  const std_msgs::Float32MultiArray* classes = layerOf(*grid, "class");
  ASSERT_NE(classes, nullptr);
  ASSERT_EQ(classes->layout.dim.size(), 2u);
  EXPECT_EQ(classes->layout.dim[0].label, "column_index");
  EXPECT_EQ(classes->layout.dim[1].label, "row_index");

  // 4. The core, given the same frame and transform, gives the same classes cell for cell.
  Scene scene;
  std::string error;
  ASSERT_TRUE(
      loadSceneFile(std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/fig54_box_cord.yaml", scene, &error))
      << error;
  SimulatedFrame frame;
  renderFrame(scene, frame, 0);
  FloorClassifier classifier;
  const ClassifiedGrid& expected = classifier.classify(frame.depth.view(), frame.intrinsics, base_from_camera);
  ASSERT_EQ(static_cast<std::size_t>(expected.classes.size()), classes->data.size());
  int different = 0, floor_cells = 0, obstacle_cells = 0;
  for (Eigen::Index i = 0; i < expected.classes.size(); ++i)
  {
    different += static_cast<int>(classes->data[static_cast<std::size_t>(i)]) != expected.classes(i) ? 1 : 0;
    floor_cells += expected.classes(i) == static_cast<std::uint8_t>(FloorClass::kFloor) ? 1 : 0;
    obstacle_cells += expected.classes(i) == static_cast<std::uint8_t>(FloorClass::kObstacle) ? 1 : 0;
  }
  EXPECT_EQ(different, 0) << "of " << expected.classes.size() << " cells";
  EXPECT_GT(floor_cells, 1000);
  EXPECT_GT(obstacle_cells, 10);  // the large box

  // 5. Reconfigure: a 4 cm grid takes effect on the next maps.
  dynamic_reconfigure::Reconfigure reconfigure;
  dynamic_reconfigure::DoubleParameter resolution;
  resolution.name = "resolution";
  resolution.value = 0.04;
  reconfigure.request.config.doubles.push_back(resolution);
  ASSERT_TRUE(ros::service::call("/camera/floor_classifier/set_parameters", reconfigure));
  EXPECT_TRUE(waitFor([&] { return map() && std::abs(map()->info.resolution - 0.04) < 1e-9; }, 10.0));
  const GridMap::ConstPtr coarse = map();
  const std_msgs::Float32MultiArray* coarse_classes = layerOf(*coarse, "class");
  ASSERT_NE(coarse_classes, nullptr);
  EXPECT_EQ(coarse_classes->data.size(), static_cast<std::size_t>(std::lround(coarse->info.length_x / 0.04) *
                                                                  std::lround(coarse->info.length_y / 0.04)));
  resolution.value = 0.02;
  reconfigure.request.config.doubles.assign(1, resolution);
  ASSERT_TRUE(ros::service::call("/camera/floor_classifier/set_parameters", reconfigure));
}

// A classifier whose base frame no calibration publishes (floor_classifier_uncalibrated) maps every frame all
// unknown at the camera's rate: a frame does not wait for a transform no calibration has published yet. (Each
// waited tf_timeout, 0.1 s: the maps came at 10 Hz, and the first frames after a calibration queued behind the
// last wait, late by up to 0.1 s.)
TEST(UncalibratedClassifier, UnknownMapsAtTheCameraRate)
{
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<ros::WallTime> arrivals;
  int known = 0;
  ros::Subscriber sub = nh.subscribe<GridMap>(
      "/camera/floor_classifier_uncalibrated/grid_map", 2,
      [&](const GridMap::ConstPtr& m)
      {
        const std_msgs::Float32MultiArray* classes = layerOf(*m, "class");
        const bool all_unknown =
            classes != nullptr && std::all_of(classes->data.begin(), classes->data.end(),
                                              [](float c) { return c == static_cast<float>(FloorClass::kUnknown); });
        std::lock_guard<std::mutex> lock(mutex);
        arrivals.push_back(ros::WallTime::now());
        known += all_unknown ? 0 : 1;
      });
  ASSERT_TRUE(waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(mutex);
        return !arrivals.empty();
      },
      30.0))
      << "no map from the uncalibrated classifier";
  const double window_s = 3.0;
  ros::WallDuration(0.5 + window_s).sleep();
  sub.shutdown();
  std::lock_guard<std::mutex> lock(mutex);
  // From 0.5 s after the first map, over the window (the player's 30 Hz; 10 Hz when each frame waited 0.1 s).
  const ros::WallTime from = arrivals.front() + ros::WallDuration(0.5);
  const ros::WallTime to = from + ros::WallDuration(window_s);
  const long in_window =
      std::count_if(arrivals.begin(), arrivals.end(), [&](const ros::WallTime& t) { return t >= from && t < to; });
  EXPECT_GE(static_cast<double>(in_window) / window_s, 25.0) << in_window << " maps in " << window_s << " s";
  EXPECT_EQ(known, 0) << "maps with a known cell from a classifier without a transform";
}

// A floor mapper without odometry (the player publishes none here) takes every grid as it comes, at the camera's
// rate, and fuses none: until odometry's first transform a grid does not wait tf_timeout (0.05 s) for it. (Each
// waited: the mapper took 20 grids a second at the most, holding a manager thread all the while.)
TEST(MapperWithoutOdometry, TakesTheGridsAtTheCameraRate)
{
  ros::NodeHandle nh;
  std::mutex mutex;
  struct Counts  // of one diagnostics message of the mapper
  {
    ros::WallTime at;
    long received, fused;
  };
  std::vector<Counts> counts;
  ros::Subscriber sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 20,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
      {
        for (const diagnostic_msgs::DiagnosticStatus& status : m->status)
        {
          if (status.name.find("floor_mapper_no_odometry") == std::string::npos)
            continue;
          long received = -1, fused = -1;
          for (const diagnostic_msgs::KeyValue& kv : status.values)
          {
            if (kv.key == "grids received")
              received = std::stol(kv.value);
            if (kv.key == "grids fused")
              fused = std::stol(kv.value);
          }
          std::lock_guard<std::mutex> lock(mutex);
          if (received > 0)
            counts.push_back({ ros::WallTime::now(), received, fused });
        }
      });
  const auto span_s = [&]
  {
    std::lock_guard<std::mutex> lock(mutex);
    return counts.size() < 2 ? 0.0 : (counts.back().at - counts.front().at).toSec();
  };
  ASSERT_TRUE(waitFor([&] { return span_s() >= 3.0; }, 40.0)) << "no diagnostics from floor_mapper_no_odometry";
  std::lock_guard<std::mutex> lock(mutex);
  const Counts& first = counts.front();
  const Counts& last = counts.back();
  const double window_s = (last.at - first.at).toSec();
  const long grids = last.received - first.received;
  EXPECT_GE(static_cast<double>(grids) / window_s, 25.0) << grids << " grids in " << window_s << " s";
  EXPECT_EQ(last.fused, 0) << "grids fused without odometry";
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "pipeline_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
