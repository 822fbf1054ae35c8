// GridMap messages both ways: toGridMapMessage then fromGridMapMessage gives back the grid's geometry, classes and
// the layers the floor map reads, as views into the message (no copy), for the classifier's layer order and the
// fused map's; and a grid the map cannot read is refused with the reason. No master needed.
#include "floor_features/ros/grid_conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace floor_features
{
namespace
{
const char* const kFrame = "base_footprint";

/// A 6 x 5 cell grid at 0.1 m with every classifier layer, distinct values in each, NaN in some cells.
ClassifiedGrid classifiedGrid()
{
  ClassifiedGrid grid;
  grid.geometry.resolution_m = 0.1;
  grid.geometry.length_x_m = 0.6;  // 6 rows along x
  grid.geometry.length_y_m = 0.5;  // 5 cols along y
  grid.geometry.center_m = Eigen::Vector2d(0.8, -0.1);
  grid.classes.resize(6, 5);
  for (Eigen::Index i = 0; i < grid.classes.size(); ++i)
    grid.classes(i) = static_cast<std::uint8_t>(i % kNumFloorClasses);
  for (int l = 0; l < layers::kCount; ++l)
  {
    grid.layer_names.emplace_back(layers::name(l));
    Eigen::MatrixXf layer(6, 5);
    for (Eigen::Index i = 0; i < layer.size(); ++i)
      layer(i) = (i + l) % 7 == 0 ? std::numeric_limits<float>::quiet_NaN() : 0.25f * l + 0.001f * i;
    grid.layers.push_back(layer);
  }
  grid.layers[layers::kClass] = grid.classes.cast<float>();
  return grid;
}

std_msgs::Header header(const std::string& frame_id)
{
  std_msgs::Header h;
  h.frame_id = frame_id;
  h.stamp = ros::Time(12.5);
  return h;
}

/// The same values, NaN where the layer has NaN, bit for bit elsewhere.
::testing::AssertionResult sameValues(const float* values, const Eigen::MatrixXf& layer)
{
  if (values == nullptr)
    return ::testing::AssertionFailure() << "no layer";
  for (Eigen::Index i = 0; i < layer.size(); ++i)
  {
    const bool same = std::isnan(layer(i)) ? std::isnan(values[i]) : std::memcmp(&values[i], &layer(i), 4) == 0;
    if (!same)
      return ::testing::AssertionFailure() << "cell " << i << ": " << values[i] << " instead of " << layer(i);
  }
  return ::testing::AssertionSuccess();
}

void expectSameGeometry(const GridGeometry& got, const GridGeometry& expected)
{
  EXPECT_DOUBLE_EQ(got.resolution_m, expected.resolution_m);
  EXPECT_DOUBLE_EQ(got.length_x_m, expected.length_x_m);
  EXPECT_DOUBLE_EQ(got.length_y_m, expected.length_y_m);
  EXPECT_DOUBLE_EQ(got.center_m.x(), expected.center_m.x());
  EXPECT_DOUBLE_EQ(got.center_m.y(), expected.center_m.y());
  EXPECT_EQ(got.rows(), expected.rows());
  EXPECT_EQ(got.cols(), expected.cols());
}
}  // namespace

TEST(GridMapRoundTrip, ClassifiedGridGivesBackItsGeometryClassesAndLayers)
{
  const ClassifiedGrid grid = classifiedGrid();
  const GridMapPtr msg = toGridMapMessage(grid, header(kFrame));
  GridObservation obs;
  const std::string why = fromGridMapMessage(*msg, kFrame, obs);
  ASSERT_TRUE(why.empty()) << why;
  expectSameGeometry(obs.geometry, grid.geometry);
  EXPECT_TRUE(sameValues(obs.classes, grid.classes.cast<float>()));
  EXPECT_TRUE(sameValues(obs.classes, grid.layers[layers::kClass]));
  EXPECT_TRUE(sameValues(obs.point_count, grid.layers[layers::kPointCount]));
  EXPECT_TRUE(sameValues(obs.height_sigma, grid.layers[layers::kHeightSigma]));
  EXPECT_TRUE(sameValues(obs.elevation, grid.layers[layers::kElevation]));
  // Views into the message, not copies (the mapper fuses the classifier's own message).
  EXPECT_EQ(obs.classes, msg->data[layers::kClass].data.data());
  EXPECT_EQ(obs.point_count, msg->data[layers::kPointCount].data.data());
  EXPECT_EQ(obs.height_sigma, msg->data[layers::kHeightSigma].data.data());
  EXPECT_EQ(obs.elevation, msg->data[layers::kElevation].data.data());
  // The same observation the map takes from the grid itself.
  const GridObservation direct = observationOf(grid);
  expectSameGeometry(obs.geometry, direct.geometry);
  EXPECT_EQ(std::memcmp(obs.classes, direct.classes, 30 * sizeof(float)), 0);
  EXPECT_TRUE(obs.camera_xy_m == direct.camera_xy_m);
  // Every layer, by name, as toGridMapMessage wrote it.
  ASSERT_EQ(msg->layers, grid.layer_names);
  ASSERT_EQ(msg->data.size(), grid.layers.size());
  for (std::size_t i = 0; i < grid.layers.size(); ++i)
    EXPECT_TRUE(sameValues(msg->data[i].data.data(), grid.layer(grid.layer_names[i]))) << grid.layer_names[i];
}

TEST(GridMapRoundTrip, FusedGridIsReadByLayerNameNotIndex)
{
  // The fused map's layers: class first, then elevation, variance, age, evidence; no point_count, no height_sigma.
  FloorMap map;
  ClassifiedGrid seen = classifiedGrid();
  seen.layers[layers::kPointCount].setConstant(10.0f);  // confident cells: one frame makes a hazard
  seen.layers[layers::kHeightSigma].setConstant(0.005f);
  map.fuse(seen, Pose2D(), 0.0);
  map.fuse(seen, Pose2D(), 0.1);
  FusedGrid fused;
  map.snapshot(0.1, fused);
  const GridMapPtr msg = toGridMapMessage(fused, header("odom"));
  GridObservation obs;
  const std::string why = fromGridMapMessage(*msg, "odom", obs);
  ASSERT_TRUE(why.empty()) << why;
  expectSameGeometry(obs.geometry, fused.geometry);
  EXPECT_TRUE(sameValues(obs.classes, fused.layers[map_layers::kClass]));
  EXPECT_TRUE(sameValues(obs.classes, fused.classes.cast<float>()));
  EXPECT_TRUE(sameValues(obs.elevation, fused.layers[map_layers::kElevation]));
  EXPECT_EQ(obs.point_count, nullptr);
  EXPECT_EQ(obs.height_sigma, nullptr);
  EXPECT_GT(fused.class_counts[static_cast<int>(FloorClass::kObstacle)], 0);
}

TEST(GridMapRoundTrip, RefusesWhatTheMapCannotReadWithAReason)
{
  const ClassifiedGrid grid = classifiedGrid();
  GridObservation obs;

  GridMap msg = *toGridMapMessage(grid, header("camera_link"));
  std::string why = fromGridMapMessage(msg, kFrame, obs);
  EXPECT_NE(why.find("'camera_link'"), std::string::npos) << why;

  msg = *toGridMapMessage(grid, header(kFrame));
  msg.outer_start_index = 2;
  why = fromGridMapMessage(msg, kFrame, obs);
  EXPECT_NE(why.find("start index"), std::string::npos) << why;

  msg = *toGridMapMessage(grid, header(kFrame));
  msg.info.resolution = 0.0;
  why = fromGridMapMessage(msg, kFrame, obs);
  EXPECT_NE(why.find("bad grid geometry"), std::string::npos) << why;

  msg = *toGridMapMessage(grid, header(kFrame));
  msg.data[layers::kClass].data.pop_back();  // one value short
  why = fromGridMapMessage(msg, kFrame, obs);
  EXPECT_NE(why.find("no 'class' layer of 30 cells"), std::string::npos) << why;

  msg = *toGridMapMessage(grid, header(kFrame));
  msg.layers[layers::kClass] = "classes";
  why = fromGridMapMessage(msg, kFrame, obs);
  EXPECT_NE(why.find("no 'class' layer"), std::string::npos) << why;

  // An optional layer of the wrong size is left out, not read past its end.
  msg = *toGridMapMessage(grid, header(kFrame));
  msg.data[layers::kPointCount].data.resize(12);
  why = fromGridMapMessage(msg, kFrame, obs);
  ASSERT_TRUE(why.empty()) << why;
  EXPECT_EQ(obs.point_count, nullptr);
  EXPECT_NE(obs.elevation, nullptr);
}

}  // namespace floor_features
