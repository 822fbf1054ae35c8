// FloorMap's rules on hand-made grids: hazards enter at once and clear only by observation, noise does not
// linger, out-of-view cells keep their state, the map moves in odom without losing it, odometry jumps clear it.
#include "floor_features/mapper/floor_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace floor_features
{
namespace
{
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

/// A 1 m x 1 m grid of 2 cm cells centred 1 m ahead of base_footprint, every cell floor with 10 points.
struct HandGrid
{
  ClassifiedGrid grid;
  HandGrid()
  {
    grid.geometry.resolution_m = 0.02;
    grid.geometry.length_x_m = 1.0;
    grid.geometry.length_y_m = 1.0;
    grid.geometry.center_m = Eigen::Vector2d(1.0, 0.0);
    const int n = grid.geometry.rows();
    grid.layers.assign(layers::kCount, Eigen::MatrixXf::Zero(n, n));
    grid.classes.resize(n, n);
    fill(FloorClass::kFloor);
    grid.layers[layers::kPointCount].setConstant(10.0f);
    grid.layers[layers::kHeightSigma].setConstant(0.002f);
    grid.layers[layers::kElevation].setConstant(0.0f);
  }
  void fill(FloorClass c)
  {
    grid.classes.setConstant(static_cast<std::uint8_t>(c));
    grid.layers[layers::kClass].setConstant(static_cast<float>(c));
  }
  /// The class of the cell holding base_footprint point (x, y).
  void set(double x_m, double y_m, FloorClass c, float points = 10.0f)
  {
    int r = 0, col = 0;
    ASSERT_TRUE(grid.geometry.cellOf(x_m, y_m, r, col));
    grid.classes(r, col) = static_cast<std::uint8_t>(c);
    grid.layers[layers::kClass](r, col) = static_cast<float>(c);
    grid.layers[layers::kPointCount](r, col) = points;
  }
};

// Cell centres of the grid, so lookups never sit on a border.
constexpr double kX = 1.01, kY = 0.01;

/// A map whose robot has no footprint: the driven-over floor under it aside.
FloorMapParams withoutFootprint()
{
  FloorMapParams params;
  params.footprint_width_m = 0.0;
  return params;
}

TEST(FloorMapParams, DefaultsAreValidAndBadOnesSayWhy)
{
  EXPECT_EQ(FloorMapParams().validate(), "");
  FloorMapParams p;
  p.evidence_decay = 1.5;
  p.hazard_memory_s = 1.0;  // below memory_s
  const std::string why = p.validate();
  EXPECT_NE(why.find("evidence_decay"), std::string::npos) << why;
  EXPECT_NE(why.find("hazard_memory_s"), std::string::npos) << why;
  EXPECT_THROW(FloorMap { p }, std::invalid_argument);
}

TEST(FloorMap, EmptyMapIsUnknownEverywhere)
{
  FloorMap map;
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(map.classAt(0.5, 0.0, 0.0), FloorClass::kUnknown);
  FusedGrid out;
  map.snapshot(0.0, out);
  EXPECT_EQ(out.class_counts[0], map.cellsPerSide() * map.cellsPerSide());
}

TEST(FloorMap, ConfidentObstacleEntersAtOnceAndClearsOnlyWhenSeenDrivable)
{
  FloorMap map;
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  map.fuse(g.grid, Pose2D(), 0.0);
  EXPECT_EQ(map.classAt(kX, kY, 0.0), FloorClass::kObstacle);  // one confident frame
  EXPECT_EQ(map.classAt(kX + 0.2, kY, 0.0), FloorClass::kUnknown) << "floor takes two frames (min_evidence 1.5)";
  map.fuse(g.grid, Pose2D(), 0.05);
  EXPECT_EQ(map.classAt(kX + 0.2, kY, 0.05), FloorClass::kFloor);

  g.fill(FloorClass::kFloor);
  map.fuse(g.grid, Pose2D(), 0.1);
  EXPECT_EQ(map.classAt(kX, kY, 0.1), FloorClass::kObstacle) << "one drivable frame is not enough evidence";
  map.fuse(g.grid, Pose2D(), 0.15);
  EXPECT_EQ(map.classAt(kX, kY, 0.15), FloorClass::kObstacle) << "nor two";
  map.fuse(g.grid, Pose2D(), 0.2);
  EXPECT_EQ(map.classAt(kX, kY, 0.2), FloorClass::kFloor) << "cleared by clear_evidence (3) of drivable";

  // A real obstacle seen again and again is never worn down by a drivable frame now and then.
  for (int i = 0; i < 20; ++i)
  {
    g.fill(FloorClass::kFloor);
    g.set(kX, kY, i % 2 ? FloorClass::kFloor : FloorClass::kObstacle);
    map.fuse(g.grid, Pose2D(), 0.3 + 0.1 * i);
    EXPECT_EQ(map.classAt(kX, kY, 0.3 + 0.1 * i), FloorClass::kObstacle) << i;
  }
}

TEST(FloorMap, LowConfidenceObstacleNeedsSeveralFrames)
{
  FloorMap map;
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle, 1.0f);  // 1 point of full_confidence_points 4: weight 0.25
  map.fuse(g.grid, Pose2D(), 0.0);
  EXPECT_NE(map.classAt(kX, kY, 0.0), FloorClass::kObstacle);
  for (int i = 1; i < 8; ++i)
    map.fuse(g.grid, Pose2D(), 0.1 * i);
  EXPECT_EQ(map.classAt(kX, kY, 0.8), FloorClass::kObstacle);

  // Noisy cells weigh less: a cell predicted 2 cm noisy (full_confidence_sigma_m 1 cm) counts a quarter.
  FloorMap noisy;
  HandGrid h;
  h.set(kX, kY, FloorClass::kObstacle);
  int r = 0, c = 0;
  ASSERT_TRUE(h.grid.geometry.cellOf(kX, kY, r, c));
  h.grid.layers[layers::kHeightSigma](r, c) = 0.02f;
  noisy.fuse(h.grid, Pose2D(), 0.0);
  EXPECT_NE(noisy.classAt(kX, kY, 0.0), FloorClass::kObstacle);
}

TEST(FloorMap, OneFrameBumpAmongFloorFramesDoesNotLinger)
{
  FloorMap map;
  HandGrid g;
  for (int i = 0; i < 3; ++i)
    map.fuse(g.grid, Pose2D(), 0.1 * i);
  g.set(kX, kY, FloorClass::kBump);
  map.fuse(g.grid, Pose2D(), 0.3);
  EXPECT_EQ(map.classAt(kX, kY, 0.3), FloorClass::kFloor) << "one bump frame against three floor frames";
  // A cell seen first as a bump, then floor: never shown as a bump, floor once two floor frames agree.
  FloorMap fresh;
  fresh.fuse(g.grid, Pose2D(), 0.0);
  EXPECT_EQ(fresh.classAt(kX, kY, 0.0), FloorClass::kUnknown);
  g.fill(FloorClass::kFloor);
  fresh.fuse(g.grid, Pose2D(), 0.1);
  EXPECT_EQ(fresh.classAt(kX, kY, 0.1), FloorClass::kUnknown);
  fresh.fuse(g.grid, Pose2D(), 0.2);
  EXPECT_EQ(fresh.classAt(kX, kY, 0.2), FloorClass::kFloor);
  // A bump seen in every frame stays a bump.
  FloorMap steady;
  g.set(kX, kY, FloorClass::kBump);
  for (int i = 0; i < 10; ++i)
    steady.fuse(g.grid, Pose2D(), 0.1 * i);
  EXPECT_EQ(steady.classAt(kX, kY, 1.0), FloorClass::kBump);
}

TEST(FloorMap, OutOfViewCellsKeepTheirStateThenFadeHazardsLast)
{
  FloorMapParams p;
  p.memory_s = 10.0;
  p.hazard_memory_s = 60.0;
  p.hazard_keep_radius_m = 2.0;
  FloorMap map(p);
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  map.fuse(g.grid, Pose2D(), 0.0);
  map.fuse(g.grid, Pose2D(), 0.1);
  // From now on the grid sees nothing: unknown everywhere (the cells are out of view).
  HandGrid blind;
  blind.fill(FloorClass::kUnknown);
  map.fuse(blind.grid, Pose2D(), 5.0);
  EXPECT_EQ(map.classAt(kX, kY, 5.0), FloorClass::kObstacle);
  EXPECT_EQ(map.classAt(kX + 0.2, kY, 5.0), FloorClass::kFloor) << "unknown observations never erase";
  map.fuse(blind.grid, Pose2D(), 11.0);
  EXPECT_EQ(map.classAt(kX + 0.2, kY, 11.0), FloorClass::kUnknown) << "floor faded after memory_s";
  EXPECT_EQ(map.classAt(kX, kY, 11.0), FloorClass::kObstacle) << "hazards last";
  map.fuse(blind.grid, Pose2D(), 100.0);
  EXPECT_EQ(map.classAt(kX, kY, 100.0), FloorClass::kObstacle)
      << "never faded while within hazard_keep_radius_m of the robot";
  Pose2D away;
  away.x_m = -2.5;  // 3.5 m from the hazard
  map.fuse(blind.grid, away, 101.0);
  EXPECT_EQ(map.classAt(kX, kY, 101.0), FloorClass::kUnknown) << "faded: old and far";
}

TEST(FloorMap, MovingRobotKeepsCellsWhereTheyAreInOdom)
{
  FloorMap map;
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  Pose2D pose;
  map.fuse(g.grid, pose, 0.0);
  g.fill(FloorClass::kUnknown);
  // Drive 3 m along x and 1 m along y in 61 steps (the window wraps its circular buffer many times).
  for (int i = 1; i <= 60; ++i)
  {
    pose.x_m = 0.05 * i;
    pose.y_m = 1.0 / 60.0 * i;
    map.fuse(g.grid, pose, 0.1 * i);
    ASSERT_EQ(map.classAt(kX, kY, 0.1 * i), FloorClass::kObstacle) << "step " << i;
  }
  // 6 m farther on (beyond the 4 m half window): the cell left the map, and is unknown on the way back.
  for (int i = 1; i <= 30; ++i)
  {
    pose.x_m = 3.0 + 0.2 * i;
    map.fuse(g.grid, pose, 6.0 + 0.1 * i);
  }
  EXPECT_EQ(map.classAt(kX, kY, 9.0), FloorClass::kUnknown);
  for (int i = 1; i <= 30; ++i)
  {
    pose.x_m = 9.0 - 0.2 * i;
    map.fuse(g.grid, pose, 9.0 + 0.1 * i);
  }
  EXPECT_EQ(map.classAt(kX, kY, 12.0), FloorClass::kUnknown) << "a cell that left the map comes back empty";
}

/// Distance from a point to the square of the map cell holding (kX, kY) (x 1.00-1.02, y 0.00-0.02) [m].
double toHazardCell(double x_m, double y_m)
{
  return std::hypot(std::max(0.0, std::abs(x_m - kX) - 0.01), std::max(0.0, std::abs(y_m - kY) - 0.01));
}

/// A hazard at (kX, kY) seen at the start (all else floor), then `steps` blind frames backing away 0.2 m each in
/// 0.1 s (2 m/s): the robot at (-0.2 steps, 0) without seeing the hazard again.
FloorMap backAwayFromHazard(const FloorMapParams& params, int steps)
{
  FloorMap map(params);
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  map.fuse(g.grid, Pose2D(), 0.0);
  map.fuse(g.grid, Pose2D(), 0.05);
  HandGrid blind;
  blind.fill(FloorClass::kUnknown);
  Pose2D pose;
  for (int i = 1; i <= steps; ++i)
  {
    pose.x_m = -0.2 * i;
    map.fuse(blind.grid, pose, 0.05 + 0.1 * i);
  }
  return map;
}

TEST(FloorMap, ARememberedHazardGrowsByTheOdometryUncertaintySinceItWasSeen)
{
  FloorMapParams p = withoutFootprint();
  p.odometry_scale_uncertainty = 0.02;
  p.odometry_yaw_uncertainty_rad_per_m = 1.0 * M_PI / 180.0;
  p.max_hazard_growth_m = 0.5;
  // Seen, not yet driven: the hazard is one cell, its neighbours floor.
  const FloorMap seen = backAwayFromHazard(p, 0);
  EXPECT_EQ(seen.classAt(kX, kY, 0.05), FloorClass::kObstacle);
  EXPECT_EQ(seen.classAt(kX + 0.02, kY, 0.05), FloorClass::kFloor);
  EXPECT_EQ(seen.classAt(kX - 0.02, kY + 0.02, 0.05), FloorClass::kFloor);

  // 2 m driven since, 3.01 m from it: 0.02 * 2 + 0.01745 * 2 * (1 + 3.01) = 0.180 m.
  const FloorMap map = backAwayFromHazard(p, 10);
  const double now = 1.05;
  const double driven = 2.0, range = std::hypot(kX + 2.0, kY);
  const double growth = 0.02 * driven + p.odometry_yaw_uncertainty_rad_per_m * driven * (0.5 * driven + range);
  ASSERT_NEAR(growth, 0.180, 0.001);
  int inside = 0, outside = 0;
  for (double x = kX - 0.3; x < kX + 0.3; x += 0.02)
    for (double y = kY - 0.3; y < kY + 0.3; y += 0.02)
    {
      const double d = toHazardCell(x, y);
      if (d <= growth - 0.005)
      {
        ++inside;
        EXPECT_EQ(map.classAt(x, y, now), FloorClass::kObstacle) << "within the grown radius: " << x << " " << y;
      }
      else if (d > growth + 0.005 && std::abs(x - 1.0) < 0.49 && std::abs(y) < 0.49)
      {
        ++outside;
        EXPECT_EQ(map.classAt(x, y, now), FloorClass::kFloor) << "beyond it, the floor seen: " << x << " " << y;
      }
    }
  EXPECT_GT(inside, 250);  // a disc of 18 cm around a 2 cm cell: 285 cells of 2 cm
  EXPECT_GT(outside, 500);
  // The evidence is kept: a grown cell is no hazard of its own, and without growth it is floor as seen.
  FloorMap exact = map;
  FloorMapParams off = p;
  off.odometry_scale_uncertainty = 0.0;
  off.odometry_yaw_uncertainty_rad_per_m = 0.0;
  exact.setParams(off);
  HandGrid blind;
  blind.fill(FloorClass::kUnknown);
  Pose2D pose;
  pose.x_m = -2.0;
  exact.fuse(blind.grid, pose, now + 0.1);
  EXPECT_EQ(exact.classAt(kX, kY, now + 0.1), FloorClass::kObstacle);
  EXPECT_EQ(exact.classAt(kX + 0.1, kY, now + 0.1), FloorClass::kFloor) << "no uncertainty, no growth";
}

TEST(FloorMap, HazardGrowthStopsAtItsLimitAndNotInTheNewestView)
{
  FloorMapParams p = withoutFootprint();
  p.max_hazard_growth_m = 0.1;
  const FloorMap map = backAwayFromHazard(p, 10);  // 0.180 m unbounded (above)
  EXPECT_EQ(map.classAt(kX + 0.09, kY, 1.05), FloorClass::kObstacle);
  EXPECT_EQ(map.classAt(kX - 0.09, kY, 1.05), FloorClass::kObstacle);
  EXPECT_EQ(map.classAt(kX + 0.13, kY, 1.05), FloorClass::kFloor) << "max_hazard_growth_m";
  EXPECT_EQ(map.classAt(kX, kY + 0.13, 1.05), FloorClass::kFloor) << "max_hazard_growth_m";

  // Seen again where it is, the hazard's own cell is known: its neighbours, seen floor in this frame, are floor.
  FloorMap again = map;
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  Pose2D pose;
  pose.x_m = -2.0;
  g.grid.geometry.center_m = Eigen::Vector2d(3.0, 0.0);  // the same cells in odom, seen from 2 m farther back
  again.fuse(g.grid, pose, 1.15);
  EXPECT_EQ(again.classAt(kX, kY, 1.15), FloorClass::kObstacle);
  EXPECT_EQ(again.classAt(kX + 0.04, kY, 1.15), FloorClass::kFloor);
  EXPECT_EQ(again.classAt(kX, kY - 0.06, 1.15), FloorClass::kFloor);
}

TEST(FloorMap, RotatedGridLandsRotatedWithoutHoles)
{
  FloorMap map(withoutFootprint());
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  Pose2D pose;
  pose.x_m = 0.3;
  pose.y_m = -0.2;
  pose.yaw_rad = M_PI / 4.0;
  const FuseResult result = map.fuse(g.grid, pose, 0.0);
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  EXPECT_EQ(map.classAt(pose.x_m + c * kX - s * kY, pose.y_m + s * kX + c * kY, 0.0), FloorClass::kObstacle);
  // Every map cell whose centre lies in the rotated 1 m x 1 m grid took a class: ~2500 cells.
  EXPECT_NEAR(result.cells_observed, 2500, 100);
  FusedGrid out;
  map.fuse(g.grid, pose, 0.1);  // floor is shown from the second frame on (min_evidence 1.5)
  map.snapshot(0.1, out);
  EXPECT_EQ(out.class_counts[static_cast<int>(FloorClass::kFloor)] +
                out.class_counts[static_cast<int>(FloorClass::kObstacle)],
            result.cells_observed);
  EXPECT_NEAR(out.class_counts[static_cast<int>(FloorClass::kObstacle)], 1, 1);
}

TEST(FloorMap, SnapshotIsAGridInOdomCentredOnTheRobot)
{
  FloorMap map;
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  Pose2D pose;
  pose.x_m = 10.0;
  pose.y_m = -3.0;
  map.fuse(g.grid, pose, 100.0);
  FusedGrid out;
  map.snapshot(100.5, out);
  EXPECT_EQ(out.geometry.rows(), 400);
  EXPECT_EQ(out.geometry.cols(), 400);
  EXPECT_NEAR(out.geometry.center_m.x(), 10.0, 0.02);
  EXPECT_NEAR(out.geometry.center_m.y(), -3.0, 0.02);
  ASSERT_EQ(out.layer_names.size(), static_cast<std::size_t>(map_layers::kCount));
  EXPECT_EQ(out.layer_names[map_layers::kAge], "age");
  int r = 0, c = 0;
  ASSERT_TRUE(out.geometry.cellOf(10.0 + kX, -3.0 + kY, r, c));
  EXPECT_EQ(out.classes(r, c), static_cast<std::uint8_t>(FloorClass::kObstacle));
  EXPECT_FLOAT_EQ(out.layers[map_layers::kClass](r, c), 4.0f);
  EXPECT_NEAR(out.layers[map_layers::kAge](r, c), 0.5f, 1e-4f);
  EXPECT_GE(out.layers[map_layers::kEvidence](r, c), 1.0f);
  ASSERT_TRUE(out.geometry.cellOf(10.0 - 1.0, -3.0, r, c));  // behind the robot: never seen
  EXPECT_EQ(out.classes(r, c), 0);
  EXPECT_TRUE(std::isnan(out.layers[map_layers::kAge](r, c)));
  EXPECT_TRUE(std::isnan(out.layers[map_layers::kElevation](r, c)));
}

TEST(FloorMap, HeightIsVarianceWeightedAndRestartsWhenTheSurfaceMoves)
{
  FloorMap map;
  HandGrid g;
  g.grid.layers[layers::kElevation].setConstant(0.010f);
  g.grid.layers[layers::kHeightSigma].setConstant(0.002f);
  map.fuse(g.grid, Pose2D(), 0.0);
  g.grid.layers[layers::kElevation].setConstant(0.014f);
  g.grid.layers[layers::kHeightSigma].setConstant(0.004f);
  map.fuse(g.grid, Pose2D(), 0.1);
  FusedGrid out;
  map.snapshot(0.1, out);
  int r = 0, c = 0;
  ASSERT_TRUE(out.geometry.cellOf(kX, kY, r, c));
  // (0.010 / 4 + 0.014 / 16) / (1 / 4 + 1 / 16) = 0.0108 m; variance 1 / (1/4e-6 + 1/16e-6) = 3.2e-6 m^2.
  EXPECT_NEAR(out.layers[map_layers::kElevation](r, c), 0.0108f, 1e-5f);
  EXPECT_NEAR(out.layers[map_layers::kVariance](r, c), 3.2e-6f, 1e-8f);
  g.grid.layers[layers::kElevation].setConstant(0.5f);  // a box moved in: far beyond 4 sigmas
  map.fuse(g.grid, Pose2D(), 0.2);
  map.snapshot(0.2, out);
  EXPECT_NEAR(out.layers[map_layers::kElevation](r, c), 0.5f, 1e-6f);
  g.grid.layers[layers::kElevation].setConstant(kNan);  // no points: the height is kept
  map.fuse(g.grid, Pose2D(), 0.3);
  map.snapshot(0.3, out);
  EXPECT_NEAR(out.layers[map_layers::kElevation](r, c), 0.5f, 1e-6f);
}

TEST(FloorMap, ObstaclesInTheFootprintAreTheRobotsOwnBody)
{
  FloorMap map;
  HandGrid g;
  g.grid.geometry.center_m = Eigen::Vector2d(0.0, 0.0);  // a grid under the robot
  // Set and read at cell centres, so both name the same cell (a point on a border names either).
  g.set(0.11, 0.01, FloorClass::kObstacle);  // inside the footprint (front 0.3 m)
  g.set(0.45, 0.01, FloorClass::kObstacle);  // ahead of it
  map.fuse(g.grid, Pose2D(), 0.0);
  map.fuse(g.grid, Pose2D(), 0.1);
  // Floor, and not from the driven-over floor under the footprint (standOn): that keeps a hazard the map took in.
  EXPECT_EQ(map.classAt(0.11, 0.01, 0.1), FloorClass::kFloor);
  EXPECT_EQ(map.classAt(0.45, 0.01, 0.1), FloorClass::kObstacle);
}

TEST(FloorMap, TheCellsUnderTheRobotAreDrivenOverFloor)
{
  FloorMap map;  // footprint 0.3 m ahead, 0.8 m behind, 0.7 m wide
  HandGrid g;    // 0.5..1.5 m ahead: never under the robot
  map.fuse(g.grid, Pose2D(), 0.0);
  EXPECT_EQ(map.classAt(0.01, 0.01, 0.0), FloorClass::kFloor) << "under the robot, never seen";
  EXPECT_EQ(map.classAt(-0.77, 0.33, 0.0), FloorClass::kFloor) << "the footprint's rear left corner";
  EXPECT_EQ(map.classAt(0.27, -0.33, 0.0), FloorClass::kFloor) << "its front right corner";
  EXPECT_EQ(map.classAt(-0.85, 0.01, 0.0), FloorClass::kUnknown) << "behind it";
  EXPECT_EQ(map.classAt(0.01, 0.39, 0.0), FloorClass::kUnknown) << "beside it";
  EXPECT_EQ(map.classAt(0.41, 0.01, 0.0), FloorClass::kUnknown) << "between it and the view";

  Pose2D turned;
  turned.yaw_rad = 0.5 * std::acos(-1.0);  // a quarter turn in place, in a second
  map.fuse(g.grid, turned, 1.0);
  EXPECT_EQ(map.classAt(0.01, -0.77, 1.0), FloorClass::kFloor) << "the footprint turns with the robot";

  FloorMap without(withoutFootprint());
  without.fuse(g.grid, Pose2D(), 0.0);
  EXPECT_EQ(without.classAt(0.01, 0.01, 0.0), FloorClass::kUnknown) << "no footprint: nothing is assumed";
}

TEST(FloorMap, AHazardUnderTheFootprintStaysAndABumpKeepsItsClass)
{
  FloorMap map;
  HandGrid g;
  g.set(0.61, 0.01, FloorClass::kObstacle);
  g.set(0.71, 0.21, FloorClass::kBump);
  map.fuse(g.grid, Pose2D(), 0.0);
  map.fuse(g.grid, Pose2D(), 0.1);  // the bump needs two confident frames
  ASSERT_EQ(map.classAt(0.71, 0.21, 0.1), FloorClass::kBump);
  Pose2D ahead;
  ahead.x_m = 0.45;  // both now under the footprint, out of view
  map.fuse(HandGrid().grid, ahead, 1.0);
  EXPECT_EQ(map.classAt(0.61, 0.01, 1.0), FloorClass::kObstacle) << "a remembered hazard is never driven over";
  EXPECT_EQ(map.classAt(0.71, 0.21, 1.0), FloorClass::kBump);
  EXPECT_EQ(map.classAt(0.51, 0.01, 1.0), FloorClass::kFloor);
}

TEST(FloorMap, OdometryJumpsAndTimeGoingBackwardsClearTheMapAndSayWhy)
{
  HandGrid g;
  g.set(kX, kY, FloorClass::kObstacle);
  {
    FloorMap map(withoutFootprint());  // the jump lands the robot on the old obstacle's cell
    map.fuse(g.grid, Pose2D(), 0.0);
    Pose2D jumped;
    jumped.x_m = 1.0;  // 1 m in 0.1 s: 10 m/s
    const FuseResult r = map.fuse(g.grid, jumped, 0.1);
    EXPECT_TRUE(r.cleared);
    EXPECT_NE(r.clear_reason.find("jumped"), std::string::npos) << r.clear_reason;
    EXPECT_EQ(map.classAt(kX, kY, 0.1), FloorClass::kUnknown) << "the old obstacle is gone with the old map";
    EXPECT_EQ(map.classAt(1.0 + kX, kY, 0.1), FloorClass::kObstacle) << "the new frame is fused after the clear";
  }
  {
    FloorMap map;
    map.fuse(g.grid, Pose2D(), 10.0);
    Pose2D turned;
    turned.yaw_rad = 1.5;  // 1.5 rad in 0.1 s
    EXPECT_NE(map.fuse(g.grid, turned, 10.1).clear_reason.find("turned"), std::string::npos);
  }
  {
    FloorMap map;
    map.fuse(g.grid, Pose2D(), 10.0);
    EXPECT_FALSE(map.fuse(g.grid, Pose2D(), 9.8).cleared) << "a second camera's older frame (0.2 s) is fused";
    const FuseResult r = map.fuse(g.grid, Pose2D(), 2.0);  // a bag looping
    EXPECT_TRUE(r.cleared);
    EXPECT_NE(r.clear_reason.find("backwards"), std::string::npos) << r.clear_reason;
  }
  {
    FloorMap map;
    Pose2D pose;
    map.fuse(g.grid, pose, 0.0);
    for (int i = 1; i <= 30; ++i)  // 1 m/s, 0.5 rad/s: normal driving
    {
      pose.x_m = 0.033 * i;
      pose.yaw_rad = 0.0167 * i;
      EXPECT_FALSE(map.fuse(g.grid, pose, i / 30.0).cleared) << i;
    }
  }
}

TEST(FloorMap, CellsHiddenBehindAnObstacleInViewLoseTheirFloor)
{
  FloorMap map;
  HandGrid g;
  map.fuse(g.grid, Pose2D(), 0.0);
  map.fuse(g.grid, Pose2D(), 0.1);
  ASSERT_EQ(map.classAt(1.21, 0.01, 0.1), FloorClass::kFloor);
  // Something stands at x 0.8..0.82 now, hiding the floor behind it (no returns there this frame).
  g.fill(FloorClass::kUnknown);
  for (double y = -0.1; y <= 0.1; y += 0.02)
    g.set(0.81, y + 0.001, FloorClass::kObstacle);
  map.fuse(g.grid, Pose2D(), 0.2);
  EXPECT_EQ(map.classAt(0.81, 0.01, 0.2), FloorClass::kObstacle);
  EXPECT_EQ(map.classAt(1.21, 0.01, 0.2), FloorClass::kUnknown) << "hidden behind it: it may stand there";
  EXPECT_EQ(map.classAt(1.21, 0.41, 0.2), FloorClass::kFloor) << "beside its shadow: kept";
  EXPECT_EQ(map.classAt(0.61, 0.01, 0.2), FloorClass::kFloor) << "in front of it: kept";
  // Occlusion off: hidden cells keep their state.
  FloorMapParams p;
  p.occlusion_shadow_m = 0.0;
  FloorMap keep(p);
  HandGrid h;
  keep.fuse(h.grid, Pose2D(), 0.0);
  keep.fuse(h.grid, Pose2D(), 0.1);
  keep.fuse(g.grid, Pose2D(), 0.2);
  EXPECT_EQ(keep.classAt(1.21, 0.01, 0.2), FloorClass::kFloor);
}

TEST(FloorMap, ClearForgetsEverything)
{
  FloorMap map;
  HandGrid g;
  map.fuse(g.grid, Pose2D(), 0.0);
  map.fuse(g.grid, Pose2D(), 0.1);
  EXPECT_EQ(map.classAt(kX, kY, 0.1), FloorClass::kFloor);
  map.clear();
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(map.classAt(kX, kY, 0.0), FloorClass::kUnknown);
}

TEST(FloorMap, ObservationFromBareLayers)
{
  // A grid without point counts, noise or heights (e.g. a message with the class layer only) fuses at full weight.
  HandGrid g;
  GridObservation obs;
  obs.geometry = g.grid.geometry;
  EXPECT_NE(obs.validate(), "");
  obs.classes = g.grid.layers[layers::kClass].data();
  EXPECT_EQ(obs.validate(), "");
  FloorMap map;
  map.fuse(obs, Pose2D(), 0.0);
  map.fuse(obs, Pose2D(), 0.1);
  EXPECT_EQ(map.classAt(kX, kY, 0.1), FloorClass::kFloor);
  GridObservation none;
  EXPECT_THROW(map.fuse(none, Pose2D(), 0.1), std::invalid_argument);
}

TEST(FloorMap, ForgetDrivableNearTheRobotLeavesHazardsAndFartherFloor)
{
  FloorMap map;  // the default footprint: the cells under the robot are driven-over floor
  HandGrid g;
  g.set(0.81, kY, FloorClass::kObstacle);
  map.fuse(g.grid, Pose2D(), 0.0);
  map.fuse(g.grid, Pose2D(), 0.1);
  ASSERT_EQ(map.classAt(0.61, kY, 0.1), FloorClass::kFloor);
  ASSERT_EQ(map.classAt(0.01, kY, 0.1), FloorClass::kFloor);  // under the robot
  ASSERT_EQ(map.classAt(0.81, kY, 0.1), FloorClass::kObstacle);
  ASSERT_EQ(map.classAt(1.41, kY, 0.1), FloorClass::kFloor);

  EXPECT_GT(map.forgetDrivable(0.0, 0.0, 1.0), 0);
  EXPECT_EQ(map.classAt(0.61, kY, 0.1), FloorClass::kUnknown);
  EXPECT_EQ(map.classAt(0.99, kY, 0.1), FloorClass::kUnknown);  // centre 0.99 m away: within
  EXPECT_EQ(map.classAt(0.01, kY, 0.1), FloorClass::kUnknown);
  EXPECT_EQ(map.classAt(0.81, kY, 0.1), FloorClass::kObstacle) << "a hazard is never forgotten";
  EXPECT_EQ(map.classAt(1.41, kY, 0.1), FloorClass::kFloor) << "beyond the radius";
  EXPECT_EQ(map.forgetDrivable(0.0, 0.0, 1.0), 0) << "nothing left to forget";

  // Seen again, a forgotten cell needs its evidence anew: one confident frame is not two.
  g.set(0.81, kY, FloorClass::kFloor);
  map.fuse(g.grid, Pose2D(), 0.2);
  EXPECT_EQ(map.classAt(0.61, kY, 0.2), FloorClass::kUnknown);
  EXPECT_EQ(map.classAt(0.81, kY, 0.2), FloorClass::kObstacle) << "one floor frame does not clear a hazard";
  map.fuse(g.grid, Pose2D(), 0.3);
  EXPECT_EQ(map.classAt(0.61, kY, 0.3), FloorClass::kFloor);
}

TEST(FloorMap, ForgetDrivableEverywhereKeepsHazardsAndRampsGoToo)
{
  FloorMap map(withoutFootprint());
  HandGrid g;
  g.fill(FloorClass::kRamp);
  g.set(kX, kY, FloorClass::kObstacle);
  g.set(1.31, kY, FloorClass::kBump);
  for (int i = 0; i < 3; ++i)
    map.fuse(g.grid, Pose2D(), 0.1 * i);
  ASSERT_EQ(map.classAt(0.61, kY, 0.2), FloorClass::kRamp);
  ASSERT_EQ(map.classAt(1.31, kY, 0.2), FloorClass::kBump);
  EXPECT_GT(map.forgetDrivable(), 0);
  FusedGrid out;
  map.snapshot(0.2, out);
  EXPECT_EQ(out.class_counts[static_cast<int>(FloorClass::kFloor)], 0);
  EXPECT_EQ(out.class_counts[static_cast<int>(FloorClass::kRamp)], 0);
  EXPECT_EQ(out.class_counts[static_cast<int>(FloorClass::kBump)], 0);
  EXPECT_EQ(out.class_counts[static_cast<int>(FloorClass::kObstacle)], 1);
  EXPECT_EQ(map.classAt(kX, kY, 0.2), FloorClass::kObstacle);
  FloorMap empty;
  EXPECT_EQ(empty.forgetDrivable(0.0, 0.0, 5.0), 0);
}

}  // namespace
}  // namespace floor_features
