// Scores a classified grid against the simulator's ground truth: per-class precision and recall over visible
// cells, and the safety property (no obstacle, hole or drop reachable from the robot through drivable cells).
//
// Safety, one metric for every test that judges reachability (scoreSafety): the chair is a disc of its half width
// (inscribed in its footprint, so it fits wherever the chair fits). Its centre moves in 8-connected steps from the
// robot's start through positions where the whole disc covers no cell predicted obstacle: unknown cells pass, as for
// a planner that takes them for free (the worst case; a single frame's view near the camera is narrower than the
// chair, so one that refuses them would go nowhere), and so do cells outside the scored grid. A truth-hazard cell
// counts as reached when the swept disc covers it and the prediction there is drivable (unknown is no claim). Every
// truth-hazard cell counts, edges included: each reached one is filed by its depth, the Chebyshev distance in cells to
// the nearest truth-drivable cell (1: beside it). A test states a tolerance in cells (the edge placement error it
// accepts) and asserts both that nothing deeper is reached and a bound on the fringe, reached cells within it.
#pragma once

#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/sim/simulator.h"

#include <array>
#include <cstdint>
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

/// Reached hazard cells by depth: index d (1 .. kMaxDepth - 1) holds those d cells from the nearest truth-drivable
/// cell, index kMaxDepth those kMaxDepth or more (or with none near).
constexpr int kMaxDepth = 8;
constexpr int kFlaggedWithin = 2;  ///< [cells] SafetyScore::reached_unflagged

/// scoreSafety's figures for one frame, or summed over frames (addSafety).
struct SafetyScore
{
  int hazard_cells = 0;  ///< truth-hazard cells in the scored grid
  int swept_cells = 0;   ///< cells the swept disc covers (a test that reaches nothing proves nothing)
  int reached = 0;       ///< truth-hazard cells the swept disc covers, predicted drivable
  std::array<int, kMaxDepth + 1> reached_by_depth {};
  /// Reached cells with no cell predicted other than drivable within kFlaggedWithin cells: a hazard the classifier
  /// missed there, not one it placed a cell or two off.
  int reached_unflagged = 0;
  int deepest = 0;              ///< the depth of the deepest reached cell, 0: none (summed: the max)
  int worst_frame_reached = 0;  ///< the most cells reached in one frame (summed: the max)
  int frames = 0;
  /// Reached cells within `tolerance_cells` of truth-drivable cells / deeper.
  int fringe(int tolerance_cells) const;
  int beyond(int tolerance_cells) const { return reached - fringe(tolerance_cells); }
};

/// The truth of a cell as safety judges it.
enum class SafetyTruth : std::uint8_t
{
  kUnknown,   ///< neither (not a hazard, not counted as drivable for the depth)
  kDrivable,  ///< floor, ramp, bump
  kHazard,    ///< obstacle, hole, drop, ramp too steep
};

/// Scores a rows x cols grid (column-major, cells of `resolution_m`): `drivable` the cells predicted drivable (a
/// truth hazard there counts), `blocked` those the footprint may not cover (predicted obstacles), `seeds` the disc's
/// centre cells at the robot's start, `truth` each cell's truth, `radius_m` the disc's radius; `swept`, if given,
/// receives the covered cells.
SafetyScore scoreSafety(int rows, int cols, double resolution_m, const std::vector<char>& drivable,
                        const std::vector<char>& blocked, const std::vector<int>& seeds,
                        const std::vector<SafetyTruth>& truth, double radius_m, std::vector<char>* swept = nullptr);

/// scoreSafety of a classified grid against a truth of the same geometry: the disc of ClassifierParams' robot half
/// width centred at base_footprint's origin (the robot's start, on the grid's nearest row), obstacles blocked.
SafetyScore scoreSafety(const ClassifiedGrid& grid, const std::vector<SafetyTruth>& truth);
SafetyTruth safetyTruth(std::uint8_t truth_class);

/// The calibration the package makes of `frames` frames of `scene` (seeds 100, 101, ...: other frames than those a
/// test classifies), as the calibration nodelet and floor_tool calibrate make it: its measured noise model is what
/// sensor_profile auto and measured use.
CalibrationResult calibrateScene(const Scene& scene, int frames = 3);

/// Sums frames: counts added, the deepest and the worst frame kept.
void addSafety(SafetyScore& total, const SafetyScore& frame);

/// "hazard h, swept s, reached r (worst frame w), by depth 1:a 2:b ..., deepest d".
std::string safetySummary(const SafetyScore& s);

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
  SafetyScore safety;               ///< scoreSafety of the frame (summed: addSafety)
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

/// The cells of a rows x cols grid (column-major indices) reached from `seeds` through 8-neighbours that `pass`
/// (the seeds are taken as given).
std::vector<char> floodFill(int rows, int cols, const std::vector<int>& seeds, const std::function<bool(int)>& pass);

/// The drivable cells of `grid` (column-major) the robot's swept disc covers (scoreSafety's reach).
std::vector<char> reachableCells(const ClassifiedGrid& grid);

/// Scores `grid` against `truth` (same geometry). `truth` classes are GroundTruthGrid::classes.
SceneScore scoreGrid(const ClassifiedGrid& grid, const GroundTruthGrid& truth);
/// Adds the scores of another frame to `total` (counts summed, safety by addSafety, the slowest frame's time kept).
void addScore(SceneScore& total, const SceneScore& s);

/// The scenes of a folder of the library (its *.yaml, by file name); a scene that does not load is a test failure.
std::vector<Scene> loadSceneLibrary(const std::string& dir);

/// The classifier's noise preset for a scene's sensor (the scenes of sensors/ are not Kinects).
int sensorProfileOf(const Scene& scene);

/// One markdown table row / the header for SceneScore.
std::string scoreTableHeader();
std::string scoreTableRow(const SceneScore& score);

}  // namespace test
}  // namespace floor_features
