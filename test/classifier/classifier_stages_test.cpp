// The classifier's stages (include/floor_features/classifier/stages/) one by one on small hand-made grids: each
// with the layers its signature names, no FloorClassifier. The stages together are held cell for cell by
// classification_golden_test.
#include "floor_features/classifier/stages/bump_tests.h"
#include "floor_features/classifier/stages/cell_noise.h"
#include "floor_features/classifier/stages/confidence.h"
#include "floor_features/classifier/stages/drop_edges.h"
#include "floor_features/classifier/stages/frame.h"
#include "floor_features/classifier/stages/height_map.h"
#include "floor_features/classifier/stages/outputs.h"
#include "floor_features/classifier/stages/pixel_bumps.h"
#include "floor_features/classifier/stages/ramps.h"
#include "floor_features/classifier/stages/regions.h"
#include "floor_features/classifier/stages/shadows.h"
#include "floor_features/classifier/stages/short_range.h"
#include "floor_features/classifier/stages/speckle.h"
#include "floor_features/common/angles.h"
#include "floor_features/common/plane.h"
#include "support/classifier_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace floor_features
{
namespace classifier
{
namespace
{
/// A small grid of 2 cm cells: rows x cols, cell (0, 0) at the +x, +y corner.
ClassifierParams smallGrid(int rows, int cols)
{
  ClassifierParams params;
  params.grid.resolution_m = 0.02;
  params.grid.length_x_m = rows * 0.02;
  params.grid.length_y_m = cols * 0.02;
  params.grid.center_m = Eigen::Vector2d(0.5 + 0.5 * params.grid.length_x_m, 0.0);
  return params;
}

GridShape shapeOf(const ClassifierParams& params)
{
  return GridShape { params.grid.rows(), params.grid.cols() };
}

/// Everything floor but a square of `inner` from (r0, c0), `side` cells wide.
ClassMatrix floorWith(GridShape g, int r0, int c0, int side, std::uint8_t inner)
{
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  classes.block(r0, c0, side, side).setConstant(inner);
  return classes;
}

int countOf(const ClassMatrix& classes, std::uint8_t id)
{
  return static_cast<int>((classes.array() == id).count());
}

TEST(ClassifierFrame, NeighboursStopAtTheGridAndLocalStepReadsTheRange)
{
  const GridShape g { 3, 4 };
  const auto corner = g.neighbours4(0, 0, 0);
  EXPECT_EQ(corner[0], -1);  // no row above
  EXPECT_EQ(corner[1], 1);
  EXPECT_EQ(corner[2], -1);  // no column left
  EXPECT_EQ(corner[3], 3);
  const int centre = 1 + 1 * 3;
  EXPECT_TRUE(g.anyNeighbour4(centre, 1, 1, [](int j) { return j == 7; }));
  EXPECT_FALSE(g.anyNeighbour4(centre, 1, 1, [](int j) { return j == 8; }));  // a diagonal
  std::vector<float> h(12, 0.0f);
  h[centre] = 0.02f;
  h[centre + 3] = -0.01f;
  h[centre - 1] = std::numeric_limits<float>::quiet_NaN();  // no data: left out
  EXPECT_FLOAT_EQ(localStepAt(g, h.data(), 1, 1), 0.03f);
}

TEST(ClassifierFrame, NoiseSizesFollowTheParameters)
{
  ClassifierParams params;
  params.thesis.min_bump_cells = 3;
  params.thesis.min_bump_area_m2 = 0.0012;  // 3 cells of 2 cm, 12 of 1 cm
  EXPECT_EQ(minBumpCells(params.grid, params.thesis), 3);
  params.grid.resolution_m = 0.01;
  EXPECT_EQ(minBumpCells(params.grid, params.thesis), 12);
  params.thesis.smoothing_window_m = 0.60;
  EXPECT_EQ(smoothingHalfWindowCells(params.grid, params.thesis), 30);
  EXPECT_NEAR(smoothingWindowM(params.grid, params.thesis), 0.61,
              1e-12);  // 61 cells of 1 cm: odd, the cell at its centre
  params.ramps.ramp_slope_max_rad = std::atan(0.1);
  EXPECT_NEAR(smoothingKinkM(params.grid, params.thesis, params.ramps), 0.1 * 0.61 / 8.0, 1e-12);
}

TEST(ClassifierHeightMap, MeanHeightPointCountAndHighestCell)
{
  const ClassifierParams params = smallGrid(4, 5);
  const GridShape g = shapeOf(params);
  HeightMap map;
  map.allocate(g);
  Eigen::MatrixXf given = Eigen::MatrixXf::Constant(g.rows, g.cols, std::numeric_limits<float>::quiet_NaN());
  given(1, 2) = 0.03f;
  given(3, 0) = -0.01f;
  Eigen::MatrixXf elevation(g.rows, g.cols), points(g.rows, g.cols);
  map.fromElevation(given, elevation, points);
  EXPECT_FLOAT_EQ(elevation(1, 2), 0.03f);
  EXPECT_TRUE(std::isnan(elevation(0, 0)));
  EXPECT_EQ(points(1, 2), 1.0f);
  EXPECT_EQ(points(0, 0), 0.0f);
  EXPECT_NEAR(map.highestM(), 0.03, 1e-7);
  EXPECT_EQ(map.sums()[1 + 2 * g.rows].count, 1);

  // A depth image of level floor seen from 1 m straight down: every cell under the image has points at z = 0.
  DepthImage16 depth;
  depth.width = 64;
  depth.height = 48;
  depth.data.assign(static_cast<std::size_t>(depth.width * depth.height), 1000);   // 1 m
  const CameraIntrinsics k { 60.0, 60.0, 31.5, 23.5, depth.width, depth.height };  // fx, fy, cx, cy [px]
  // Optical z down, x toward -y, y toward -x: the camera 1 m above the grid's centre.
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
  base_from_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  base_from_camera.translation() = Eigen::Vector3d(params.grid.center_m.x(), 0.0, 1.0);
  ViewModel view;
  ASSERT_TRUE(
      map.fromDepth(params.grid, params.height_map, depth.view(), k, base_from_camera, elevation, points, view));
  EXPECT_EQ(view.valid_col_begin, 0);
  EXPECT_EQ(view.valid_col_end, depth.width);
  for (int i = 0; i < g.cells(); ++i)
  {
    EXPECT_GT(points.data()[i], 0.0f);
    EXPECT_NEAR(elevation.data()[i], 0.0f, 1e-5f);
  }
}

TEST(ClassifierCellNoise, WithoutAViewEveryCellKeepsTheBumpGradient)
{
  const ClassifierParams params = smallGrid(4, 4);
  const GridShape g = shapeOf(params);
  std::vector<CellSums> sums(static_cast<std::size_t>(g.cells()));
  CellNoise noise;
  noise.allocate(g, params.thesis);
  std::vector<std::uint8_t> spread(static_cast<std::size_t>(g.cells()), 1);
  predictCellNoise(g, params, nullptr, sums, Eigen::MatrixXf::Zero(g.rows, g.cols), noise, spread);
  EXPECT_TRUE((noise.bump_threshold_m.array() == static_cast<float>(params.thesis.bump_gradient_m)).all());
  EXPECT_TRUE((noise.sigma_m.array() == 0.0f).all());
  for (std::uint8_t s : spread)
    EXPECT_EQ(s, 0);
}

// Correlated noise (patches of c pixels): neighbouring cells d pixels apart share 1 - d / c of it, so the noise their
// differences see (gradient_sigma_m) is less than a cell's own, the more so far away, where cells are fewer pixels
// apart. Independent pixels (c 1): the same.
TEST(ClassifierCellNoise, CorrelatedNoiseLeavesLessInTheGradientThanInTheCell)
{
  ClassifierParams params;
  params.grid.resolution_m = 0.02;
  params.grid.length_x_m = 3.0;
  params.grid.length_y_m = 0.2;
  params.grid.center_m = Eigen::Vector2d(0.5 + 1.5, 0.0);  // 0.5 - 3.5 m ahead
  params.noise.sensor_profile = kSensorCustom;
  params.noise.custom.a_m = 0.0;
  params.noise.custom.b_per_m = 2e-3;
  const GridShape g = shapeOf(params);
  ViewModel view;
  view.base_from_camera = baseFromCamera(planeFromPose(1.0, 40.0 * kPi / 180.0, 0.0));
  view.intrinsics.fx = view.intrinsics.fy = 525.0;
  view.intrinsics.cx = 319.5;
  view.intrinsics.cy = 239.5;
  view.intrinsics.width = 640;
  view.intrinsics.height = 480;
  std::vector<CellSums> sums(static_cast<std::size_t>(g.cells()));
  for (CellSums& cell : sums)
    cell.count = 4;
  const Eigen::MatrixXf flat = Eigen::MatrixXf::Zero(g.rows, g.cols);
  std::vector<std::uint8_t> spread(static_cast<std::size_t>(g.cells()), 0);
  CellNoise independent, correlated;
  independent.allocate(g, params.thesis);
  correlated.allocate(g, params.thesis);
  predictCellNoise(g, params, &view, sums, flat, independent, spread);
  EXPECT_TRUE(independent.gradient_sigma_m.isApprox(independent.sigma_m));
  params.noise.custom.correlation_px = 16.0;
  predictCellNoise(g, params, &view, sums, flat, correlated, spread);
  const int c = g.cols / 2, near = g.rows - 1, far = 0;  // row 0 is the far end (+x)
  for (int r : { near, far })
  {
    EXPECT_GT(correlated.gradient_sigma_m(r, c), 0.0f);
    EXPECT_LT(correlated.gradient_sigma_m(r, c), 0.8f * correlated.sigma_m(r, c)) << r;
  }
  EXPECT_LT(correlated.gradient_sigma_m(far, c) / correlated.sigma_m(far, c),
            correlated.gradient_sigma_m(near, c) / correlated.sigma_m(near, c));
}

/// classifyShortRange on heights `h` (their gradient computed here) with per-cell bump thresholds and spread flags.
ClassMatrix shortRangeClasses(const ClassifierParams& params, const Eigen::MatrixXf& h,
                              const Eigen::MatrixXf& threshold, const std::vector<std::uint8_t>& spread,
                              Eigen::MatrixXf* hazard_out = nullptr)
{
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf gradient(g.rows, g.cols);
  classification::shortRangeGradient(h, gradient);
  ClassMatrix classes(g.rows, g.cols);
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Constant(g.rows, g.cols, 7.0f);
  classifyShortRange(g, params.grid, params.thesis, params.ramps, params.regions, h, gradient, threshold, spread,
                     classes, hazard);
  if (hazard_out)
    *hazard_out = hazard;
  return classes;
}

/// The same with every cell's bump threshold bump_gradient_m and no cell spread.
ClassMatrix shortRangeClasses(const ClassifierParams& params, const Eigen::MatrixXf& h)
{
  const GridShape g = shapeOf(params);
  return shortRangeClasses(params, h, Eigen::MatrixXf::Constant(g.rows, g.cols, params.thesis.bump_gradient_m),
                           std::vector<std::uint8_t>(static_cast<std::size_t>(g.cells()), 0));
}

TEST(ClassifierShortRange, StepTopIsObstacleItsFootFloorSmallStepBumpNoDataUnknown)
{
  const ClassifierParams params = smallGrid(12, 12);
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h.block(0, 8, 12, 4).setConstant(0.10f);  // a 10 cm step up: its top is the obstacle edge
  h.block(4, 2, 2, 2).setConstant(0.015f);  // a 15 mm box: bump
  h(10, 1) = std::numeric_limits<float>::quiet_NaN();
  const Eigen::MatrixXf threshold = Eigen::MatrixXf::Constant(g.rows, g.cols, params.thesis.bump_gradient_m);
  const std::vector<std::uint8_t> spread(static_cast<std::size_t>(g.cells()), 0);
  Eigen::MatrixXf hazard;
  ClassMatrix classes = shortRangeClasses(params, h, threshold, spread, &hazard);
  EXPECT_EQ(classes(6, 7), kFloorId);  // the step's foot: level floor, the gradient only its neighbour's
  EXPECT_EQ(classes(6, 8), kObstacleId);
  EXPECT_EQ(classes(4, 2), kBumpId);
  EXPECT_EQ(classes(9, 5), kFloorId);
  EXPECT_EQ(classes(10, 1), kUnknownId);
  EXPECT_TRUE((hazard.array() == 0.0f).all());  // reset; no thin object here

  // The foot stays an obstacle where it may hold a sliver of the step: its points spread, it stands over a
  // neighbour by its bump threshold, or a neighbour is unseen.
  std::vector<std::uint8_t> spread_at_foot = spread;
  spread_at_foot[6 + 7 * g.rows] = 1;
  classes = shortRangeClasses(params, h, threshold, spread_at_foot);
  EXPECT_EQ(classes(6, 7), kObstacleId);
  EXPECT_EQ(classes(5, 7), kFloorId);
  Eigen::MatrixXf sliver = h;
  sliver(6, 7) = 0.012f;
  EXPECT_EQ(shortRangeClasses(params, sliver, threshold, spread)(6, 7), kObstacleId);
  Eigen::MatrixXf unseen = h;
  unseen(5, 7) = std::numeric_limits<float>::quiet_NaN();
  classes = shortRangeClasses(params, unseen, threshold, spread);
  EXPECT_EQ(classes(6, 7), kObstacleId);
  EXPECT_EQ(classes(7, 7), kFloorId);
  // A foot whose gradient without the step is a bump's (a 15 mm rise on its other side) stays an obstacle.
  Eigen::MatrixXf rise = h;
  rise(6, 6) = 0.015f;
  EXPECT_EQ(shortRangeClasses(params, rise, threshold, spread)(6, 7), kObstacleId);
  // No threshold (NaN): no foot.
  Eigen::MatrixXf no_threshold = threshold;
  no_threshold(6, 7) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(shortRangeClasses(params, h, no_threshold, spread)(6, 7), kObstacleId);
}

TEST(ClassifierShortRange, ANoisyCellAtTheTopOfADropBelowAWallStaysAnObstacle)
{
  // Far, noisy cells: a bump threshold of 6 cm, above obstacle_gradient_m. The cell at the top of a 45 mm drop with a
  // wall beside it has a neighbour 10 cm higher and one level: its lower neighbour must still keep it an obstacle.
  const ClassifierParams params = smallGrid(12, 12);
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h.block(0, 8, 12, 4).setConstant(0.10f);   // the wall
  h.block(7, 0, 5, 8).setConstant(-0.045f);  // the drop, below row 6
  const Eigen::MatrixXf threshold = Eigen::MatrixXf::Constant(g.rows, g.cols, 0.06f);
  const std::vector<std::uint8_t> spread(static_cast<std::size_t>(g.cells()), 0);
  const ClassMatrix classes = shortRangeClasses(params, h, threshold, spread);
  EXPECT_EQ(classes(6, 7), kObstacleId);  // the drop's top, beside the wall
  EXPECT_EQ(classes(3, 7), kFloorId);     // the wall's foot, away from the drop
}

// The cells a wall's base crosses hold floor and wall points: their mean rises by less than the wall. The foot before
// such a cell is floor, both where that cell stands just under obstacle_gradient_m above it (a lower neighbour's noise
// lifts the foot's local step past it) and where it is beside the foot, under a riser.
TEST(ClassifierShortRange, AFootBesideACellTheWallsBaseCrossesIsFloor)
{
  const ClassifierParams params = smallGrid(12, 12);
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h.col(5).setConstant(-0.002f);            // the floor 2 mm lower: the foot's local step 36 mm
  h.col(7).setConstant(0.034f);             // the cells the wall's base crosses, 34 mm up
  h.block(0, 8, 12, 4).setConstant(0.10f);  // the wall
  ClassMatrix classes = shortRangeClasses(params, h);
  for (int r = 1; r < 11; ++r)
  {
    EXPECT_EQ(classes(r, 6), kFloorId) << r;     // the foot
    EXPECT_EQ(classes(r, 7), kObstacleId) << r;  // the base: its foot is 34 mm below
    EXPECT_EQ(classes(r, 8), kObstacleId) << r;
  }
  // A riser along row 3; the cell beside the foot under it holds the riser's lowest part (20 mm up).
  Eigen::MatrixXf riser = Eigen::MatrixXf::Zero(g.rows, g.cols);
  riser.topRows(4).setConstant(0.10f);
  riser(4, 5) = 0.020f;
  classes = shortRangeClasses(params, riser);
  EXPECT_EQ(classes(4, 6), kFloorId);
  EXPECT_EQ(classes(4, 4), kFloorId);
  EXPECT_EQ(classes(4, 5), kObstacleId);
  EXPECT_EQ(classes(3, 5), kObstacleId);
}

// A stereo camera rounds a wall's base into a slope: partway up it a cell rises by less than the wall above the one
// before, and the next one up is an obstacle cell. It is no foot (it stands 12 mm off the robot's floor): an obstacle.
TEST(ClassifierShortRange, PartwayUpAWallsRoundedBaseIsNoFoot)
{
  const ClassifierParams params = smallGrid(12, 12);
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h.col(5).setConstant(0.004f);
  h.col(6).setConstant(0.012f);  // 8 mm over the cell before it, 28 mm under the one after
  h.col(7).setConstant(0.040f);
  h.block(0, 8, 12, 4).setConstant(0.10f);
  const ClassMatrix classes = shortRangeClasses(params, h);
  for (int r = 1; r < 11; ++r)
  {
    EXPECT_EQ(classes(r, 6), kObstacleId) << r;
    EXPECT_EQ(classes(r, 7), kObstacleId) << r;
  }
}

/// Level floor of cell noise `sigma_m` with one sparse cell of noise `sparse_sigma_m` at `height_m`, through the
/// gradient, the small-blob suppression and (`dismiss`) dismissOneCellNoise: the classes.
ClassMatrix oneCellThroughShortRange(const ClassifierParams& params, float height_m, float sigma_m,
                                     float sparse_sigma_m, bool dismiss = true)
{
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h(6, 6) = height_m;
  Eigen::MatrixXf sigma = Eigen::MatrixXf::Constant(g.rows, g.cols, sigma_m);
  sigma(6, 6) = sparse_sigma_m;
  const Eigen::MatrixXf threshold = (static_cast<float>(params.bumps.bump_noise_sigmas) * sigma)
                                        .cwiseMax(static_cast<float>(params.thesis.bump_gradient_m));
  Eigen::MatrixXf gradient(g.rows, g.cols);
  classification::shortRangeGradient(h, gradient);
  const std::vector<std::uint8_t> spread(static_cast<std::size_t>(g.cells()), 0);
  ClassMatrix classes(g.rows, g.cols);
  Eigen::MatrixXf hazard(g.rows, g.cols);
  Scratch scratch;
  scratch.allocate(g);
  classifyShortRange(g, params.grid, params.thesis, params.ramps, params.regions, h, gradient, threshold, spread,
                     classes, hazard);
  suppressSmallBumps(g, params.grid, params.thesis, classes, scratch);
  if (dismiss)
    dismissOneCellNoise(g, params.grid, params.ramps, h, threshold, sigma, spread, hazard, classes, scratch);
  return classes;
}

// The time of flight's far floor: a sparse cell a few of its sigmas low lifts the gradient of its
// neighbours above their bump threshold too, a blob of 5 the small-blob suppression keeps. Its own noise explains
// it; a cell standing out far beyond its noise (a pebble) stays a bump, and so does the same dip without a noise
// model.
TEST(ClassifierShortRange, ABlobOneNoisyCellMakesIsFloorAnObjectIsNot)
{
  const ClassifierParams params = smallGrid(12, 12);
  const float sigma = 0.0013f, sparse = 0.003f;  // neighbours' bump threshold 10 mm, the sparse cell's 24 mm
  // -11 mm: 3.6 sigmas of the cell against its neighbours' mean.
  EXPECT_EQ(countOf(oneCellThroughShortRange(params, -0.011f, sigma, sparse, false), kBumpId), 5);  // the premise
  EXPECT_EQ(countOf(oneCellThroughShortRange(params, -0.011f, sigma, sparse), kBumpId), 0);
  const ClassMatrix pebble = oneCellThroughShortRange(params, 0.020f, sigma, sparse);  // 6.5 sigmas
  EXPECT_EQ(pebble(6, 6), kBumpId);
  EXPECT_EQ(countOf(pebble, kBumpId), 5);
  EXPECT_EQ(countOf(oneCellThroughShortRange(params, -0.011f, 0.0f, 0.0f), kBumpId), 5);  // no noise model
}

TEST(ClassifierRamps, WideSlopeIsRampAThinLineIsNot)
{
  ClassifierParams params = smallGrid(30, 30);
  const GridShape g = shapeOf(params);
  Scratch scratch;
  scratch.allocate(g);
  Eigen::MatrixXf slope = Eigen::MatrixXf::Zero(g.rows, g.cols);
  slope.block(0, 15, 30, 15).setConstant(0.08f);  // 4.6 deg over half the grid
  slope.block(0, 5, 30, 1).setConstant(0.08f);    // one column: an artefact of the mean filter
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  classifyRamps(g, params.grid, params.ramps, slope, classes, scratch);
  EXPECT_EQ(classes(15, 25), kRampId);
  EXPECT_EQ(classes(15, 5), kFloorId);
  EXPECT_EQ(classes(15, 2), kFloorId);

  // Too steep over the whole ramp: obstacle, kSteepRamp.
  slope.block(0, 15, 30, 15).setConstant(0.30f);
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
  markSteepRamps(g, params.grid, params.thesis, params.ramps, slope, classes, hazard, scratch);
  EXPECT_EQ(classes(15, 25), kObstacleId);
  EXPECT_EQ(hazard(15, 25), static_cast<float>(HazardCode::kSteepRamp));
  EXPECT_EQ(rampOpeningRadius(params.grid, params.ramps), 2);  // 10 cm of 2 cm cells
}

// Step 5 on a box's edge that a hole-filling depth camera smeared into a 33 deg face over 20 cells, beside level floor:
// the face's cells are floor (their predicted noise raised the bump threshold above their gradient), the box top an
// obstacle. Left in the floor-only mean, the face tilts the level floor up to half a window beside it into a steep
// ramp joined to it; out of it (keepSteepCellsOutOfMean), that floor stays floor and the face is the steep ramp. A
// ramp too steep but smooth (12 deg: its gradient below bump_gradient_m) stays in the mean.
TEST(ClassifierRamps, ASmearedFaceLeavesTheMeanAndTiltsNoFloorBesideIt)
{
  ClassifierParams params = smallGrid(40, 60);
  const GridShape g = shapeOf(params);
  const int half_window = smoothingHalfWindowCells(params.grid, params.thesis);
  const float rise_per_cell = static_cast<float>(0.02 * std::tan(33.0 * M_PI / 180.0));
  Eigen::MatrixXf height = Eigen::MatrixXf::Zero(g.rows, g.cols);
  ClassMatrix initial = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  for (int c = 0; c < 30; ++c)
  {
    height.col(c).setConstant(static_cast<float>(30 - std::max(c, 10)) * rise_per_cell);
    if (c < 10)
      initial.col(c).setConstant(kObstacleId);  // the box's top
  }
  Eigen::MatrixXf gradient, smooth, slope;
  classification::shortRangeGradient(height, gradient);
  ASSERT_GT(gradient(20, 20), params.thesis.bump_gradient_m);
  auto step5 = [&](bool keep_steep_out)
  {
    ClassMatrix classes = initial;
    Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
    Scratch scratch;
    scratch.allocate(g);
    classification::SmoothingScratch smoothing;
    auto slopes = [&]
    {
      classification::floorOnlyMean(height, classes, half_window, params.thesis.smoothing_cuts_at_bumps, smooth,
                                    smoothing);
      classification::longRangeSlope(smooth, params.grid.resolution_m, slope, nullptr);
    };
    slopes();
    if (keep_steep_out && keepSteepCellsOutOfMean(g, params.grid, params.thesis, params.ramps, gradient, slope, classes,
                                                  hazard, scratch) > 0)
      slopes();
    classifyRamps(g, params.grid, params.ramps, slope, classes, scratch);
    markSteepRamps(g, params.grid, params.thesis, params.ramps, slope, classes, hazard, scratch);
    return std::make_pair(classes, hazard);
  };
  // The face left in the mean: the level floor 2-8 cells beside its foot (column 30) condemned with it.
  const auto [left_in, left_in_hazard] = step5(false);
  for (int c = 32; c <= 38; ++c)
  {
    EXPECT_EQ(left_in(20, c), kObstacleId) << c;
    EXPECT_EQ(left_in_hazard(20, c), static_cast<float>(HazardCode::kSteepRamp)) << c;
  }
  // Out of it: that floor is floor, the face a steep ramp, its upper half and its foot (what the regions then judge in
  // between is cut off from the level floor).
  const auto [kept_out, kept_out_hazard] = step5(true);
  for (int c = 32; c < g.cols; ++c)
    EXPECT_EQ(kept_out(20, c), kFloorId) << c;
  for (int c = 10; c < 30; ++c)
    if (c <= 20 || c >= 26)
    {
      EXPECT_EQ(kept_out(20, c), kObstacleId) << c;
      EXPECT_EQ(kept_out_hazard(20, c), static_cast<float>(HazardCode::kSteepRamp)) << c;
    }

  // A smooth 13 deg ramp, 1.4 m long: too steep, but its gradient is a ramp's, so it stays in the mean.
  const ClassifierParams ramp_params = smallGrid(40, 100);
  const GridShape ramp_g = shapeOf(ramp_params);
  const float ramp_rise = static_cast<float>(0.02 * std::tan(13.0 * M_PI / 180.0));
  Eigen::MatrixXf ramp(ramp_g.rows, ramp_g.cols);
  for (int c = 0; c < ramp_g.cols; ++c)
    ramp.col(c).setConstant(static_cast<float>(std::max(0, 70 - c)) * ramp_rise);
  initial.setConstant(ramp_g.rows, ramp_g.cols, kFloorId);
  classification::shortRangeGradient(ramp, gradient);
  ClassMatrix classes = initial;
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(ramp_g.rows, ramp_g.cols);
  Scratch scratch;
  scratch.allocate(ramp_g);
  classification::SmoothingScratch smoothing;
  classification::floorOnlyMean(ramp, classes, half_window, ramp_params.thesis.smoothing_cuts_at_bumps, smooth,
                                smoothing);
  classification::longRangeSlope(smooth, ramp_params.grid.resolution_m, slope, nullptr);
  ASSERT_GT(slope(20, 35), ramp_params.ramps.ramp_slope_max_rad);
  EXPECT_EQ(keepSteepCellsOutOfMean(ramp_g, ramp_params.grid, ramp_params.thesis, ramp_params.ramps, gradient, slope,
                                    classes, hazard, scratch),
            0);
  EXPECT_EQ(classes, initial);
}

// Cross slopes: a plane rising across x (toward +y, i.e. toward lower column indices) beyond max_cross_slope is an
// obstacle (kCrossSlope), below it stays; the same slope along x is no cross slope. Against gravity the tilt turns the
// normals first: the robot rolled 4 deg left side up on a plane level in its own frame stands on a 4 deg cross slope.
TEST(ClassifierRamps, CrossSlopeBeyondTheLimitIsAnObstacle)
{
  ClassifierParams params = smallGrid(30, 30);
  const GridShape g = shapeOf(params);
  Scratch scratch;
  scratch.allocate(g);
  const float res = static_cast<float>(params.grid.resolution_m);
  auto plane = [&](double across_deg, double along_deg)
  {
    Eigen::MatrixXf smooth(g.rows, g.cols);
    for (int c = 0; c < g.cols; ++c)
      for (int r = 0; r < g.rows; ++r)  // +x at row 0, +y at column 0
        smooth(r, c) = static_cast<float>(std::tan(across_deg * kPi / 180.0) * (g.cols - c) * res +
                                          std::tan(along_deg * kPi / 180.0) * (g.rows - r) * res);
    return smooth;
  };
  auto classifyPlane =
      [&](const Eigen::MatrixXf& smooth, const Eigen::Matrix3f* level, ClassMatrix& classes, Eigen::MatrixXf& hazard)
  {
    Eigen::MatrixXf slope, cross, uphill, chosen;
    if (level)
      classification::levelSlopes(smooth, smooth, params.grid.resolution_m, *level, slope, cross, uphill, chosen);
    else
      classification::longRangeSlope(smooth, params.grid.resolution_m, slope, nullptr);
    classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
    hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
    classifyRamps(g, params.grid, params.ramps, slope, classes, scratch);
    markCrossSlopes(g, params.grid, params.thesis, params.ramps, smooth, slope, level ? &cross : nullptr, classes,
                    hazard, scratch);
  };
  ClassMatrix classes;
  Eigen::MatrixXf hazard;
  classifyPlane(plane(7.0, 0.0), nullptr, classes, hazard);
  EXPECT_TRUE((classes.array() == kObstacleId).all());
  EXPECT_TRUE((hazard.array() == static_cast<float>(HazardCode::kCrossSlope)).all());
  classifyPlane(plane(4.0, 0.0), nullptr, classes, hazard);
  EXPECT_TRUE((classes.array() == kRampId).all());
  EXPECT_TRUE((hazard.array() == 0.0f).all());
  classifyPlane(plane(0.0, 7.0), nullptr, classes, hazard);  // along the heading: a ramp
  EXPECT_TRUE((classes.array() == kRampId).all());
  // Against gravity: level in the grid, the robot rolled 7 deg (left side up): "up" leans toward +y in base, the
  // ground under it rises toward +y in the level frame: 7 deg across.
  const Eigen::Matrix3f rolled =
      Eigen::AngleAxisf(static_cast<float>(7.0 * kPi / 180.0), Eigen::Vector3f::UnitX()).matrix();
  classifyPlane(plane(0.0, 0.0), &rolled, classes, hazard);
  EXPECT_TRUE((hazard.array() == static_cast<float>(HazardCode::kCrossSlope)).all());
  // The same tilt on a plane that falls 7 deg toward +y in the grid: level against gravity, floor.
  classifyPlane(plane(-7.0, 0.0), &rolled, classes, hazard);
  EXPECT_TRUE((classes.array() == kFloorId).all());
  ClassifierParams loose = params;
  loose.ramps.max_cross_slope_rad = 0.0;
  EXPECT_NE(loose.validate().find("max_cross_slope_rad"), std::string::npos);
}

// Across cells many more than the opening's square holds, but in a band narrower than it: edge artefacts, nothing
// changes; a band as wide as the square is a cross slope.
TEST(ClassifierRamps, CrossSlopeBandsNarrowerThanTheOpeningAreLeft)
{
  ClassifierParams params = smallGrid(30, 30);
  const GridShape g = shapeOf(params);
  ASSERT_EQ(rampOpeningRadius(params.grid, params.ramps), 2);
  Scratch scratch;
  scratch.allocate(g);
  const float steep = static_cast<float>(2.0 * params.ramps.max_cross_slope_rad);
  for (const int width : { 4, 5 })
  {
    Eigen::MatrixXf slope = Eigen::MatrixXf::Zero(g.rows, g.cols);
    slope.middleCols(10, width).setConstant(steep);
    const Eigen::MatrixXf cross = slope, smooth = Eigen::MatrixXf::Zero(g.rows, g.cols);
    ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
    Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
    markCrossSlopes(g, params.grid, params.thesis, params.ramps, smooth, slope, &cross, classes, hazard, scratch);
    const bool condemned = width == 5;
    for (int c = 0; c < g.cols; ++c)
      for (int r = 0; r < g.rows; ++r)
      {
        const bool in_band = c >= 10 && c < 10 + width;
        EXPECT_EQ(classes(r, c), condemned && in_band ? kObstacleId : kFloorId) << width << " " << r << " " << c;
        EXPECT_EQ(hazard(r, c), condemned && in_band ? static_cast<float>(HazardCode::kCrossSlope) : 0.0f);
      }
  }
}

TEST(ClassifierRamps, OpeningDropsWhatIsNarrowerThanItsSquare)
{
  const GridShape g { 10, 10 };
  classification::BoxSumsOf<int> counts;
  counts.allocate(g.rows, g.cols);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(g.cells()), 0);
  for (int c = 0; c < 10; ++c)
  {
    mask[2 + c * 10] = 1;  // a one-cell line along row 2
    for (int r = 5; r < 10; ++r)
      mask[r + c * 10] = 1;  // a 5-row band at the border
  }
  openMask(g, 1, mask, counts);
  for (int c = 0; c < 10; ++c)
  {
    EXPECT_EQ(mask[2 + c * 10], 0) << c;
    EXPECT_EQ(mask[7 + c * 10], 1) << c;
  }
}

TEST(ClassifierBumpTests, SmallBlobsAreNoiseAndMarginsGrow)
{
  ClassifierParams params = smallGrid(12, 12);
  const GridShape g = shapeOf(params);
  Scratch scratch;
  scratch.allocate(g);
  ClassMatrix classes = floorWith(g, 2, 2, 1, kBumpId);  // one cell: noise
  classes.block(6, 6, 3, 3).setConstant(kBumpId);        // nine cells: an object
  suppressSmallBumps(g, params.grid, params.thesis, classes, scratch);
  EXPECT_EQ(classes(2, 2), kFloorId);
  EXPECT_EQ(countOf(classes, kBumpId), 9);

  params.bumps.bump_margin_m = 0.02;  // one cell
  dilateBumps(g, params.grid, params.bumps, classes, scratch);
  EXPECT_EQ(countOf(classes, kBumpId), 9 + 4 * 3);  // the 4-neighbours of the 3 x 3 square
  EXPECT_EQ(classes(5, 7), kBumpId);
  EXPECT_EQ(classes(5, 5), kFloorId);
}

TEST(ClassifierBumpTests, ResidualsAboveTheMeanAreBumpsOrObstacles)
{
  const ClassifierParams params = smallGrid(6, 6);
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h(1, 1) = 0.015f;  // above the bump's minimum
  h(3, 3) = 0.05f;   // above bump_max_height_m: raised
  h(4, 4) = 0.003f;  // a sill's worth: floor
  const Eigen::MatrixXf smooth = Eigen::MatrixXf::Zero(g.rows, g.cols);
  const Eigen::MatrixXf slope = Eigen::MatrixXf::Zero(g.rows, g.cols);
  const Eigen::MatrixXf sigma = Eigen::MatrixXf::Zero(g.rows, g.cols);
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
  markResiduals(g, params, h, smooth, slope, sigma, classes, hazard);
  EXPECT_EQ(classes(1, 1), kBumpId);
  EXPECT_EQ(classes(3, 3), kObstacleId);
  EXPECT_EQ(hazard(3, 3), static_cast<float>(HazardCode::kRaisedRegion));
  EXPECT_EQ(classes(4, 4), kFloorId);

  // Without noise no threshold was raised, so the block-step test has nothing to look at.
  CellNoise noise;
  noise.allocate(g, params.thesis);
  Scratch scratch;
  scratch.allocate(g);
  const ClassMatrix before = classes;
  markBlockSteps(g, params, h, smooth, noise, classes, scratch);
  EXPECT_TRUE(classes == before);
}

/// A frame for the pixel stage: kPixelsPerCell pixels in every cell of the grid, all on the floor (height 0) at
/// 2 m depth from a camera 1 m up (Kinect v1: a pixel's height sigma ~3.6 mm there), as a one-row float image.
struct PixelFrame
{
  static constexpr int kPixelsPerCell = 40;
  std::vector<int> cells;
  std::vector<float> heights;
  std::vector<float> depth_m;
  DepthImageView depth;
  Eigen::MatrixXf floor_m, slope_rad, point_count;
  explicit PixelFrame(GridShape g)
  {
    const int n = g.cells() * kPixelsPerCell;
    for (int k = 0; k < n; ++k)
      cells.push_back(k / kPixelsPerCell);
    heights.assign(static_cast<std::size_t>(n), 0.0f);
    depth_m.assign(static_cast<std::size_t>(n), 2.0f);
    depth.data = reinterpret_cast<const std::uint8_t*>(depth_m.data());
    depth.width = n;
    depth.height = 1;
    depth.step_bytes = static_cast<std::size_t>(n) * sizeof(float);
    depth.encoding = DepthEncoding::kFloat32;
    floor_m = Eigen::MatrixXf::Zero(g.rows, g.cols);
    slope_rad = Eigen::MatrixXf::Zero(g.rows, g.cols);
    point_count = Eigen::MatrixXf::Constant(g.rows, g.cols, kPixelsPerCell);
  }
  /// `count` pixels of cell (r, c) raised to `height_m`.
  void raise(GridShape g, int r, int c, int count, float height_m)
  {
    for (int k = 0; k < count; ++k)
      heights[static_cast<std::size_t>((r + c * g.rows) * kPixelsPerCell + k)] = height_m;
  }
  /// The cells' mean heights, as the height map gives them.
  Eigen::MatrixXf cellMeans(GridShape g) const
  {
    Eigen::MatrixXf means = Eigen::MatrixXf::Zero(g.rows, g.cols);
    for (std::size_t k = 0; k < heights.size(); ++k)
      means.data()[cells[k]] += heights[k] / kPixelsPerCell;
    return means;
  }
  FramePixels pixels() const
  {
    FramePixels p;
    p.cells = cells.data();
    p.heights = heights.data();
    p.count = static_cast<int>(cells.size());
    p.depth = &depth;
    p.base_from_camera.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
    return p;
  }
};

ClassMatrix markPixelBumps(GridShape g, const ClassifierParams& params, const PixelFrame& frame, ClassMatrix classes)
{
  PixelBumpCounts counts;
  counts.allocate(g);
  countRaisedPixels(g, params, frame.pixels(), frame.cellMeans(g), frame.floor_m, frame.slope_rad, frame.point_count,
                    classes, counts);
  markRaisedPixelCells(g, params.bumps, counts, classes);
  return classes;
}

TEST(ClassifierPixelBumps, AThinLineOfRaisedPixelsIsABumpWhereverItLies)
{
  const ClassifierParams params = smallGrid(20, 20);
  const GridShape g = shapeOf(params);
  PixelFrame frame(g);
  // A cord across nine cells, 6 of their 40 pixels each 12 mm up (the cell means move by 1.8 mm only); an obstacle
  // beside it with raised pixels too; one raised pixel alone; a cell whose pixels stand 7 mm up (below
  // pixel_bump_min_height_m).
  for (int c = 3; c < 12; ++c)
    frame.raise(g, 10, c, 6, 0.012f);
  frame.raise(g, 11, 7, 40, 0.03f);
  frame.raise(g, 3, 3, 1, 0.03f);
  frame.raise(g, 15, 15, 40, 0.007f);
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  classes(11, 7) = kObstacleId;
  const ClassMatrix marked = markPixelBumps(g, params, frame, classes);
  for (int c = 4; c < 11; ++c)  // the ends' windows reach past the cord: the margins (dilateBumps) add them
    EXPECT_EQ(marked(10, c), kBumpId) << c;
  EXPECT_EQ(marked(11, 7), kObstacleId);  // never an obstacle made or unmade
  EXPECT_EQ(marked(3, 3), kFloorId);
  EXPECT_EQ(marked(15, 15), kFloorId);
  EXPECT_LE(countOf(marked, kBumpId), 9);
  EXPECT_EQ(marked(9, 7), kFloorId);

  // The same cord on a slope's kink: the mean may be off by up to slope * window / 4 there, so it is not evidence.
  frame.slope_rad.setConstant(0.1f);
  EXPECT_EQ(countOf(markPixelBumps(g, params, frame, classes), kBumpId), 0);
  frame.slope_rad.setZero();
  // Without a noise model, or with the test off, nothing is counted.
  ClassifierParams quiet = params;
  quiet.noise.sensor_profile = kSensorCustom;
  quiet.noise.custom.a_m = quiet.noise.custom.b_per_m = 0.0;
  EXPECT_EQ(countOf(markPixelBumps(g, quiet, frame, classes), kBumpId), 0);
  ClassifierParams off = params;
  off.bumps.pixel_bump_sigmas = 0.0;
  EXPECT_EQ(countOf(markPixelBumps(g, off, frame, classes), kBumpId), 0);
}

TEST(ClassifierPixelBumps, AnObstaclesPixelsInTheCellBesideItOrAThinObjectsTallPixelsMakeAnObstacle)
{
  const ClassifierParams params = smallGrid(20, 20);
  const GridShape g = shapeOf(params);
  PixelFrame frame(g);
  // An obstacle cell (8, 8), 10 cm up. Beside it: a floor cell holding 2 of its 40 pixels 9 cm up (a castor's edge:
  // the mean moves by 4.5 mm) and one more beyond that, a bump cell with 3 pixels 5 cm up, a floor cell with one pixel
  // 9 cm up (an outlier may be one), a floor cell whose 10 raised pixels stand 2.5 cm up (a bump's height, not an
  // obstacle's). Away from any obstacle: a floor cell with 2 pixels 9 cm up.
  frame.raise(g, 8, 8, PixelFrame::kPixelsPerCell, 0.10f);
  frame.raise(g, 8, 9, 2, 0.09f);
  frame.raise(g, 7, 8, 3, 0.05f);
  frame.raise(g, 9, 8, 1, 0.09f);
  frame.raise(g, 8, 7, 10, 0.025f);
  frame.raise(g, 3, 3, 2, 0.09f);
  frame.raise(g, 8, 10, 3, 0.09f);  // beyond the castor's edge: joins it through that cell
  // Thin objects' cells (the gradient an obstacle's, the step a bump's), away from any obstacle: a cable 5 cm high
  // over a third of its cell, a 12 mm cord over all of its one; and a plain bump cell with pixels 5 cm up.
  frame.raise(g, 14, 14, 14, 0.05f);
  frame.raise(g, 14, 4, 40, 0.012f);
  frame.raise(g, 4, 14, 14, 0.05f);
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  classes(8, 8) = kObstacleId;
  classes(7, 8) = kBumpId;
  classes(14, 14) = classes(14, 4) = classes(4, 14) = kBumpId;
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
  hazard(14, 14) = hazard(14, 4) = static_cast<float>(HazardCode::kThinObject);
  auto mark = [&](const ClassifierParams& p)
  {
    PixelBumpCounts counts;
    counts.allocate(g);
    ClassMatrix marked = classes;
    countRaisedPixels(g, p, frame.pixels(), frame.cellMeans(g), frame.floor_m, frame.slope_rad, frame.point_count,
                      marked, counts);
    Eigen::MatrixXf codes = hazard;
    markObstaclePixelCells(g, counts, marked, codes);
    return marked;
  };
  const ClassMatrix marked = mark(params);
  EXPECT_EQ(marked(8, 9), kObstacleId);
  EXPECT_EQ(marked(8, 10), kObstacleId);
  EXPECT_EQ(marked(7, 8), kObstacleId);
  EXPECT_EQ(marked(9, 8), kFloorId);
  EXPECT_EQ(marked(8, 7), kFloorId);
  EXPECT_EQ(marked(3, 3), kFloorId);
  EXPECT_EQ(marked(14, 14), kObstacleId);
  EXPECT_EQ(marked(14, 4), kBumpId);
  EXPECT_EQ(marked(4, 14), kBumpId);
  EXPECT_EQ(countOf(marked, kObstacleId), 5);
  // Without a noise model nothing is counted.
  ClassifierParams quiet = params;
  quiet.noise.sensor_profile = kSensorCustom;
  quiet.noise.custom.a_m = quiet.noise.custom.b_per_m = 0.0;
  EXPECT_EQ(countOf(mark(quiet), kObstacleId), 1);
}

TEST(ClassifierPixelBumps, NoiseAtItsOwnRateOrInClumpsIsNoBump)
{
  const ClassifierParams params = smallGrid(20, 20);
  const GridShape g = shapeOf(params);
  const ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  // 2 % of the pixels raised at random (three times the normal tail at 2.5 sigma: the rate is measured).
  PixelFrame scattered(g);
  std::uint32_t state = 12345u;
  for (float& h : scattered.heights)
  {
    state = state * 1664525u + 1013904223u;
    h = (state >> 8) % 1000 < 20 ? 0.012f : 0.0f;
  }
  EXPECT_EQ(countOf(markPixelBumps(g, params, scattered, classes), kBumpId), 0);
  // Whole cells of raised pixels, sparse (a sensor whose errors are correlated far beyond its profile's patch): on
  // a Poisson count of single pixels each would be a bump, but they are the band's clumps (measured: the median
  // touched cell holds one), so a window holding one clump is not a line of raised pixels.
  const ClassifierParams large = smallGrid(60, 30);  // 0.5-1.7 m: the clumps in the bands up to 1.5 m
  const GridShape lg = shapeOf(large);
  PixelFrame clumped(lg);
  for (int i = 0; i < lg.cells(); i += 23)
    if (i % lg.rows >= 12)
      clumped.raise(lg, i % lg.rows, i / lg.rows, PixelFrame::kPixelsPerCell, 0.012f);
  const ClassMatrix large_classes = ClassMatrix::Constant(lg.rows, lg.cols, kFloorId);
  EXPECT_EQ(countOf(markPixelBumps(lg, large, clumped, large_classes), kBumpId), 0);
}

// judgeRegions on a small grid: level floor, no shadow, one sigma for every cell; a test sets heights and classes.
struct RegionsCase
{
  RegionsCase(int rows, int cols, float sigma_m)
    : params(smallGrid(rows, cols)),
      g(shapeOf(params)),
      h(Eigen::MatrixXf::Zero(g.rows, g.cols)),
      classes(ClassMatrix::Constant(g.rows, g.cols, kFloorId)),
      sigma(Eigen::MatrixXf::Constant(g.rows, g.cols, sigma_m)),
      no_shadow(static_cast<std::size_t>(g.cells()), 0),
      hazard(Eigen::MatrixXf::Zero(g.rows, g.cols))
  {
    scratch.allocate(g);
    regions.allocate(g);
  }
  void judge() { judgeRegions(g, params, nullptr, h, sigma, no_shadow, classes, hazard, regions, scratch); }

  ClassifierParams params;
  GridShape g;
  Scratch scratch;
  RegionBuffers regions;
  Eigen::MatrixXf h;
  ClassMatrix classes;
  Eigen::MatrixXf sigma;
  std::vector<std::uint8_t> no_shadow;
  Eigen::MatrixXf hazard;
};

TEST(ClassifierRegions, ABoxTopCutOffFromTheRobotIsAnObstacleItsRimJoinsIt)
{
  RegionsCase c(30, 30, 0.0f);
  // A 6 cm box top (rows 5-12) ringed by obstacle edge cells, and one bump cell on its rim.
  c.h.block(4, 9, 10, 10).setConstant(0.06f);
  c.classes = floorWith(c.g, 4, 9, 10, kObstacleId);
  c.classes.block(5, 10, 8, 8).setConstant(kFloorId);
  c.classes(4, 12) = kBumpId;
  c.hazard(4, 13) = static_cast<float>(HazardCode::kRaisedRegion);
  c.judge();
  EXPECT_EQ(c.classes(8, 14), kObstacleId);  // the top
  EXPECT_EQ(c.hazard(8, 14), static_cast<float>(HazardCode::kRaisedRegion));
  EXPECT_EQ(c.classes(25, 14), kFloorId);  // the robot's floor
  EXPECT_TRUE(c.regions.reached[25 + 14 * c.g.rows]);
  joinRimsToRaisedRegions(c.g, c.params.regions, c.h, c.classes, c.hazard, c.scratch);
  EXPECT_EQ(c.classes(4, 12), kObstacleId);
}

TEST(ClassifierRegions, ABumpFootBesideARaisedObjectsSideJoinsItAWallKeepsItsFoot)
{
  // A box (rows 4-7, cols 4-7: its top a raised region), its near side judged by the gradient (row 8), its foot two
  // rows of bump (rows 9-10, 2 cm up). A wall (col 16, gradient) with a bump foot beside it (col 15).
  const ClassifierParams params = smallGrid(20, 20);
  const GridShape g = shapeOf(params);
  Scratch scratch;
  scratch.allocate(g);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
  classes.block(4, 4, 5, 4).setConstant(kObstacleId);
  h.block(4, 4, 5, 4).setConstant(0.12f);
  hazard.block(4, 4, 4, 4).setConstant(static_cast<float>(HazardCode::kRaisedRegion));
  classes.block(9, 4, 2, 4).setConstant(kBumpId);
  h.block(9, 4, 2, 4).setConstant(0.02f);
  classes.col(16).setConstant(kObstacleId);
  h.col(16).setConstant(0.5f);
  classes.col(15).setConstant(kBumpId);
  h.col(15).setConstant(0.02f);
  joinRimsToRaisedRegions(g, params.regions, h, classes, hazard, scratch);
  for (int r : { 9, 10 })
  {
    EXPECT_EQ(classes(r, 5), kObstacleId) << "row " << r;
    EXPECT_EQ(hazard(r, 5), static_cast<float>(HazardCode::kRaisedRegion)) << "row " << r;
  }
  EXPECT_EQ(hazard(8, 5), static_cast<float>(HazardCode::kNone));  // the side keeps its own code
  EXPECT_EQ(classes(11, 5), kFloorId);
  EXPECT_EQ(classes(10, 15), kBumpId);  // the wall's foot
}

TEST(ClassifierRegions, AFlyingPixelShortOfTheFloorSeedsNoFloorAndHidesNoObject)
{
  // The floor seen from 0.5 m to 1.1 m (rows 30-59 unseen), a flying pixel 0.6 m short of it (row 55), and a
  // 6 cm object 3 x 3 cells wide on the floor that the thresholds left a bump.
  RegionsCase c(60, 30, 0.002f);
  c.classes = floorWith(c.g, 10, 14, 3, kBumpId);
  c.h.block(10, 14, 3, 3).setConstant(0.06f);
  c.h.block(30, 0, 30, c.g.cols).setConstant(std::numeric_limits<float>::quiet_NaN());
  c.classes.block(30, 0, 30, c.g.cols).setConstant(kUnknownId);
  c.h(55, 15) = 0.0f;
  c.classes(55, 15) = kFloorId;
  c.judge();
  EXPECT_TRUE(c.regions.reached[25 + 15 * c.g.rows]);  // the floor's first rows seed it
  EXPECT_TRUE(c.regions.reached[5 + 15 * c.g.rows]);
  EXPECT_EQ(c.classes(11, 15), kObstacleId);  // 6 cm above the floor beside it
  EXPECT_EQ(c.hazard(11, 15), static_cast<float>(HazardCode::kRaisedRegion));
  EXPECT_EQ(countOf(c.classes, kObstacleId), 9);
}

TEST(ClassifierRegions, TheRoadBeyondAKerbWhoseEdgeTheDepthSmearsDownIsAHole)
{
  // The robot's floor (rows 20-39) reads 5 mm lower a row toward the kerb (rows 12-19, down to -4 cm: the depth smears
  // the kerb's edge down), the road beyond it (rows 0-11) lies 7.5 cm below the robot's floor: only 3.5-4.5 cm below
  // the smeared floor beside it.
  RegionsCase c(40, 30, 0.002f);
  for (int r = 12; r < 20; ++r)
    c.h.row(r).setConstant(-0.005f * static_cast<float>(20 - r));
  c.h.topRows(12).setConstant(-0.075f);
  c.judge();
  EXPECT_TRUE(c.regions.reached[12 + 15 * c.g.rows]);  // the floor down to the kerb
  EXPECT_EQ(c.classes(12, 15), kFloorId);
  for (int r : { 0, 6, 11 })
  {
    EXPECT_EQ(c.classes(r, 15), kObstacleId) << "row " << r;
    EXPECT_EQ(c.hazard(r, 15), static_cast<float>(HazardCode::kBelowFloor)) << "row " << r;
  }
}

TEST(ClassifierRegions, AHollowAtARampsFootIsReadBelowTheFootNotTheRobotsFloor)
{
  // The reachable floor ramps down 5 mm a row from row 29 to -10 cm (row 10), then stays there; a hollow 3 cm deeper
  // (rows 0-4) beyond a 3 cm step: a bump below the foot, not a hole below the robot's floor.
  RegionsCase c(40, 30, 0.002f);
  for (int r = 5; r < 30; ++r)
    c.h.row(r).setConstant(-0.005f * static_cast<float>(std::min(20, 30 - r)));
  c.h.topRows(5).setConstant(-0.13f);
  c.judge();
  EXPECT_TRUE(c.regions.reached[5 + 15 * c.g.rows]);
  EXPECT_EQ(c.classes(2, 15), kBumpId);
}

TEST(ClassifierRegions, ABumpInsideAnObstacleIsAnObstacle)
{
  const GridShape g { 8, 8 };
  Scratch scratch;
  scratch.allocate(g);
  ClassMatrix classes = floorWith(g, 2, 2, 4, kObstacleId);
  classes(3, 3) = kBumpId;  // enclosed
  classes(0, 7) = kBumpId;  // on the floor
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
  enclosedBumpsToObstacles(g, classes, hazard, scratch);
  EXPECT_EQ(classes(3, 3), kObstacleId);
  EXPECT_EQ(hazard(3, 3), static_cast<float>(HazardCode::kRaisedRegion));
  EXPECT_EQ(classes(0, 7), kBumpId);
}

TEST(ClassifierShadows, WithoutAViewNoCellIsInShadow)
{
  const ClassifierParams params = smallGrid(6, 6);
  const GridShape g = shapeOf(params);
  Scratch scratch;
  scratch.allocate(g);
  std::vector<std::uint8_t> shadow(static_cast<std::size_t>(g.cells()), kShadowBit | kSparseBit);
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(g.rows, g.cols);
  markOcclusionShadows(g, params.grid, params.regions, nullptr, zero, zero, zero, shadow, scratch);
  for (std::uint8_t s : shadow)
    EXPECT_EQ(s, 0);
}

TEST(ClassifierDropEdges, ACameraBelowTheFloorInfersNothing)
{
  const ClassifierParams params = smallGrid(6, 6);
  const GridShape g = shapeOf(params);
  Scratch scratch;
  scratch.allocate(g);
  ViewModel view;  // identity pose: the camera at z = 0, too low to see a drop
  view.intrinsics.fx = view.intrinsics.fy = 500.0;
  view.intrinsics.width = 640;
  view.intrinsics.height = 480;
  view.valid_col_end = 640;
  view.valid_row_end = 480;
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h.block(3, 0, 3, 6).setConstant(std::numeric_limits<float>::quiet_NaN());
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  classes.block(3, 0, 3, 6).setConstant(kUnknownId);
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
  const ClassMatrix before = classes;
  markDropEdges(g, params, view, h, Eigen::MatrixXf::Ones(g.rows, g.cols), Eigen::MatrixXf::Zero(g.rows, g.cols), 0.0,
                nullptr, classes, hazard, scratch);
  EXPECT_TRUE(classes == before);
  guardViewBorder(g, params.grid, params.drops, view, classes, hazard, scratch);  // no obstacle: nothing to grow
  EXPECT_TRUE(classes == before);
}

/// A Kinect v1 VGA frame 1 m up at 40 deg of the floor `surface` (base_footprint heights), its height map and
/// speckle: the pixels findSpeckle() finds once `edit` has changed the depth image.
struct SpeckleFrame
{
  test::ClassifierCamera camera;
  ClassifierParams params;
  DepthImage16 depth;

  explicit SpeckleFrame(const test::HeightField& surface = [](double, double) { return 0.0; })
  {
    params.noise.sensor_profile = kSensorKinectV1;
    depth = test::renderDepth(camera, surface, 0.05);
  }
  /// The row of the image column u whose floor point lies `x_m` ahead, searched from the bottom.
  int rowAt(int u, double x_m) const
  {
    const Eigen::Isometry3d base_from_camera = camera.baseFromCamera();
    const CameraIntrinsics& k = camera.intrinsics;
    for (int v = k.height - 1; v >= 0; --v)
    {
      const double z = depth.data[static_cast<std::size_t>(v) * depth.width + u] * 0.001;
      const Eigen::Vector3d p = base_from_camera * Eigen::Vector3d((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z);
      if (z > 0.0 && p.x() >= x_m)
        return v;
    }
    return -1;
  }
  std::uint16_t& at(int u, int v) { return depth.data[static_cast<std::size_t>(v) * depth.width + u]; }
  std::vector<int> speckle()
  {
    HeightMap map;
    map.allocate(GridShape { params.grid.rows(), params.grid.cols() });
    Eigen::MatrixXf elevation, points;
    elevation.resize(params.grid.rows(), params.grid.cols());
    points.resize(params.grid.rows(), params.grid.cols());
    ViewModel view;
    const Eigen::Isometry3d base_from_camera = camera.baseFromCamera();
    const DepthImageView image = depth.view();
    EXPECT_TRUE(map.fromDepth(params.grid, params.height_map, image, camera.intrinsics, base_from_camera, elevation,
                              points, view));
    FramePixels pixels;
    pixels.cells = map.pixelCells().data();
    pixels.heights = map.pixelHeights().data();
    pixels.count = static_cast<int>(map.pixelCells().size());
    pixels.depth = &image;
    pixels.fx_px = camera.intrinsics.fx;
    pixels.base_from_camera = base_from_camera;
    std::vector<int> found;
    findSpeckle(params, pixels, &camera.intrinsics, depth.width, depth.height, found);
    std::sort(found.begin(), found.end());
    // The same frame as a cloud, with the pinhole the height map fits to it: the same pixels.
    OrganizedCloud cloud;
    depthToCloud(image, camera.intrinsics, cloud);
    EXPECT_TRUE(map.fromCloud(params.grid, params.height_map, cloud, base_from_camera, elevation, points, view));
    pixels.cells = map.pixelCells().data();
    pixels.heights = map.pixelHeights().data();
    pixels.depth = nullptr;
    pixels.cloud = &cloud;
    std::vector<int> from_cloud;
    findSpeckle(params, pixels, &view.intrinsics, depth.width, depth.height, from_cloud);
    std::sort(from_cloud.begin(), from_cloud.end());
    EXPECT_EQ(from_cloud, found);
    return found;
  }
};

/// Two height maps bit for bit: sums, layers (NaN where the other has NaN), pixels, view.
void expectSameMaps(const HeightMap& a, const Eigen::MatrixXf& elevation_a, const Eigen::MatrixXf& points_a,
                    const ViewModel& view_a, const HeightMap& b, const Eigen::MatrixXf& elevation_b,
                    const Eigen::MatrixXf& points_b, const ViewModel& view_b)
{
  ASSERT_EQ(a.sums().size(), b.sums().size());
  int differing = 0;
  for (std::size_t i = 0; i < a.sums().size(); ++i)
    differing +=
        !(a.sums()[i].z == b.sums()[i].z && a.sums()[i].z2 == b.sums()[i].z2 && a.sums()[i].count == b.sums()[i].count);
  EXPECT_EQ(differing, 0);
  EXPECT_TRUE(
      (elevation_a.array() == elevation_b.array() || (elevation_a.array().isNaN() && elevation_b.array().isNaN()))
          .all());
  EXPECT_TRUE(points_a == points_b);
  EXPECT_EQ(a.highestM(), b.highestM());
  EXPECT_TRUE(a.pixelCells() == b.pixelCells());
  EXPECT_EQ(view_a.valid_col_begin, view_b.valid_col_begin);
  EXPECT_EQ(view_a.valid_col_end, view_b.valid_col_end);
  EXPECT_EQ(view_a.valid_row_begin, view_b.valid_row_begin);
  EXPECT_EQ(view_a.valid_row_end, view_b.valid_row_end);
  EXPECT_EQ(view_a.intrinsics.fx, view_b.intrinsics.fx);
  EXPECT_EQ(view_a.intrinsics.fy, view_b.intrinsics.fy);
  EXPECT_EQ(view_a.intrinsics.cx, view_b.intrinsics.cx);
  EXPECT_EQ(view_a.intrinsics.cy, view_b.intrinsics.cy);
}

TEST(ClassifierHeightMap, LeavingPixelsOutGivesTheMapOfTheFrameWithoutThem)
{
  SpeckleFrame frame;
  const ClassifierParams& params = frame.params;
  const GridShape g = shapeOf(params);
  const Eigen::Isometry3d base_from_camera = frame.camera.baseFromCamera();
  // Left out: a block of floor pixels, the image's first column and its last row (the view's area shrinks).
  std::vector<int> left_out;
  const int width = frame.depth.width, height = frame.depth.height;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      if (u == 0 || v == height - 1 || (u >= 300 && u < 340 && v >= 400 && v < 410))
        left_out.push_back(v * width + u);
  DepthImage16 without = frame.depth;
  for (int k : left_out)
    without.data[static_cast<std::size_t>(k)] = 0;
  const DepthImageView image = frame.depth.view(), image_without = without.view();
  auto maps = [&](auto build, auto left_out_of)
  {
    HeightMap a, b;
    a.allocate(g);
    b.allocate(g);
    Eigen::MatrixXf elevation_a(g.rows, g.cols), points_a(g.rows, g.cols), elevation_b(g.rows, g.cols),
        points_b(g.rows, g.cols);
    ViewModel view_a, view_b;
    ASSERT_TRUE(build(a, false, elevation_a, points_a, view_a));
    ASSERT_TRUE(left_out_of(a, elevation_a, points_a, view_a));
    ASSERT_TRUE(build(b, true, elevation_b, points_b, view_b));
    EXPECT_LT(view_b.valid_row_end, height);  // what was left out shows in the view
    EXPECT_GT(view_b.valid_col_begin, 0);
    expectSameMaps(a, elevation_a, points_a, view_a, b, elevation_b, points_b, view_b);
  };
  maps(
      [&](HeightMap& map, bool without_them, Eigen::MatrixXf& elevation, Eigen::MatrixXf& points, ViewModel& view)
      {
        return map.fromDepth(params.grid, params.height_map, without_them ? image_without : image,
                             frame.camera.intrinsics, base_from_camera, elevation, points, view);
      },
      [&](HeightMap& map, Eigen::MatrixXf& elevation, Eigen::MatrixXf& points, ViewModel& view)
      { return map.leaveOut(left_out, image_without, elevation, points, view); });
  OrganizedCloud cloud, cloud_without;
  depthToCloud(image, frame.camera.intrinsics, cloud);
  depthToCloud(image_without, frame.camera.intrinsics, cloud_without);
  maps(
      [&](HeightMap& map, bool without_them, Eigen::MatrixXf& elevation, Eigen::MatrixXf& points, ViewModel& view)
      {
        return map.fromCloud(params.grid, params.height_map, without_them ? cloud_without : cloud, base_from_camera,
                             elevation, points, view);
      },
      [&](HeightMap& map, Eigen::MatrixXf& elevation, Eigen::MatrixXf& points, ViewModel& view)
      { return map.leaveOut(left_out, cloud_without, params.height_map, base_from_camera, elevation, points, view); });
}

TEST(ClassifierSpeckle, StreaksAndSpecklesBeyondTheFloorAreFoundTallerRunsAndAboveTheFloorAreNot)
{
  SpeckleFrame frame;
  EXPECT_TRUE(frame.speckle().empty());  // level floor: none
  // A streak 2 rows tall and 10 px long 2.3 m ahead at a depth toward a mirror image's (1.25 x the floor's: its
  // points still in the grid), a single pixel at 1.3 x nearer (2 m), a run 5 rows tall at 2.8 m, and pixels 3 cm
  // above the floor (a cord) at 2.2 m.
  const int u0 = 300;
  const int v_streak = frame.rowAt(u0, 2.3), v_single = frame.rowAt(u0 + 100, 2.0), v_tall = frame.rowAt(u0, 2.8);
  ASSERT_GT(v_tall, 10);
  std::vector<int> expected;
  for (int v = v_streak; v < v_streak + 2; ++v)
    for (int u = u0; u < u0 + 10; ++u)
    {
      frame.at(u, v) = static_cast<std::uint16_t>(frame.at(u, v) * 1.25);
      expected.push_back(v * frame.depth.width + u);
    }
  frame.at(u0 + 100, v_single) = static_cast<std::uint16_t>(frame.at(u0 + 100, v_single) * 1.3);
  expected.push_back(v_single * frame.depth.width + u0 + 100);
  for (int v = v_tall - 4; v <= v_tall; ++v)
    frame.at(u0, v) = static_cast<std::uint16_t>(frame.at(u0, v) * 1.6);
  const int v_cord = frame.rowAt(u0 + 200, 2.2);
  ASSERT_GT(v_streak - v_tall, 8);
  for (int u = u0 + 200; u < u0 + 210; ++u)
    frame.at(u, v_cord) = static_cast<std::uint16_t>(frame.at(u, v_cord) * 0.97);  // 3 % nearer: above the floor
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(frame.speckle(), expected);
  // A run with no return beyond it within speckle_max_gap_px rows (the far floor out of range, a lower floor past
  // a drop): not judged. Nor anything with the test off.
  for (int v = v_streak - 5; v < v_streak; ++v)
    for (int u = u0; u < u0 + 10; ++u)
      frame.at(u, v) = 0;
  std::vector<int> found = frame.speckle();
  EXPECT_EQ(std::count_if(found.begin(), found.end(),
                          [&](int i) { return i % frame.depth.width < u0 + 10 && i % frame.depth.width >= u0; }),
            0);
  EXPECT_EQ(found.size(), 1u);  // the single pixel
  frame.params.speckle.speckle_max_rows = 0;
  EXPECT_TRUE(frame.speckle().empty());
}

TEST(ClassifierSpeckle, RealHolesAreNotSpeckleNarrowOnesNeither)
{
  // A 40 cm hole 2.3 m ahead and a trench 10 cm across, 30 cm deep, 2.6 m ahead: the hole spans many rows below the
  // floor's noise, the trench a few (the rays that enter it near its near edge), but what they see in it lies before
  // the floor beyond it.
  SpeckleFrame frame(
      [](double x, double y)
      {
        if (x > 2.3 && x < 2.7 && std::abs(y) < 0.2)
          return -0.3;
        if (x > 2.6 && x < 2.7 && y > 0.4 && y < 1.0)
          return -0.3;
        return 0.0;
      });
  int trench_rows = 0;
  const int u = frame.camera.intrinsics.width / 4;  // left of the centre: +y
  for (int v = 0; v < frame.depth.height; ++v)
  {
    const double z = frame.at(u, v) * 0.001;
    const test::ClassifierCamera& c = frame.camera;
    const Eigen::Vector3d p = c.baseFromCamera() * Eigen::Vector3d((u - c.intrinsics.cx) / c.intrinsics.fx * z,
                                                                   (v - c.intrinsics.cy) / c.intrinsics.fy * z, z);
    trench_rows += z > 0.0 && p.z() < -0.03;  // below the floor's noise there (Kinect v1: sigma_z 12 mm at 2.8 m)
  }
  EXPECT_GE(trench_rows, 1);
  EXPECT_LE(trench_rows, 3);
  EXPECT_TRUE(frame.speckle().empty());
}

TEST(ClassifierConfidence, TooNoisyCellsAreUnknownARealEdgeStays)
{
  const ClassifierParams params = smallGrid(4, 4);
  const GridShape g = shapeOf(params);
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(g.rows, g.cols);
  h(0, 3) = 0.5f;  // a tall edge
  h(3, 3) = std::numeric_limits<float>::quiet_NaN();
  Eigen::MatrixXf gradient(g.rows, g.cols);
  classification::shortRangeGradient(h, gradient);
  Eigen::MatrixXf sigma = Eigen::MatrixXf::Zero(g.rows, g.cols);
  sigma.col(3).setConstant(0.01f);  // 6 sigma = 60 mm > obstacle_gradient_m
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  classes(0, 3) = kObstacleId;
  classes(3, 3) = kUnknownId;
  Eigen::MatrixXf hazard = Eigen::MatrixXf::Zero(g.rows, g.cols);
  Eigen::MatrixXf reason(g.rows, g.cols), height_sigma(g.rows, g.cols);
  markUnjudgeable(g, params.thesis, params.noise, h, gradient, sigma, sigma, classes, hazard, reason, height_sigma);
  EXPECT_EQ(classes(1, 3), kUnknownId);
  EXPECT_EQ(reason(1, 3), static_cast<float>(UnknownReason::kUnjudgeable));
  EXPECT_EQ(classes(0, 3), kObstacleId);  // 0.5 m: far above the noise
  EXPECT_EQ(classes(1, 0), kFloorId);
  EXPECT_EQ(reason(1, 0), static_cast<float>(UnknownReason::kJudged));
  EXPECT_EQ(reason(3, 3), static_cast<float>(UnknownReason::kNoData));
  EXPECT_FLOAT_EQ(height_sigma(1, 3), 0.01f);
  EXPECT_TRUE(std::isnan(height_sigma(3, 3)));
}

TEST(ClassifierOutputs, ClassLayersAndCounts)
{
  const GridShape g { 3, 3 };
  ClassMatrix classes = ClassMatrix::Constant(g.rows, g.cols, kFloorId);
  classes(0, 0) = kRampId;
  classes(2, 2) = kUnknownId;
  const Eigen::MatrixXf slope = Eigen::MatrixXf::Constant(g.rows, g.cols, 0.07f);
  Eigen::MatrixXf smooth(g.rows, g.cols);
  for (int c = 0; c < g.cols; ++c)
    for (int r = 0; r < g.rows; ++r)
      smooth(r, c) = 0.01f * (g.rows - r);  // rising toward +x (row 0)
  Eigen::MatrixXf ramp_slope(g.rows, g.cols), ramp_direction(g.rows, g.cols), class_layer(g.rows, g.cols);
  writeClassLayers(g, classes, slope, smooth, nullptr, ramp_slope, ramp_direction, class_layer);
  EXPECT_FLOAT_EQ(ramp_slope(0, 0), 0.07f);
  EXPECT_NEAR(ramp_direction(0, 0), 0.0f, 1e-5f);  // uphill along +x
  EXPECT_TRUE(std::isnan(ramp_slope(1, 1)));
  EXPECT_EQ(class_layer(2, 2), static_cast<float>(kUnknownId));
  std::array<int, kNumFloorClasses> counts {};
  countClasses(classes, counts);
  EXPECT_EQ(counts[kUnknownId], 1);
  EXPECT_EQ(counts[kFloorId], 7);
  EXPECT_EQ(counts[kRampId], 1);
}

}  // namespace
}  // namespace classifier
}  // namespace floor_features
