// The thesis's chapter-5 steps 2-5 on small analytic height maps: the hole fill, the short-range gradient and
// the floor-only mean against their literal oracles, and the long-range slope.
#include "floor_features/classifier/thesis_steps.h"
#include "floor_features/common/types.h"
#include "support/classifier_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace floor_features
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::uint8_t id(FloorClass c)
{
  return static_cast<std::uint8_t>(c);
}

// ------------------------------------------------------------------------------------------------
// Step 2: isolated-hole fill (thesis figure 46).

TEST(HoleFill, FourNeighboursGiveTheirMean)
{
  Eigen::MatrixXf m = Eigen::MatrixXf::Constant(5, 5, kNaN);
  m(1, 2) = 1.0f;  // up
  m(3, 2) = 2.0f;  // down
  m(2, 1) = 3.0f;  // left
  m(2, 3) = 6.0f;  // right
  Eigen::MatrixXf filled;
  std::vector<int> scratch;
  classification::fillIsolatedHoles(m, 10, filled, scratch);
  EXPECT_FLOAT_EQ(filled(2, 2), 3.0f);
  // Corners of the plus have only two diagonal-ish neighbours, never a pair on one axis: unfilled.
  EXPECT_TRUE(std::isnan(filled(1, 1)));
  EXPECT_TRUE(std::isnan(filled(0, 0)));
}

TEST(HoleFill, VerticalOrHorizontalPair)
{
  Eigen::MatrixXf m = Eigen::MatrixXf::Constant(3, 3, kNaN);
  m(0, 1) = 1.0f;
  m(2, 1) = 3.0f;  // vertical pair only
  Eigen::MatrixXf filled;
  std::vector<int> scratch;
  classification::fillIsolatedHoles(m, 10, filled, scratch);
  EXPECT_FLOAT_EQ(filled(1, 1), 2.0f);

  Eigen::MatrixXf h = Eigen::MatrixXf::Constant(3, 3, kNaN);
  h(1, 0) = 4.0f;
  h(1, 2) = 8.0f;  // horizontal pair only
  classification::fillIsolatedHoles(h, 10, filled, scratch);
  EXPECT_FLOAT_EQ(filled(1, 1), 6.0f);
}

TEST(HoleFill, LargerHolesStayEmpty)
{
  // Figure 46 right: a 2x2 hole in data; no cell has a pair of opposite neighbours with data.
  Eigen::MatrixXf m = Eigen::MatrixXf::Constant(6, 6, 0.5f);
  m.block(2, 2, 2, 2).setConstant(kNaN);
  Eigen::MatrixXf filled;
  std::vector<int> scratch;
  EXPECT_EQ(classification::fillIsolatedHoles(m, 10, filled, scratch), 0);
  EXPECT_TRUE(std::isnan(filled(2, 2)) && std::isnan(filled(3, 3)));
  // A one-cell-wide slot is filled across its width (both neighbours of every cell have data).
  Eigen::MatrixXf slot = Eigen::MatrixXf::Constant(6, 6, 0.5f);
  slot.block(1, 3, 4, 1).setConstant(kNaN);
  EXPECT_EQ(classification::fillIsolatedHoles(slot, 10, filled, scratch), 4);
  EXPECT_TRUE(filled.allFinite());
}

TEST(HoleFill, IteratesUntilNothingChanges)
{
  // A diagonal staircase of holes: each fill enables the next.
  Eigen::MatrixXf m = Eigen::MatrixXf::Constant(5, 5, 1.0f);
  m(1, 1) = kNaN;
  m(1, 2) = kNaN;
  m(2, 2) = kNaN;
  m(2, 3) = kNaN;
  // (1,1): left/right = 1 / NaN; up/down = 1 / 1  -> filled in iteration 1 ... check against the oracle.
  Eigen::MatrixXf filled;
  std::vector<int> scratch;
  classification::fillIsolatedHoles(m, 10, filled, scratch);
  const Eigen::MatrixXf expected = test::referenceFill(m, 10);
  EXPECT_TRUE(filled.allFinite());
  EXPECT_TRUE(filled.isApprox(expected));
  // One iteration only: the cells that need a filled neighbour stay empty.
  classification::fillIsolatedHoles(m, 1, filled, scratch);
  EXPECT_FALSE(filled.allFinite());
}

TEST(HoleFill, AgreesWithTheLiteralOracleOnRandomMaps)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> height(-0.05f, 0.05f);
  std::bernoulli_distribution empty(0.35);
  Eigen::MatrixXf filled;
  std::vector<int> scratch;
  for (int trial = 0; trial < 20; ++trial)
  {
    Eigen::MatrixXf m(23, 17);
    for (int i = 0; i < m.size(); ++i)
      m.data()[i] = empty(rng) ? kNaN : height(rng);
    classification::fillIsolatedHoles(m, 10, filled, scratch);
    const Eigen::MatrixXf expected = test::referenceFill(m, 10);
    for (int i = 0; i < m.size(); ++i)
    {
      const float a = filled.data()[i], b = expected.data()[i];
      ASSERT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << "trial " << trial << " cell " << i;
    }
  }
}

// ------------------------------------------------------------------------------------------------
// Step 3: short-range gradient.

TEST(ShortRangeGradient, FormulaValues)
{
  Eigen::MatrixXf m(3, 3);
  m << 0.0f, 0.010f, 0.0f,     //
      0.002f, 0.005f, 0.001f,  //
      0.0f, 0.004f, 0.0f;
  Eigen::MatrixXf g;
  classification::shortRangeGradient(m, g);
  // Centre: dx1 = |0.005-0.010|, dx2 = |0.005-0.004|, dy1 = |0.005-0.002|, dy2 = |0.005-0.001|.
  const float sx = 0.005f + 0.001f, sy = 0.003f + 0.004f;
  EXPECT_NEAR(g(1, 1), std::sqrt(sx * sx + sy * sy), 1e-7);
  // A neighbour without data contributes nothing.
  m(0, 1) = kNaN;
  classification::shortRangeGradient(m, g);
  EXPECT_NEAR(g(1, 1), std::sqrt(0.001f * 0.001f + sy * sy), 1e-7);
  EXPECT_TRUE(std::isnan(g(0, 1)));
  const Eigen::MatrixXf reference = test::referenceGradient(m);
  for (int i = 0; i < m.size(); ++i)
    EXPECT_TRUE((std::isnan(g.data()[i]) && std::isnan(reference.data()[i])) || g.data()[i] == reference.data()[i]);
}

TEST(ShortRangeGradient, StepReadsItsHeightThinObjectTwice)
{
  // A sharp step of h between cells: gradient h on both sides. A one-cell cord: 2h on it, and localStep h.
  Eigen::MatrixXf step = Eigen::MatrixXf::Zero(5, 5);
  step.bottomRows(2).setConstant(0.03f);
  Eigen::MatrixXf g, s;
  classification::shortRangeGradient(step, g);
  EXPECT_NEAR(g(2, 2), 0.03f, 1e-6);
  EXPECT_NEAR(g(3, 2), 0.03f, 1e-6);
  EXPECT_NEAR(g(0, 2), 0.0f, 1e-6);
  Eigen::MatrixXf cord = Eigen::MatrixXf::Zero(5, 5);
  cord.row(2).setConstant(0.02f);
  classification::shortRangeGradient(cord, g);
  classification::localStep(cord, s);
  EXPECT_NEAR(g(2, 2), 0.04f, 1e-6);
  EXPECT_NEAR(s(2, 2), 0.02f, 1e-6);
}

// ------------------------------------------------------------------------------------------------
// Step 4: floor-only mean with the figure-51 mask.

TEST(FloorOnlyMean, Figure51ObstacleEdgeCutsTheWindow)
{
  // 7x7 window around the centre; an obstacle edge runs down column 4, and the cells beyond it are at
  // another height: only the centre's side is averaged. Bumps and unknown cells are ignored.
  const int n = 9;
  Eigen::MatrixXf h = Eigen::MatrixXf::Constant(n, n, 0.0f);
  ClassMatrix cls = ClassMatrix::Constant(n, n, id(FloorClass::kFloor));
  for (int r = 0; r < n; ++r)
  {
    cls(r, 5) = id(FloorClass::kObstacle);
    h(r, 5) = 0.2f;
    for (int c = 6; c < n; ++c)
      h(r, c) = 0.1f;  // the other side: a box top
  }
  // A bump (lets paths through, never averaged) and a cell without data, at corners of the window so that
  // they shadow nothing.
  h(1, 1) = 0.05f;
  cls(1, 1) = id(FloorClass::kBump);
  h(7, 1) = kNaN;
  cls(7, 1) = id(FloorClass::kUnknown);
  h(3, 3) = 0.004f;  // one floor cell off zero, to see the averaging
  Eigen::MatrixXf smooth;
  classification::SmoothingScratch scratch;
  classification::floorOnlyMean(h, cls, 3, false, smooth, scratch);
  // Window of (4,4): rows 1..7, cols 1..7 -> its side is cols 1..4: 7*4 = 28 cells minus bump minus unknown.
  EXPECT_NEAR(smooth(4, 4), 0.004f / 26.0f, 1e-7);
  EXPECT_NEAR(smooth(4, 7), 0.1f, 1e-7);  // the box top averages only itself
  EXPECT_TRUE(std::isnan(smooth(4, 5)));  // obstacle
  EXPECT_TRUE(std::isnan(smooth(1, 1)));  // bump
  const Eigen::MatrixXf literal = test::referenceFloorOnlyMean(h, cls, 3, test::MaskRule::kWindowFloodFill);
  EXPECT_NEAR(literal(4, 4), smooth(4, 4), 1e-7);
}

TEST(FloorOnlyMean, AgreesWithTheOracleCellForCell)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> height(0.0f, 0.02f);
  std::uniform_int_distribution<int> kind(0, 19);
  Eigen::MatrixXf smooth;
  classification::SmoothingScratch scratch;
  int window_only_differences = 0;
  for (int trial = 0; trial < 10; ++trial)
  {
    Eigen::MatrixXf h(31, 26);
    ClassMatrix cls(31, 26);
    for (int i = 0; i < h.size(); ++i)
    {
      const int k = kind(rng);
      h.data()[i] = k == 0 ? kNaN : height(rng);
      cls.data()[i] = k == 0   ? id(FloorClass::kUnknown)
                      : k <= 3 ? id(FloorClass::kObstacle)
                      : k == 4 ? id(FloorClass::kBump)
                               : id(FloorClass::kFloor);
    }
    const bool bumps_cut = trial % 2 == 1;
    classification::floorOnlyMean(h, cls, 4, bumps_cut, smooth, scratch);
    const Eigen::MatrixXf expected = test::referenceFloorOnlyMean(h, cls, 4, test::MaskRule::kTwoLegPaths, bumps_cut);
    const Eigen::MatrixXf literal = test::referenceFloorOnlyMean(h, cls, 4, test::MaskRule::kWindowFloodFill);
    for (int i = 0; i < h.size(); ++i)
    {
      const float a = smooth.data()[i], b = expected.data()[i];
      ASSERT_TRUE((std::isnan(a) && std::isnan(b)) || std::fabs(a - b) < 1e-6f) << "trial " << trial << " cell " << i;
      if (std::isfinite(a) && std::fabs(a - literal.data()[i]) > 1e-6f)
        ++window_only_differences;
    }
  }
  // Two-leg paths drop cells a free flood fill reaches around an obstacle: they differ on random clutter.
  EXPECT_GT(window_only_differences, 0);
}

TEST(FloorOnlyMean, TwoLegPathsFollowEdgesLikeTheWindowFloodFill)
{
  // A U-shaped obstacle, open at the top, and floor 1 cm higher outside its right arm: the centre inside
  // the U averages only the inside, as the literal window-confined flood fill does (a global connected
  // component would join the outside around the U's open end).
  const int n = 21;
  Eigen::MatrixXf h = Eigen::MatrixXf::Zero(n, n);
  ClassMatrix cls = ClassMatrix::Constant(n, n, id(FloorClass::kFloor));
  for (int r = 2; r <= 18; ++r)
  {
    cls(r, 8) = cls(r, 12) = id(FloorClass::kObstacle);
    h(r, 13) = 0.01f;
  }
  for (int c = 8; c <= 12; ++c)
    cls(18, c) = id(FloorClass::kObstacle);
  Eigen::MatrixXf smooth;
  classification::SmoothingScratch scratch;
  classification::floorOnlyMean(h, cls, 3, false, smooth, scratch);
  const Eigen::MatrixXf literal = test::referenceFloorOnlyMean(h, cls, 3, test::MaskRule::kWindowFloodFill);
  EXPECT_EQ(literal(14, 10), 0.0f);
  EXPECT_EQ(smooth(14, 10), 0.0f);
  // Outside the right arm: the 1 cm strip and the 0 floor beyond it, never the U's inside.
  EXPECT_NEAR(smooth(14, 13), literal(14, 13), 1e-7);
  // Behind a lone obstacle cell the flood goes around; the legs do not (fewer samples, same side).
  Eigen::MatrixXf flat = Eigen::MatrixXf::Zero(9, 9);
  ClassMatrix one = ClassMatrix::Constant(9, 9, id(FloorClass::kFloor));
  one(4, 5) = id(FloorClass::kObstacle);
  flat(4, 6) = 0.01f;  // right behind it, seen from (4, 4): dropped
  flat(3, 6) = 0.02f;  // beside that: x first, then y, goes past
  classification::floorOnlyMean(flat, one, 3, false, smooth, scratch);
  // 49 cells x 2 orders; x-then-y loses the obstacle's row beyond it (3 cells), y-then-x every column from
  // the obstacle's on (21 cells): (3,6) counts once.
  const double weights = 2.0 * 49 - 3 - 21;
  EXPECT_NEAR(smooth(4, 4), 0.02 / weights, 1e-9);
  EXPECT_NEAR(smooth(4, 4), test::referenceFloorOnlyMean(flat, one, 3, test::MaskRule::kTwoLegPaths)(4, 4), 1e-9);
}

// ------------------------------------------------------------------------------------------------
// Step 5: the long-range slope.

TEST(LongRangeSlope, PlaneSlopeAndDirection)
{
  Eigen::MatrixXf s(5, 5);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c)
      s(r, c) = 0.01f * (4 - r);  // rises toward +x (row 0) by 1 cm a 2 cm cell
  Eigen::MatrixXf slope, uphill;
  classification::longRangeSlope(s, 0.02, slope, &uphill);
  EXPECT_NEAR(slope(2, 2), std::atan(0.5), 1e-5);
  EXPECT_NEAR(uphill(2, 2), 0.0, 1e-6);
  EXPECT_NEAR(slope(0, 2), std::atan(0.5), 1e-5);  // first row falls back to the next one
}

}  // namespace
}  // namespace floor_features
