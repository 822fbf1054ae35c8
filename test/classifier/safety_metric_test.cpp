// The safety metric of the classifier and map tests (test/support/classifier_evaluation.h) on hand-made grids: the
// disc goes where it fits, covers what it sweeps, and every truth-hazard cell it covers counts, filed by depth.
#include "support/classifier_evaluation.h"

#include <gtest/gtest.h>

#include <vector>

namespace floor_features
{
namespace
{
constexpr int kRows = 60, kCols = 60;
constexpr double kRes = 0.02, kRadius = 0.1;  // a disc of 5 cells

struct Grid
{
  std::vector<char> drivable = std::vector<char>(kRows * kCols, 1);
  std::vector<char> blocked = std::vector<char>(kRows * kCols, 0);
  std::vector<test::SafetyTruth> truth = std::vector<test::SafetyTruth>(kRows * kCols, test::SafetyTruth::kDrivable);
  void set(int r, int c, bool drivable_cell, bool blocked_cell, test::SafetyTruth t)
  {
    drivable[r + c * kRows] = drivable_cell;
    blocked[r + c * kRows] = blocked_cell;
    truth[r + c * kRows] = t;
  }
  test::SafetyScore score(std::vector<char>* swept = nullptr) const
  {
    return test::scoreSafety(kRows, kCols, kRes, drivable, blocked, { 30 + 30 * kRows }, truth, kRadius, swept);
  }
};

TEST(SafetyMetric, AnOpenGridIsSweptWhole)
{
  const Grid g;
  const test::SafetyScore s = g.score();
  EXPECT_EQ(s.swept_cells, kRows * kCols);
  EXPECT_EQ(s.hazard_cells, 0);
  EXPECT_EQ(s.reached, 0);
}

TEST(SafetyMetric, EveryReachedHazardCellCountsByItsDepth)
{
  Grid g;
  // A hazard strip three cells wide (rows 10-12) read drivable: its edge rows are 1 from truth floor, its middle 2.
  for (int c = 0; c < kCols; ++c)
    for (int r = 10; r <= 12; ++r)
      g.set(r, c, true, false, test::SafetyTruth::kHazard);
  const test::SafetyScore s = g.score();
  EXPECT_EQ(s.hazard_cells, 3 * kCols);
  EXPECT_EQ(s.reached, 3 * kCols);
  EXPECT_EQ(s.reached_by_depth[1], 2 * kCols);
  EXPECT_EQ(s.reached_by_depth[2], kCols);
  EXPECT_EQ(s.deepest, 2);
  EXPECT_EQ(s.fringe(1), 2 * kCols);
  EXPECT_EQ(s.beyond(1), kCols);
  EXPECT_EQ(s.reached_unflagged, 3 * kCols);  // nothing predicted near it
}

TEST(SafetyMetric, AHazardReadObstacleOrUnknownIsNotReached)
{
  Grid g;
  for (int c = 0; c < kCols; ++c)
  {
    g.set(10, c, false, true, test::SafetyTruth::kHazard);   // found
    g.set(11, c, false, false, test::SafetyTruth::kHazard);  // unknown: no claim
  }
  const test::SafetyScore s = g.score();
  EXPECT_EQ(s.hazard_cells, 2 * kCols);
  EXPECT_EQ(s.reached, 0);
}

TEST(SafetyMetric, TheDiscDoesNotPassAGapNarrowerThanItself)
{
  Grid g;
  // A wall of obstacles across at row 20 with a gap of 7 cells (the disc is 11 across); beyond it a hazard read
  // drivable that a point robot would reach.
  for (int c = 0; c < kCols; ++c)
    if (c < 27 || c > 33)
      g.set(20, c, false, true, test::SafetyTruth::kHazard);
  g.set(5, 30, true, false, test::SafetyTruth::kHazard);
  std::vector<char> swept;
  const test::SafetyScore s = g.score(&swept);
  EXPECT_EQ(s.reached, 0);
  EXPECT_FALSE(swept[5 + 30 * kRows]);
  // The disc reaches into the gap as far as it fits: the cell in the gap's middle, 5 cells from the open side.
  EXPECT_TRUE(swept[21 + 30 * kRows]);
  // Widen the gap to 11 cells: a centre in the gap has every cell of its disc clear (no wall cell within 5 cells).
  for (int c = 25; c <= 35; ++c)
    g.set(20, c, true, false, test::SafetyTruth::kDrivable);
  EXPECT_EQ(g.score().reached, 1);
}

TEST(SafetyMetric, TheDiscsEdgeCoversWhatItTouches)
{
  Grid g;
  // An obstacle 6 cells ahead of the start on its row: the disc stops with its edge beside it and covers a hazard
  // cell read drivable between (it is within the radius of a centre it can take).
  g.set(30, 36, false, true, test::SafetyTruth::kHazard);
  g.set(30, 35, true, false, test::SafetyTruth::kHazard);
  const test::SafetyScore s = g.score();
  EXPECT_EQ(s.reached, 1);
  EXPECT_EQ(s.reached_by_depth[1], 1);
  EXPECT_EQ(s.reached_unflagged, 0);  // the obstacle beside it
}

}  // namespace
}  // namespace floor_features
