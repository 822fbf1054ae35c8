// Accuracy of the classifier on the simulator's scene library (issue 5): per-class precision and recall over
// visible cells, the targets, and the safety property. Prints the table the README quotes.
#include "floor_features/core/classification.h"
#include "floor_features/core/simulator.h"
#include "support/classifier_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
constexpr int kFramesPerScene = 3;

void add(test::SceneScore& total, const test::SceneScore& s)
{
  total.visible += s.visible;
  for (int k = 0; k < kNumFloorClasses; ++k)
  {
    total.classes[k].truth += s.classes[k].truth;
    total.classes[k].predicted += s.classes[k].predicted;
    total.classes[k].hit += s.classes[k].hit;
  }
  total.floor_within_3m += s.floor_within_3m;
  total.floor_within_3m_hit += s.floor_within_3m_hit;
  total.truth_bump_as_obstacle += s.truth_bump_as_obstacle;
  total.bump_truth_near_hit += s.bump_truth_near_hit;
  total.bump_predicted_near_hit += s.bump_predicted_near_hit;
  total.truth_obstacle_as_floor += s.truth_obstacle_as_floor;
  total.false_obstacle_on_floor += s.false_obstacle_on_floor;
  total.reachable_obstacle_core += s.reachable_obstacle_core;
  total.reachable_obstacle_fringe += s.reachable_obstacle_fringe;
  total.classify_ms = std::max(total.classify_ms, s.classify_ms);
}

/// Scores of every library scene at one resolution, frames 0..kFramesPerScene-1 summed.
std::map<std::string, test::SceneScore> scoreLibrary(double resolution_m)
{
  std::map<std::string, test::SceneScore> scores;
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  FloorClassifier classifier(params);
  for (Scene& scene : test::loadSceneLibrary(FLOOR_FEATURES_SOURCE_DIR "/test/scenes"))
  {
    // Without an IMU the classifier measures slopes against the floor it stands on (thesis figs. 61, 62).
    scene.truth.slope_relative_to_robot = true;
    test::SceneScore total;
    total.scene = scene.name;
    SimulatedFrame frame;
    for (int f = 0; f < kFramesPerScene; ++f)
    {
      renderFrame(scene, frame, static_cast<std::uint64_t>(f));
      const GroundTruthGrid truth = groundTruthGrid(scene, params.grid, frame);
      const ClassifiedGrid& grid = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
      add(total, test::scoreGrid(grid, truth));
    }
    scores[scene.name] = total;
  }
  return scores;
}

void printTable(const char* title, const std::map<std::string, test::SceneScore>& scores)
{
  std::printf("\n%s\n%s\n", title, test::scoreTableHeader().c_str());
  for (const auto& entry : scores)
    std::printf("%s\n", test::scoreTableRow(entry.second).c_str());
  std::fflush(stdout);
}

class SceneLibrary : public ::testing::TestWithParam<double>
{
};

TEST_P(SceneLibrary, MeetsTheTargets)
{
  const double resolution = GetParam();
  const auto scores = scoreLibrary(resolution);
  char title[96];
  std::snprintf(title, sizeof title, "Scene library, %.0f cm cells, %d frames each (cells summed):", resolution * 100,
                kFramesPerScene);
  printTable(title, scores);
  ASSERT_GE(scores.size(), 18u);
  if (resolution != 0.02)
  {
    // The targets hold for the default cells; 1 cm is printed for comparison (see the README note). Safety
    // holds at 1 cm too (measured: 0 core cells in every scene), and a cable's shadow, 3-4 fine cells long,
    // is not a drop edge (measured: 111 of the 19,758 bump cells of 3 frames obstacle, 0.6 %; 514 before
    // markDropEdges took the shadow of a bump at the edge into account).
    for (const auto& entry : scores)
      EXPECT_LE(entry.second.reachable_obstacle_core, 1) << entry.first;
    const test::SceneScore& cables = scores.at("cables_and_bumps");
    EXPECT_LE(cables.truth_bump_as_obstacle, 0.01 * cables.classes[3].truth);
    return;
  }
  for (const auto& entry : scores)
  {
    const test::SceneScore& s = entry.second;
    const std::string& name = entry.first;
    const bool has_ramp = s.classes[2].truth > 1000;
    // Safety: no obstacle, hole or drop reachable through drivable cells. Measured: none in any scene but
    // one cell in three frames on the 12 deg ramp (its foot, where the truth's edge and ours fall in
    // neighbouring cells); the "fringe" counts reachable cells beside a truth edge (one-cell placement).
    EXPECT_LE(s.reachable_obstacle_core, 1) << name;
    // Bumps are never obstacles, but for a cable lying within drop_edge_margin_m of a drop (cable_at_drop):
    // the drop's margin covers it, as it should.
    if (name.find("drop") == std::string::npos)
    {
      EXPECT_EQ(s.truth_bump_as_obstacle, 0) << name;
    }
    // Floor recall within 3 m. Measured 0.96-1.00 (ramp scenes 0.964-0.987 since peelRampBorders moves the
    // blurred floor-ramp border back to the foot; 0.89-0.94 before). Before a ramp too steep to take the
    // blurred band stays obstacle, on the safe side: 0.885 there.
    EXPECT_GE(s.floorRecall3m(), name == "ramp_too_steep" ? 0.85 : 0.95) << name;
    if (has_ramp)
    {
      EXPECT_GE(s.classes[2].recall(), 0.8) << name;  // 1:12 or steeper (fig59-62: 6 deg)
    }
  }
  // Objects 1-2.5 cm tall are bumps, cell by cell against the truth (which also marks the cells beside their
  // edges, see test/scenes/README.md; the table also prints the recall with one cell of tolerance). Measured:
  // the thesis's scenes (a 2 cm box and a 12 mm power cord within 2 m) 0.87-0.99; cables_and_bumps (two
  // cables and a 2 cm mat at 2.3-2.9 m) 1.00 and mats (15 and 22 mm mats turned against the rays, from a
  // lower camera) 1.00, since a mat's far edge, in its own shadow, no longer lets its top join the floor.
  for (const char* name : { "fig54_box_cord", "fig55_four_objects", "cables_and_bumps", "mats" })
  {
    const test::SceneScore& s = scores.at(name);
    EXPECT_GE(s.classes[3].recall(), 0.80) << name;
    EXPECT_GE(s.classes[3].precision(), 0.5) << name;  // measured 0.62-0.91 (the margin around each bump)
  }
  // And no bumps where there is nothing: under 1 % of the cells of plain floor and of the 5 mm sill's scene.
  for (const char* name : { "level_floor", "door_sill_5mm" })
    EXPECT_LT(scores.at(name).classes[3].predicted, 0.01 * scores.at(name).visible) << name;
  const test::SceneScore& level = scores.at("level_floor");
  EXPECT_LE(level.classes[4].predicted, 0.005 * level.visible);  // false obstacles on plain floor
  const test::SceneScore& sill = scores.at("door_sill_5mm");
  EXPECT_LE(sill.classes[4].predicted, 0.005 * sill.visible);
  const test::SceneScore& foot = scores.at("foot_30mm");
  EXPECT_GE(foot.classes[4].recall(), 0.95);                              // found ...
  EXPECT_LE(foot.truth_obstacle_as_floor, 0.01 * foot.classes[4].truth);  // ... and (but for a rim cell) never floor
  EXPECT_GE(scores.at("ramp_too_steep").classes[4].recall(), 0.95);       // a 12 deg ramp is an obstacle
}

INSTANTIATE_TEST_SUITE_P(Resolutions, SceneLibrary, ::testing::Values(0.02, 0.01));

// The sill itself, cell by cell: 5 mm is floor.
TEST(SceneLibraryCells, DoorSillStaysFloor)
{
  Scene scene;
  std::string error;
  ASSERT_TRUE(loadSceneFile(FLOOR_FEATURES_SOURCE_DIR "/test/scenes/door_sill_5mm.yaml", scene, &error)) << error;
  FloorClassifier classifier;
  SimulatedFrame frame;
  for (int f = 0; f < kFramesPerScene; ++f)
  {
    renderFrame(scene, frame, static_cast<std::uint64_t>(f));
    const ClassifiedGrid& grid = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
    int cells = 0, floor = 0;
    for (double x = 1.54; x <= 1.66; x += 0.02)
      for (double y = -0.58; y <= 0.58; y += 0.02)
      {
        int r = 0, c = 0;
        ASSERT_TRUE(grid.geometry.cellOf(x, y, r, c));
        ++cells;
        floor += grid.classes(r, c) == static_cast<std::uint8_t>(FloorClass::kFloor) ? 1 : 0;
      }
    EXPECT_GE(floor, 0.98 * cells) << "frame " << f;
  }
}

}  // namespace
}  // namespace floor_features
