// FloorClassifier on small analytic height maps and rendered frames. The thesis's steps on their own are in
// classification_steps_test.cpp.
#include "floor_features/classifier/classifier.h"
#include "support/classifier_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace floor_features
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::uint8_t id(FloorClass c)
{
  return static_cast<std::uint8_t>(c);
}

FloorClass classAt(const ClassifiedGrid& grid, double x, double y)
{
  int r = 0, c = 0;
  if (!grid.geometry.cellOf(x, y, r, c))
    ADD_FAILURE() << "(" << x << ", " << y << ") is outside the grid";
  return static_cast<FloorClass>(grid.classes(r, c));
}

// Fraction of the cells whose centre satisfies `inside` that have class `c`.
template <typename Inside>
double fractionOf(const ClassifiedGrid& grid, FloorClass c, Inside inside, int* cells = nullptr)
{
  int total = 0, hits = 0;
  for (int col = 0; col < grid.geometry.cols(); ++col)
    for (int row = 0; row < grid.geometry.rows(); ++row)
    {
      const Eigen::Vector2d p = grid.geometry.cellCenter(row, col);
      if (!inside(p.x(), p.y()))
        continue;
      ++total;
      hits += grid.classes(row, col) == id(c) ? 1 : 0;
    }
  if (cells)
    *cells = total;
  return total > 0 ? static_cast<double>(hits) / total : 0.0;
}

// ------------------------------------------------------------------------------------------------
// The whole classifier on analytic maps.

ClassifierParams defaultParams(double resolution = 0.02)
{
  ClassifierParams p;
  p.grid.resolution_m = resolution;
  return p;
}

TEST(ClassifierParams, EachGroupGivesItsReasonsAndTheWholeJoinsThem)
{
  ClassifierParams p;
  EXPECT_EQ(p.validate(), "");
  p.thesis.bump_gradient_m = 0.05;
  p.drops.drop_probe_m = -1.0;
  EXPECT_EQ(p.thesis.validate(), "bump_gradient_m (0.05) must be below obstacle_gradient_m (0.035)");
  EXPECT_EQ(p.drops.validate(), "drop_probe_m must be positive (-1)");
  EXPECT_EQ(p.ramps.validate(), "");
  EXPECT_EQ(p.validate(), p.thesis.validate() + "; " + p.drops.validate());
  EXPECT_THROW(FloorClassifier { p }, std::invalid_argument);
  // Across the groups: the floor-only mean's window against the grid's cells.
  ClassifierParams coarse;
  coarse.grid.resolution_m = 0.25;
  EXPECT_EQ(coarse.validate(), "smoothing_window_m must span at least 3 cells");
  coarse.bumps.bump_noise_sigmas = -1.0;
  EXPECT_EQ(coarse.bumps.validate(), "");
  EXPECT_EQ(coarse.validate(),
            "smoothing_window_m must span at least 3 cells; depth_noise_a_m, depth_noise_per_m, "
            "bump_noise_sigmas and unjudgeable_sigmas must not be negative");
}

TEST(Classifier, LevelFloorIsFloorAndUnknownStaysUnknown)
{
  FloorClassifier classifier(defaultParams());
  const GridGeometry& g = classifier.params().grid;
  const Eigen::MatrixXf map =
      test::sampleHeightMap(g, [](double x, double) { return x < 0.5 || x > 3.0 ? kNaN : 0.0; });
  const ClassifiedGrid& out = classifier.classifyElevation(map);
  EXPECT_EQ(classAt(out, 1.5, 0.0), FloorClass::kFloor);
  EXPECT_EQ(classAt(out, 0.2, 0.0), FloorClass::kUnknown);
  EXPECT_EQ(classAt(out, 3.3, 0.5), FloorClass::kUnknown);
  EXPECT_EQ(out.class_counts[id(FloorClass::kFloor)] + out.class_counts[id(FloorClass::kUnknown)], g.rows() * g.cols());
  EXPECT_EQ(out.layer("class")(0, 0), 0.0f);
  EXPECT_THROW(out.layer("nope"), std::out_of_range);
}

TEST(Classifier, LayoutCellZeroIsThePlusXPlusYCorner)
{
  FloorClassifier classifier(defaultParams());
  const GridGeometry& g = classifier.params().grid;
  // A tall box in the +x,+y corner of the grid, floor elsewhere.
  const double x_top = g.center_m.x() + 0.5 * g.length_x_m, y_left = g.center_m.y() + 0.5 * g.length_y_m;
  const Eigen::MatrixXf map =
      test::sampleHeightMap(g, [&](double x, double y) { return (x > x_top - 0.3 && y > y_left - 0.3) ? 0.3 : 0.0; });
  const ClassifiedGrid& out = classifier.classifyElevation(map);
  EXPECT_EQ(out.classes(0, 0), id(FloorClass::kObstacle));
  EXPECT_EQ(out.classes(g.rows() - 1, g.cols() - 1), id(FloorClass::kFloor));
  EXPECT_EQ(out.layers[layers::kElevation](0, 0), 0.3f);
  // Column-major: data()[1] is cell (1,0), one row toward -x.
  EXPECT_EQ(out.layers[layers::kElevation].data()[1], out.layers[layers::kElevation](1, 0));
  ASSERT_EQ(out.layer_names.size(), out.layers.size());
  for (const char* name : { "elevation", "elevation_filled", "gradient", "elevation_smooth", "slope", "class" })
    EXPECT_NO_THROW(out.layer(name)) << name;
}

TEST(Classifier, RampBorderSitsAtTheFoot)
{
  // The 0.6 m mean sees a 7 deg ramp from 9 cm before its foot on (its slope there passes ramp_slope_min):
  // the border goes back to the foot. Floor up to a cell before it is floor, the ramp from a cell after it ramp.
  FloorClassifier classifier(defaultParams());
  const double slope = 7.0 * M_PI / 180.0;
  const Eigen::MatrixXf map = test::sampleHeightMap(
      classifier.params().grid, [&](double x, double) { return x > 1.5 ? (x - 1.5) * std::tan(slope) : 0.0; });
  const ClassifiedGrid& out = classifier.classifyElevation(map);
  EXPECT_GT(fractionOf(out, FloorClass::kFloor, [](double x, double y) { return x < 1.48 && std::fabs(y) < 1.4; }),
            0.99);
  EXPECT_GT(
      fractionOf(out, FloorClass::kRamp, [](double x, double y) { return x > 1.52 && x < 1.8 && std::fabs(y) < 1.4; }),
      0.99);
  // A ramp too steep to take keeps the band: obstacle a little early is the safe side.
  const double steep = 12.0 * M_PI / 180.0;
  const Eigen::MatrixXf steep_map = test::sampleHeightMap(
      classifier.params().grid, [&](double x, double) { return x > 1.5 ? (x - 1.5) * std::tan(steep) : 0.0; });
  const ClassifiedGrid& steep_out = classifier.classifyElevation(steep_map);
  EXPECT_EQ(classAt(steep_out, 1.45, 0.0), FloorClass::kObstacle);
}

TEST(Classifier, AdaRampIsRampWithSlopeAndDirection)
{
  FloorClassifier classifier(defaultParams());
  const double slope = std::atan(1.0 / 12.0);  // 4.8 deg
  const Eigen::MatrixXf map = test::sampleHeightMap(
      classifier.params().grid, [&](double x, double) { return x > 1.5 ? (x - 1.5) * std::tan(slope) : 0.0; });
  const ClassifiedGrid& out = classifier.classifyElevation(map);
  int cells = 0;
  const double ramp_recall = fractionOf(
      out, FloorClass::kRamp, [](double x, double y) { return x > 1.5 && x < 3.5 && std::fabs(y) < 1.4; }, &cells);
  EXPECT_GT(ramp_recall, 0.8) << cells;
  EXPECT_GT(fractionOf(out, FloorClass::kFloor, [](double x, double) { return x < 1.2; }), 0.99);
  int r = 0, c = 0;
  ASSERT_TRUE(out.geometry.cellOf(2.5, 0.0, r, c));
  EXPECT_NEAR(out.layer("ramp_slope")(r, c), slope, 0.003);
  EXPECT_NEAR(out.layer("ramp_direction")(r, c), 0.0, 0.02);    // uphill toward +x
  EXPECT_TRUE(std::isnan(out.layer("ramp_slope")(r + 80, c)));  // floor cell at x = 0.9

  // A ramp rising toward -y: direction -pi/2.
  const Eigen::MatrixXf side = test::sampleHeightMap(
      classifier.params().grid, [&](double, double y) { return y < 0.0 ? -y * std::tan(slope) : 0.0; });
  const ClassifiedGrid& out2 = classifier.classifyElevation(side);
  ASSERT_TRUE(out2.geometry.cellOf(1.5, -0.8, r, c));
  EXPECT_EQ(out2.classes(r, c), id(FloorClass::kRamp));
  EXPECT_NEAR(out2.layer("ramp_direction")(r, c), -M_PI / 2, 0.02);
}

TEST(Classifier, GentleSlopeBelowThresholdIsFloorSteepRampIsObstacle)
{
  FloorClassifier classifier(defaultParams());
  const Eigen::MatrixXf gentle = test::sampleHeightMap(
      classifier.params().grid,
      [](double x, double)
      {
        return x > 1.5 ? (x - 1.5) * std::tan(0.025) : 0.0;  // 1.4 deg: calibration error, not a ramp
      });
  EXPECT_GT(fractionOf(classifier.classifyElevation(gentle), FloorClass::kFloor, [](double, double) { return true; }),
            0.99);
  const Eigen::MatrixXf steep = test::sampleHeightMap(classifier.params().grid,
                                                      [](double x, double)
                                                      {
                                                        return x > 1.5 ? (x - 1.5) * std::tan(0.21)
                                                                       : 0.0;  // 12 deg: more than a wheelchair climbs
                                                      });
  const ClassifiedGrid& out = classifier.classifyElevation(steep);
  EXPECT_GT(fractionOf(out, FloorClass::kObstacle,
                       [](double x, double y) { return x > 1.9 && x < 3.3 && std::fabs(y) < 1.2; }),
            0.9);
  int r = 0, c = 0;
  ASSERT_TRUE(out.geometry.cellOf(2.5, 0.0, r, c));
  EXPECT_EQ(out.layer("hazard")(r, c), static_cast<float>(HazardCode::kSteepRamp));
}

// A box on level floor: [x0, x1] x [y0, y1], height h.
test::HeightField box(double x0, double x1, double y0, double y1, double h)
{
  return [=](double x, double y) { return (x >= x0 && x < x1 && y >= y0 && y < y1) ? h : 0.0; };
}

TEST(Classifier, BumpsAndObstaclesByHeight)
{
  FloorClassifier classifier(defaultParams());
  const GridGeometry& g = classifier.params().grid;
  auto in_box = [](double x0, double x1, double y0, double y1)
  { return [=](double x, double y) { return x >= x0 && x < x1 && y >= y0 && y < y1; }; };
  for (double h : { 0.015, 0.02, 0.025 })
  {
    const ClassifiedGrid& out =
        classifier.classifyElevation(test::sampleHeightMap(g, box(1.505, 1.705, 0.105, 0.305, h)));
    EXPECT_GT(fractionOf(out, FloorClass::kBump, in_box(1.505, 1.705, 0.105, 0.305)), 0.95) << h;
    EXPECT_EQ(out.class_counts[id(FloorClass::kObstacle)], 0) << h;
  }
  {
    // The 30 mm foot: never floor.
    const ClassifiedGrid& out =
        classifier.classifyElevation(test::sampleHeightMap(g, box(1.505, 1.805, 0.105, 0.205, 0.03)));
    EXPECT_EQ(fractionOf(out, FloorClass::kFloor, in_box(1.505, 1.805, 0.105, 0.205)), 0.0);
  }
  for (double h : { 0.05, 0.1, 0.4 })
  {
    const ClassifiedGrid& out =
        classifier.classifyElevation(test::sampleHeightMap(g, box(1.505, 1.905, -0.295, 0.105, h)));
    EXPECT_EQ(fractionOf(out, FloorClass::kObstacle, in_box(1.505, 1.905, -0.295, 0.105)), 1.0) << h;
    int r = 0, c = 0;
    ASSERT_TRUE(g.cellOf(1.7, -0.1, r, c));
    EXPECT_EQ(out.layer("hazard")(r, c), static_cast<float>(HazardCode::kRaisedRegion)) << h;  // the box top
  }
  {
    // A one-cell cord of 25 mm reads 50 mm of gradient, but it is a bump.
    const ClassifiedGrid& out =
        classifier.classifyElevation(test::sampleHeightMap(g, box(1.5, 1.52, -1.0, 1.0, 0.025)));
    EXPECT_GT(fractionOf(out, FloorClass::kBump, in_box(1.5, 1.52, -0.9, 0.9)), 0.99);
    EXPECT_EQ(out.class_counts[id(FloorClass::kObstacle)], 0);
    // And the floor beyond it is still floor, though the robot must cross the cord to get there.
    EXPECT_GT(fractionOf(out, FloorClass::kFloor, in_box(1.6, 3.4, -1.4, 1.4)), 0.99);
  }
}

TEST(Classifier, DoorSillOfFiveMillimetresStaysFloor)
{
  FloorClassifier classifier(defaultParams());
  for (double width : { 0.02, 0.05, 0.1 })
  {
    const ClassifiedGrid& out = classifier.classifyElevation(
        test::sampleHeightMap(classifier.params().grid, box(1.8, 1.8 + width, -1.5, 1.5, 0.005)));
    EXPECT_EQ(out.class_counts[id(FloorClass::kFloor)], out.geometry.rows() * out.geometry.cols()) << width;
  }
}

TEST(Classifier, TinyBumpBlobsAreNoise)
{
  ClassifierParams p = defaultParams();
  Eigen::MatrixXf map = Eigen::MatrixXf::Zero(p.grid.rows(), p.grid.cols());
  map(60, 70) = 0.015f;  // one spike: a 5-cell plus of bump gradient
  map(120, 30) = 0.015f;
  map(121, 30) = 0.015f;
  FloorClassifier classifier(p);
  // The spike's 4 neighbours read 15 mm too: a 5-cell blob. 3 cells (the default) keep it.
  p.thesis.min_bump_cells = 6;
  p.thesis.min_bump_area_m2 = 0.0;
  classifier.setParams(p);
  const ClassifiedGrid& out = classifier.classifyElevation(map);
  EXPECT_EQ(out.classes(60, 70), id(FloorClass::kFloor));
  EXPECT_EQ(out.classes(120, 30), id(FloorClass::kBump));  // a 2-cell object makes an 8-cell blob
  p.thesis.min_bump_cells = 0;
  classifier.setParams(p);
  EXPECT_EQ(classifier.classifyElevation(map).classes(60, 70), id(FloorClass::kBump));
}

TEST(Classifier, PitAndStairTreadsAreNotDrivable)
{
  FloorClassifier classifier(defaultParams());
  const GridGeometry& g = classifier.params().grid;
  // A pit 20 cm deep: its bottom is flat, so only the region judgement makes it an obstacle.
  const ClassifiedGrid& pit = classifier.classifyElevation(test::sampleHeightMap(g, box(1.5, 2.3, -0.4, 0.4, -0.2)));
  EXPECT_EQ(fractionOf(pit, FloorClass::kObstacle,
                       [](double x, double y) { return x > 1.5 && x < 2.3 && std::fabs(y) < 0.4; }),
            1.0);
  EXPECT_GT(fractionOf(pit, FloorClass::kFloor, [](double x, double) { return x < 1.4; }), 0.99);

  // Stairs up from x = 1.5: 17 cm rises, 28 cm treads. Risers and treads are obstacles.
  const test::HeightField stairs = [](double x, double)
  { return x < 1.5 ? 0.0 : 0.17 * (1 + std::floor((x - 1.5) / 0.28)); };
  const ClassifiedGrid& up = classifier.classifyElevation(test::sampleHeightMap(g, stairs));
  EXPECT_EQ(fractionOf(up, FloorClass::kObstacle, [](double x, double y) { return x > 1.5 && std::fabs(y) < 1.4; }),
            1.0);
  EXPECT_GT(fractionOf(up, FloorClass::kFloor, [](double x, double) { return x < 1.45; }), 0.99);
}

TEST(Classifier, DownRampStaysDrivable)
{
  FloorClassifier classifier(defaultParams());
  const ClassifiedGrid& out = classifier.classifyElevation(test::sampleHeightMap(
      classifier.params().grid,
      [](double x, double)
      {
        return x > 1.2 ? -(x - 1.2) * std::tan(0.0838) : 0.0;  // 1:12 down, ends 19 cm below the robot
      }));
  EXPECT_EQ(out.class_counts[id(FloorClass::kObstacle)], 0);
  EXPECT_GT(fractionOf(out, FloorClass::kRamp, [](double x, double y) { return x > 1.5 && std::fabs(y) < 1.4; }), 0.8);
}

TEST(Classifier, RaisedPlatformThroughARampIsReachable)
{
  // Ramp up 1:12 from x = 1.0 to 2.2 (10 cm), then a level platform: floor the robot can reach.
  FloorClassifier classifier(defaultParams());
  const ClassifiedGrid& out = classifier.classifyElevation(test::sampleHeightMap(
      classifier.params().grid, [](double x, double) { return x < 1.0 ? 0.0 : std::min(0.1, (x - 1.0) / 12.0); }));
  EXPECT_EQ(out.class_counts[id(FloorClass::kObstacle)], 0);
  EXPECT_GT(fractionOf(out, FloorClass::kFloor, [](double x, double) { return x > 2.6; }), 0.95);
  // The same platform behind a 10 cm step instead: an obstacle edge and a raised region.
  const ClassifiedGrid& step = classifier.classifyElevation(
      test::sampleHeightMap(classifier.params().grid, [](double x, double) { return x < 2.0 ? 0.0 : 0.1; }));
  EXPECT_EQ(fractionOf(step, FloorClass::kFloor, [](double x, double) { return x > 2.0; }), 0.0);
}

// ------------------------------------------------------------------------------------------------
// Rendered frames: the depth path, the cloud path, the ray-based stages.

TEST(ClassifierFrames, DepthAndCloudPathsAgree)
{
  test::ClassifierCamera camera;
  const test::HeightField scene = [](double x, double y)
  {
    if (x > 1.6 && x < 1.9 && y > -0.2 && y < 0.2)
      return 0.25;
    if (x > 2.2 && x < 2.4 && y > 0.3 && y < 0.5)
      return 0.02;
    return 0.0;
  };
  const DepthImage16 depth = test::renderDepth(camera, scene, 0.3);
  FloorClassifier by_depth(defaultParams()), by_cloud(defaultParams());
  const ClassifiedGrid& a = by_depth.classify(depth.view(), camera.intrinsics, camera.baseFromCamera());
  OrganizedCloud cloud;
  depthToCloud(depth.view(), camera.intrinsics, cloud);
  const ClassifiedGrid& b = by_cloud.classify(cloud, camera.baseFromCamera());
  int differences = 0;
  for (int i = 0; i < a.classes.size(); ++i)
    differences += a.classes.data()[i] != b.classes.data()[i] ? 1 : 0;
  EXPECT_LE(differences, a.classes.size() / 1000);
  EXPECT_EQ(classAt(a, 1.75, 0.0), FloorClass::kObstacle);
  EXPECT_EQ(classAt(a, 2.3, 0.4), FloorClass::kBump);
  EXPECT_EQ(classAt(a, 1.2, 0.0), FloorClass::kFloor);
  EXPECT_GT(a.times.total_ms, 0.0);
}

TEST(ClassifierFrames, FloorEndingAtADropIsAnObstacleEdgeButABoxShadowIsNot)
{
  test::ClassifierCamera camera;
  // The floor ends at x = 2.0 (stairs down, 1 m): rays beyond the edge see nothing for a while.
  const test::HeightField drop = [](double x, double) { return x < 2.0 ? 0.0 : -1.0; };
  FloorClassifier classifier(defaultParams());
  const ClassifiedGrid& out =
      classifier.classify(test::renderDepth(camera, drop, 0.01).view(), camera.intrinsics, camera.baseFromCamera());
  // Across the middle of the view, the first cells past the edge are drop-edge obstacles.
  int edge_cells = 0, rows_checked = 0;
  for (double y = -0.5; y <= 0.5; y += 0.02)
  {
    ++rows_checked;
    for (double x = 1.98; x < 2.1; x += 0.02)
    {
      int r = 0, c = 0;
      out.geometry.cellOf(x, y, r, c);
      if (out.classes(r, c) == id(FloorClass::kObstacle) &&
          out.layer("hazard")(r, c) == static_cast<float>(HazardCode::kDropEdge))
      {
        ++edge_cells;
        break;
      }
    }
  }
  EXPECT_EQ(edge_cells, rows_checked);
  EXPECT_GT(
      fractionOf(out, FloorClass::kFloor, [](double x, double y) { return x > 0.8 && x < 1.9 && std::fabs(y) < 0.5; }),
      0.99);

  // A 30 cm box casts a shadow on the floor behind it: unknown, not a drop.
  const ClassifiedGrid& boxed =
      classifier.classify(test::renderDepth(camera, box(1.5, 1.8, -0.2, 0.2, 0.3), 0.31).view(), camera.intrinsics,
                          camera.baseFromCamera());
  int drop_edges = 0;
  for (int i = 0; i < boxed.classes.size(); ++i)
    drop_edges += boxed.layers[layers::kHazard].data()[i] == static_cast<float>(HazardCode::kDropEdge) ? 1 : 0;
  EXPECT_EQ(drop_edges, 0);
  EXPECT_EQ(classAt(boxed, 2.0, 0.0), FloorClass::kUnknown);
}

// At 1 cm cells a 20 mm cable's shadow (~3.5 cm at 1.7 m) is more than the probe, and the cell right before it holds
// only the points the depth noise spills past the cable's back (lower than a cable cell): the cable still explains
// the gap. Behind the same cable a real drop is still an edge.
TEST(ClassifierFrames, ACableShadowAtFineCellsIsNoDropButADropBehindItIs)
{
  test::ClassifierCamera camera;
  const double radius = 0.010, axis_x = 1.70;
  auto cable = [=](double x)
  {
    const double dx = x - axis_x;
    return std::fabs(dx) < radius ? radius + std::sqrt(radius * radius - dx * dx) : 0.0;
  };
  auto drop_edges_between = [](const ClassifiedGrid& grid, double x0, double x1)
  {
    int edges = 0;
    for (double x = x0; x < x1; x += 0.01)
      for (double y = -0.5; y <= 0.5; y += 0.01)
      {
        int r = 0, c = 0;
        if (grid.geometry.cellOf(x, y, r, c) && grid.layer("hazard")(r, c) == static_cast<float>(HazardCode::kDropEdge))
          ++edges;
      }
    return edges;
  };
  FloorClassifier classifier(defaultParams(0.01));
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    const ClassifiedGrid& lying =
        classifier.classify(test::renderDepth(
                                camera, [&](double x, double) { return cable(x); }, 0.03, 1.6e-3, seed)
                                .view(),
                            camera.intrinsics, camera.baseFromCamera());
    EXPECT_EQ(drop_edges_between(lying, 1.6, 1.9), 0) << seed;
    const ClassifiedGrid& at_drop = classifier.classify(
        test::renderDepth(
            camera, [&](double x, double) { return x < axis_x + 0.04 ? cable(x) : -0.4; }, 0.03, 1.6e-3, seed)
            .view(),
        camera.intrinsics, camera.baseFromCamera());
    EXPECT_GE(drop_edges_between(at_drop, 1.6, 1.9), 80) << seed;  // the edge across the view's middle metre
  }
}

TEST(ClassifierFrames, NoisyFloorHasFewFalseObstaclesAndHighRecall)
{
  test::ClassifierCamera camera;
  const test::HeightField floor = [](double, double) { return 0.0; };
  const DepthImage16 depth = test::renderDepth(camera, floor, 0.01, 1.6e-3, 11);
  FloorClassifier classifier(defaultParams());
  const ClassifiedGrid& out = classifier.classify(depth.view(), camera.intrinsics, camera.baseFromCamera());
  int known = 0;
  for (int i = 0; i < out.classes.size(); ++i)
    known += out.classes.data()[i] != id(FloorClass::kUnknown) ? 1 : 0;
  EXPECT_LE(out.class_counts[id(FloorClass::kObstacle)], 0.005 * known);
  int cells = 0;
  const double recall = fractionOf(
      out, FloorClass::kFloor,
      [&](double x, double y)
      {
        int r = 0, c = 0;
        out.geometry.cellOf(x, y, r, c);
        return std::hypot(x, y) < 3.0 && out.layers[layers::kPointCount](r, c) > 0;
      },
      &cells);
  EXPECT_GT(recall, 0.95) << cells;
}

// The sensor profiles and the confidence test.
TEST(ClassifierNoise, ProfilesResolveToTheirDocumentedModels)
{
  ClassifierParams p;
  const DepthNoiseModel kinect = resolvePixelNoise(p.noise, 525.0);
  EXPECT_DOUBLE_EQ(kinect.a_m, 0.0);
  EXPECT_DOUBLE_EQ(kinect.b_per_m, 1.6e-3);
  EXPECT_DOUBLE_EQ(kinect.quantisation_per_m, 2.9e-3);
  p.noise.sensor_profile = kSensorRealSenseD4xx;
  EXPECT_NEAR(resolvePixelNoise(p.noise, 420.0).b_per_m, 3.8e-3, 0.1e-3);    // D435 at 848x480
  EXPECT_NEAR(resolvePixelNoise(p.noise, 920.0).b_per_m, 1.74e-3, 0.01e-3);  // D415 at 1280x720
  EXPECT_DOUBLE_EQ(resolvePixelNoise(p.noise, 920.0).a_m, 1e-3);
  p.noise.sensor_profile = kSensorTimeOfFlight;
  const DepthNoiseModel tof = resolvePixelNoise(p.noise, 365.0);
  for (double z = 0.5; z <= 4.5; z += 0.1)  // the envelope of 1.5 mm + 0.15 % of z
    EXPECT_GE(tof.sigmaM(z), 0.99 * (0.0015 + 0.0015 * z)) << z;
  // measured: the calibration's model when it measured one, else the custom fields (Kinect v1 by default).
  p.noise.sensor_profile = kSensorMeasured;
  EXPECT_DOUBLE_EQ(resolvePixelNoise(p.noise, 920.0).b_per_m, 1.6e-3);
  p.noise.measured_noise.measured = true;
  p.noise.measured_noise.a_m = 0.002;
  p.noise.measured_noise.b_per_m = 4e-3;
  EXPECT_DOUBLE_EQ(resolvePixelNoise(p.noise, 920.0).a_m, 0.002);
  EXPECT_DOUBLE_EQ(resolvePixelNoise(p.noise, 920.0).b_per_m, 4e-3);
  EXPECT_TRUE(p.validate().empty()) << p.validate();
  p.noise.measured_noise.b_per_m = -1.0;
  EXPECT_FALSE(p.validate().empty());
  int profile = -1;
  EXPECT_TRUE(parseSensorProfile("tof", profile));
  EXPECT_EQ(profile, kSensorTimeOfFlight);
  EXPECT_FALSE(parseSensorProfile("kinect", profile));
}

// The default is auto, and says so: the calibration's measured model wherever it carries one (with its patch; the
// custom texture holes), its b and q at least the Kinect v1's, else the kinect_v1 preset whatever the custom fields
// say; and why.
TEST(ClassifierNoise, AutoIsTheMeasuredModelWhenTheCalibrationCarriesOneElseKinectV1)
{
  ClassifierParams p;
  ASSERT_EQ(p.noise.sensor_profile, kSensorAuto);
  EXPECT_EQ(resolvedSensorProfile(p.noise), kSensorKinectV1);
  EXPECT_EQ(sensorProfileWhy(p.noise, "~plane"),
            "auto (the default): ~plane carries no measured model: the kinect_v1 preset");
  p.noise.sensor_profile = kSensorKinectV1;  // a preset set by name ignores the calibration's model
  EXPECT_EQ(sensorProfileWhy(p.noise, "~plane"), "kinect_v1: set by sensor_profile");
  p.noise.measured_noise.measured = true;
  p.noise.measured_noise.b_per_m = 9e-3;
  EXPECT_EQ(resolvedSensorProfile(p.noise), kSensorKinectV1);
  EXPECT_DOUBLE_EQ(resolvePixelNoise(p.noise, 920.0).b_per_m, DepthNoiseModel::kinectV1().b_per_m);
  p.noise.measured_noise = DepthNoiseModel();

  p.noise.sensor_profile = kSensorAuto;
  p.noise.custom.b_per_m = 9e-3;  // not the fallback: auto never reads the custom model's noise
  EXPECT_EQ(resolvedSensorProfile(p.noise), kSensorKinectV1);
  const DepthNoiseModel fallback = resolvePixelNoise(p.noise, 920.0);
  EXPECT_DOUBLE_EQ(fallback.b_per_m, DepthNoiseModel::kinectV1().b_per_m);
  EXPECT_DOUBLE_EQ(fallback.quantisation_per_m, DepthNoiseModel::kinectV1().quantisation_per_m);
  EXPECT_EQ(sensorProfileWhy(p.noise, "the calibration file"),
            "auto (the default): the calibration file carries no measured model: the kinect_v1 preset");

  p.noise.measured_noise.measured = true;
  p.noise.measured_noise.a_m = 0.0012;
  p.noise.measured_noise.b_per_m = 3.1e-3;
  p.noise.measured_noise.quantisation_per_m = 0.0;
  p.noise.measured_noise.correlation_px = 9.0;
  p.noise.custom.texture_hole_max_m = 0.6;
  EXPECT_EQ(resolvedSensorProfile(p.noise), kSensorMeasured);
  const DepthNoiseModel measured = resolvePixelNoise(p.noise, 920.0);
  EXPECT_DOUBLE_EQ(measured.a_m, 0.0012);
  EXPECT_DOUBLE_EQ(measured.b_per_m, 3.1e-3);
  EXPECT_DOUBLE_EQ(measured.quantisation_per_m, DepthNoiseModel::kinectV1().quantisation_per_m);  // at least
  EXPECT_DOUBLE_EQ(measured.correlation_px, 9.0);
  EXPECT_DOUBLE_EQ(measured.texture_hole_max_m, 0.6);
  p.noise.sensor_profile = kSensorMeasured;  // the measured model as it is
  const DepthNoiseModel explicit_measured = resolvePixelNoise(p.noise, 920.0);
  EXPECT_DOUBLE_EQ(explicit_measured.b_per_m, measured.b_per_m);
  EXPECT_DOUBLE_EQ(explicit_measured.quantisation_per_m, 0.0);
  EXPECT_DOUBLE_EQ(explicit_measured.correlation_px, measured.correlation_px);
  p.noise.sensor_profile = kSensorAuto;
  EXPECT_EQ(
      sensorProfileWhy(p.noise, "~plane"),
      "auto (the default): ~plane carries a measured model (a 1.20 mm, b 0.0031 /m); b and q at least kinect_v1's");
  // A camera measured less noisy than the Kinect v1 model: auto keeps the Kinect's b.
  p.noise.measured_noise.b_per_m = 1.0e-3;
  EXPECT_DOUBLE_EQ(resolvePixelNoise(p.noise, 920.0).b_per_m, DepthNoiseModel::kinectV1().b_per_m);
  EXPECT_DOUBLE_EQ(resolvePixelNoise(p.noise, 920.0).a_m, 0.0012);
  p.noise.measured_noise.b_per_m = 3.1e-3;
  EXPECT_TRUE(p.validate().empty()) << p.validate();
  // A preset set by name stays that preset, measured model or not.
  p.noise.sensor_profile = kSensorRealSenseD4xx;
  EXPECT_EQ(resolvedSensorProfile(p.noise), kSensorRealSenseD4xx);
  EXPECT_NEAR(resolvePixelNoise(p.noise, 920.0).b_per_m, 1.74e-3, 0.01e-3);
  EXPECT_EQ(sensorProfileWhy(p.noise, "~plane"), "realsense_d4xx: set by sensor_profile");
  p.noise.sensor_profile = kSensorMeasured;
  EXPECT_EQ(sensorProfileWhy(p.noise, "~plane"),
            "measured: set by sensor_profile; ~plane carries a measured model (a 1.20 mm, b 0.0031 /m)");
  // auto checks the model it would use, as measured does.
  p.noise.sensor_profile = kSensorAuto;
  p.noise.measured_noise.b_per_m = -1.0;
  EXPECT_NE(p.validate().find("measured noise model"), std::string::npos) << p.validate();
  int profile = -1;
  EXPECT_TRUE(parseSensorProfile("auto", profile));
  EXPECT_EQ(profile, kSensorAuto);
  EXPECT_TRUE(parseSensorProfile("5", profile));
  EXPECT_EQ(profile, kSensorAuto);
}

TEST(ClassifierNoise, TooNoisyCellsAreUnknownButAFarTallStepStaysObstacle)
{
  // A 10 cm step 3.0-3.5 m ahead seen by a QVGA camera (few points a cell) through depth noise of 3.5e-3 z^2
  // (twice the Kinect's) and classified with that model: far floor cells cannot tell level floor from a 3.5 cm
  // step, the step is far above that.
  test::ClassifierCamera camera;
  camera.intrinsics.fx = camera.intrinsics.fy = 262.5;
  camera.intrinsics.cx = 159.5;
  camera.intrinsics.cy = 119.5;
  camera.intrinsics.width = 320;
  camera.intrinsics.height = 240;
  const test::HeightField scene = [](double x, double y)
  { return x > 3.0 && x < 3.5 && std::fabs(y) < 0.4 ? 0.10 : 0.0; };
  ClassifierParams params = defaultParams();
  params.noise.sensor_profile = kSensorCustom;
  params.noise.custom.b_per_m = 3.5e-3;
  params.noise.custom.quantisation_per_m = 0.0;
  const DepthImage16 depth = test::renderDepth(camera, scene, 0.11, 3.5e-3, 5);
  FloorClassifier classifier(params);
  const ClassifiedGrid& out = classifier.classify(depth.view(), camera.intrinsics, camera.baseFromCamera());
  params.noise.unjudgeable_sigmas = 0.0;
  FloorClassifier plain(params);
  const ClassifiedGrid& without = plain.classify(depth.view(), camera.intrinsics, camera.baseFromCamera());
  const Eigen::MatrixXf& sigma = out.layer("height_sigma");
  const Eigen::MatrixXf& reason = out.layer("unknown_reason");
  const Eigen::MatrixXf& gradient = out.layer("gradient");
  const double k = ClassifierParams().noise.unjudgeable_sigmas;
  // The test means something: at the step the confidence limit lies between obstacle_gradient and the step.
  // (mean over the floor just before it, 2.9-3.0 m)
  int r = 0, c = 0;
  double sum = 0.0;
  int n = 0;
  for (double y = -0.35; y <= 0.35; y += 0.02)
    for (double x = 2.91; x < 3.0; x += 0.02)
      if (out.geometry.cellOf(x, y, r, c) && sigma(r, c) > 0.0f)
      {
        sum += k * sigma(r, c);
        ++n;
      }
  ASSERT_GT(n, 50);
  EXPECT_GT(sum / n, ClassifierParams().thesis.obstacle_gradient_m);
  EXPECT_LT(sum / n, 0.08);
  // Across the step's front: an obstacle in (nearly) every column, and every obstacle the classifier finds
  // without the confidence test whose gradient and local step (range of the cell and its 4 neighbours) stand k
  // sigmas out is still one.
  const Eigen::MatrixXf& h = out.layer("elevation_filled");
  auto local_step = [&](int row, int col)
  {
    float lo = h(row, col), hi = h(row, col);
    for (const auto& d : { std::make_pair(-1, 0), std::make_pair(1, 0), std::make_pair(0, -1), std::make_pair(0, 1) })
      if (std::isfinite(h(row + d.first, col + d.second)))
      {
        lo = std::min(lo, h(row + d.first, col + d.second));
        hi = std::max(hi, h(row + d.first, col + d.second));
      }
    return hi - lo;
  };
  int columns = 0, found = 0, edges = 0, kept = 0;
  for (double y = -0.35; y <= 0.35; y += 0.02)
  {
    ++columns;
    bool any = false;
    for (double x = 2.94; x < 3.12; x += 0.02)
    {
      ASSERT_TRUE(out.geometry.cellOf(x, y, r, c));
      any = any || out.classes(r, c) == id(FloorClass::kObstacle);
      if (without.classes(r, c) == id(FloorClass::kObstacle) && gradient(r, c) > k * sigma(r, c) &&
          local_step(r, c) > k * sigma(r, c))
      {
        ++edges;
        kept += out.classes(r, c) == id(FloorClass::kObstacle) ? 1 : 0;
      }
    }
    found += any ? 1 : 0;
  }
  EXPECT_GE(found, 0.9 * columns) << found << " of " << columns;
  EXPECT_GT(edges, columns);
  EXPECT_EQ(kept, edges);
  // The far floor beside it is unknown for its noise rather than wrong; the near floor is judged.
  int far = 0, far_unjudgeable = 0, far_obstacle = 0, far_obstacle_without = 0;
  for (int col = 0; col < out.geometry.cols(); ++col)
    for (int row = 0; row < out.geometry.rows(); ++row)
    {
      const Eigen::Vector2d p = out.geometry.cellCenter(row, col);
      if (p.x() < 2.9 || p.x() > 3.4 || std::fabs(p.y()) < 0.6 || std::fabs(p.y()) > 1.2 ||
          out.layer("point_count")(row, col) <= 0.0f)
        continue;
      ++far;
      far_unjudgeable += reason(row, col) == static_cast<float>(UnknownReason::kUnjudgeable) ? 1 : 0;
      far_obstacle += out.classes(row, col) == id(FloorClass::kObstacle) ? 1 : 0;
      far_obstacle_without += without.classes(row, col) == id(FloorClass::kObstacle) ? 1 : 0;
    }
  std::printf("[ figures  ] far floor: %d cells, %d unjudgeable, %d obstacle (%d without the test)\n", far,
              far_unjudgeable, far_obstacle, far_obstacle_without);
  ASSERT_GT(far, 100);
  EXPECT_GT(far_unjudgeable, 0.5 * far);
  EXPECT_EQ(far_obstacle, 0);
  EXPECT_GT(
      fractionOf(out, FloorClass::kFloor, [](double x, double y) { return x > 0.9 && x < 1.6 && std::fabs(y) < 0.4; }),
      0.95);
  // unknown_reason is 0 on every judged cell.
  for (int i = 0; i < out.classes.size(); ++i)
  {
    if (out.classes.data()[i] != id(FloorClass::kUnknown))
    {
      EXPECT_EQ(reason.data()[i], 0.0f);
    }
  }
}

}  // namespace
}  // namespace floor_features
