// Scores a classified grid against the simulator's ground truth: per-class precision and recall over visible
// cells, and the safety property (no obstacle, hole or drop reachable from the robot through drivable cells).
#pragma once

#include "floor_features/classifier/classifier.h"
#include "floor_features/sim/simulator.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace floor_features
{
namespace test
{
struct ClassScore
{
  int truth = 0;      ///< visible cells of this class in the truth
  int predicted = 0;  ///< visible cells predicted as this class
  int hit = 0;        ///< both
  double precision() const { return predicted > 0 ? static_cast<double>(hit) / predicted : 1.0; }
  double recall() const { return truth > 0 ? static_cast<double>(hit) / truth : 1.0; }
};

struct SceneScore
{
  std::string scene;
  int visible = 0;
  std::array<ClassScore, kNumFloorClasses> classes {};
  int floor_within_3m = 0;  ///< visible truth floor cells within 3 m of the robot
  int floor_within_3m_hit = 0;
  std::array<ClassScore, kNumFloorClasses> within_3m {};  ///< every class, visible cells within 3 m of the robot
  int truth_bump_as_obstacle = 0;                         ///< visible truth bumps predicted obstacle
  /// The truth marks every cell an object's edge touches, plus a 5 mm ring: a cell beside the object is bump
  /// too (simulator README, Ground truth). For the bump class, also with one cell of tolerance: truth bumps
  /// with a predicted bump among their 8 neighbours or in the cell / predicted bumps with a truth bump there.
  int bump_truth_near_hit = 0;
  int bump_predicted_near_hit = 0;
  int truth_obstacle_as_floor = 0;  ///< visible truth obstacles predicted floor
  int false_obstacle_on_floor = 0;  ///< visible truth floor cells predicted obstacle
  /// Safety: drivable cells reached from the robot that are truth obstacles, in the obstacle's interior
  /// (every 8-neighbour an obstacle too: beyond any one-cell edge placement error) / anywhere.
  int reachable_obstacle_core = 0;
  int reachable_obstacle_fringe = 0;
  int worst_frame_reachable_core = 0;  ///< the most core cells reachable in one frame (summed scores: their max)
  double falseObstacleRate() const
  {
    return classes[1].truth > 0 ? static_cast<double>(false_obstacle_on_floor) / classes[1].truth : 0.0;
  }
  double classify_ms = 0.0;
  double bumpRecallTolerant() const
  {
    return classes[3].truth > 0 ? static_cast<double>(bump_truth_near_hit) / classes[3].truth : 1.0;
  }
  double bumpPrecisionTolerant() const
  {
    return classes[3].predicted > 0 ? static_cast<double>(bump_predicted_near_hit) / classes[3].predicted : 1.0;
  }
  double floorRecall3m() const
  {
    return floor_within_3m > 0 ? static_cast<double>(floor_within_3m_hit) / floor_within_3m : 1.0;
  }
};

/// The cells of a rows x cols grid (column-major indices) reached from `seeds` through 4-neighbours that `pass`
/// (the seeds are taken as given): what a robot could drive to from there.
std::vector<char> floodFill(int rows, int cols, const std::vector<int>& seeds, const std::function<bool(int)>& pass);

/// The cells of `grid` a robot could drive to (column-major): drivable cells (floor, ramp, bump) connected to the
/// drivable cells just in front of it, across its width.
std::vector<char> reachableCells(const ClassifiedGrid& grid);

/// Scores `grid` against `truth` (same geometry). `truth` classes are GroundTruthGrid::classes.
SceneScore scoreGrid(const ClassifiedGrid& grid, const GroundTruthGrid& truth);
/// Adds the scores of another frame to `total` (counts summed; the worst frame's reachable core and the slowest
/// frame's time kept).
void addScore(SceneScore& total, const SceneScore& s);

/// The scenes of a folder of the library (its *.yaml, by file name); a scene that does not load is a test failure.
std::vector<Scene> loadSceneLibrary(const std::string& dir);

/// One markdown table row / the header for SceneScore.
std::string scoreTableHeader();
std::string scoreTableRow(const SceneScore& score);

}  // namespace test
}  // namespace floor_features
