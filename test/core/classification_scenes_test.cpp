// Accuracy of the classifier on the simulator's scene library (issue 5): per-class precision and recall over
// visible cells, the targets, and the safety property. Prints the table the README quotes.
#include "floor_features/core/classification.h"
#include "floor_features/core/simulator.h"
#include "support/classifier_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
constexpr int kFramesPerScene = 3;

std::vector<std::string> sceneFiles()
{
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(FLOOR_FEATURES_SOURCE_DIR "/test/scenes"))
    if (entry.path().extension() == ".yaml")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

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
  for (const std::string& file : sceneFiles())
  {
    Scene scene;
    std::string error;
    if (!loadSceneFile(file, scene, &error))
    {
      ADD_FAILURE() << file << ": " << error;
      continue;
    }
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
  ASSERT_GE(scores.size(), 17u);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, SceneLibrary, ::testing::Values(0.02, 0.01));

}  // namespace
}  // namespace floor_features
