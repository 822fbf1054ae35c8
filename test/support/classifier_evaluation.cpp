#include "classifier_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace floor_features
{
namespace test
{
namespace
{
bool drivable(std::uint8_t c)
{
  return c == static_cast<std::uint8_t>(FloorClass::kFloor) || c == static_cast<std::uint8_t>(FloorClass::kRamp) ||
         c == static_cast<std::uint8_t>(FloorClass::kBump);
}
}  // namespace

std::vector<char> floodFill(int rows, int cols, const std::vector<int>& seeds, const std::function<bool(int)>& pass)
{
  std::vector<char> reached(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), 0);
  std::vector<int> queue;
  for (int i : seeds)
    if (!reached[static_cast<std::size_t>(i)])
    {
      reached[static_cast<std::size_t>(i)] = 1;
      queue.push_back(i);
    }
  for (std::size_t head = 0; head < queue.size(); ++head)
  {
    const int i = queue[head], r = i % rows, c = i / rows;
    const int next[4][2] = { { r - 1, c }, { r + 1, c }, { r, c - 1 }, { r, c + 1 } };
    for (const auto& n : next)
    {
      if (n[0] < 0 || n[1] < 0 || n[0] >= rows || n[1] >= cols)
        continue;
      const int j = n[0] + n[1] * rows;
      if (!reached[static_cast<std::size_t>(j)] && pass(j))
      {
        reached[static_cast<std::size_t>(j)] = 1;
        queue.push_back(j);
      }
    }
  }
  return reached;
}

std::vector<Scene> loadSceneLibrary(const std::string& dir)
{
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".yaml")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  std::vector<Scene> scenes;
  for (const std::string& file : files)
  {
    Scene scene;
    std::string error;
    if (loadSceneFile(file, scene, &error))
      scenes.push_back(scene);
    else
      ADD_FAILURE() << file << ": " << error;
  }
  return scenes;
}

std::vector<char> reachableCells(const ClassifiedGrid& grid)
{
  const GridGeometry& g = grid.geometry;
  const int rows = g.rows(), cols = g.cols();
  // Seeds: the drivable cells just in front of the robot, across its width.
  std::vector<int> seeds;
  int near_row = -1;
  for (int c = 0; c < cols; ++c)
    if (std::fabs(g.cellCenter(0, c).y()) <= 0.35)
      for (int r = rows - 1; r > near_row; --r)
        if (drivable(grid.classes(r, c)))
        {
          near_row = r;
          break;
        }
  if (near_row >= 0)
    for (int c = 0; c < cols; ++c)
      if (std::fabs(g.cellCenter(0, c).y()) <= 0.35)
        for (int r = std::max(0, near_row - 15); r <= near_row; ++r)
          if (drivable(grid.classes(r, c)))
            seeds.push_back(r + c * rows);
  return floodFill(rows, cols, seeds, [&](int j) { return drivable(grid.classes(j % rows, j / rows)); });
}

SceneScore scoreGrid(const ClassifiedGrid& grid, const GroundTruthGrid& truth)
{
  SceneScore s;
  const GridGeometry& g = grid.geometry;
  const int rows = g.rows(), cols = g.cols();
  const auto obstacle = static_cast<std::uint8_t>(FloorClass::kObstacle);
  const auto floor = static_cast<std::uint8_t>(FloorClass::kFloor);
  const auto bump = static_cast<std::uint8_t>(FloorClass::kBump);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      if (!truth.visible(r, c))
        continue;
      ++s.visible;
      const std::uint8_t t = truth.classes(r, c);
      const std::uint8_t p = grid.classes(r, c);
      ++s.classes[t].truth;
      ++s.classes[p].predicted;
      if (t == p)
        ++s.classes[t].hit;
      const Eigen::Vector2d centre = g.cellCenter(r, c);
      if (centre.norm() <= 3.0)
      {
        ++s.within_3m[t].truth;
        ++s.within_3m[p].predicted;
        s.within_3m[t].hit += t == p ? 1 : 0;
      }
      if (t == floor && centre.norm() <= 3.0)
      {
        ++s.floor_within_3m;
        s.floor_within_3m_hit += p == floor ? 1 : 0;
      }
      s.truth_bump_as_obstacle += (t == bump && p == obstacle) ? 1 : 0;
      s.truth_obstacle_as_floor += (t == obstacle && p == floor) ? 1 : 0;
      s.false_obstacle_on_floor += (t == floor && p == obstacle) ? 1 : 0;
    }

  // Bumps with one cell of tolerance (8-neighbourhood).
  auto near = [&](const ClassMatrix& m, int r, int c, bool visible_only)
  {
    for (int dc = -1; dc <= 1; ++dc)
      for (int dr = -1; dr <= 1; ++dr)
      {
        const int rr = r + dr, cc = c + dc;
        if (rr >= 0 && cc >= 0 && rr < rows && cc < cols && m(rr, cc) == bump &&
            (!visible_only || truth.visible(rr, cc)))
          return true;
      }
    return false;
  };
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      if (!truth.visible(r, c))
        continue;
      if (truth.classes(r, c) == bump && near(grid.classes, r, c, false))
        ++s.bump_truth_near_hit;
      if (grid.classes(r, c) == bump && near(truth.classes, r, c, true))
        ++s.bump_predicted_near_hit;
    }

  const std::vector<char> reached = reachableCells(grid);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      if (!reached[r + c * rows] || truth.classes(r, c) != obstacle)
        continue;
      ++s.reachable_obstacle_fringe;
      bool core = true;
      for (int dc = -1; dc <= 1 && core; ++dc)
        for (int dr = -1; dr <= 1 && core; ++dr)
        {
          const int rr = r + dr, cc = c + dc;
          if (rr >= 0 && cc >= 0 && rr < rows && cc < cols && truth.classes(rr, cc) != obstacle &&
              truth.classes(rr, cc) != static_cast<std::uint8_t>(FloorClass::kUnknown))
            core = false;
        }
      s.reachable_obstacle_core += core ? 1 : 0;
    }
  s.worst_frame_reachable_core = s.reachable_obstacle_core;
  s.classify_ms = grid.times.total_ms;
  return s;
}

void addScore(SceneScore& total, const SceneScore& s)
{
  total.visible += s.visible;
  for (int k = 0; k < kNumFloorClasses; ++k)
  {
    for (auto [sum, add] :
         { std::make_pair(&total.classes[k], &s.classes[k]), std::make_pair(&total.within_3m[k], &s.within_3m[k]) })
    {
      sum->truth += add->truth;
      sum->predicted += add->predicted;
      sum->hit += add->hit;
    }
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
  total.worst_frame_reachable_core = std::max(total.worst_frame_reachable_core, s.reachable_obstacle_core);
  total.classify_ms = std::max(total.classify_ms, s.classify_ms);
}

std::string scoreTableHeader()
{
  return "| scene | visible | floor P/R | ramp P/R | bump P/R | bump P/R +-1 cell | obstacle P/R | floor R<=3m | "
         "bump->obst | obst->floor | false obst on floor | reachable obstacle core/fringe | ms |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|";
}

std::string scoreTableRow(const SceneScore& s)
{
  auto pr = [](const ClassScore& c)
  {
    char buf[48];
    if (c.truth == 0 && c.predicted == 0)
      return std::string("-");
    if (c.truth == 0)
      std::snprintf(buf, sizeof buf, "(0 true, %d pred)", c.predicted);
    else
      std::snprintf(buf, sizeof buf, "%.2f/%.2f", c.precision(), c.recall());
    return std::string(buf);
  };
  char tolerant[48] = "-";
  if (s.classes[3].truth > 0)
    std::snprintf(tolerant, sizeof tolerant, "%.2f/%.2f", s.bumpPrecisionTolerant(), s.bumpRecallTolerant());
  char buf[512];
  std::snprintf(buf, sizeof buf, "| %s | %d | %s | %s | %s | %s | %s | %.3f | %d | %d | %d | %d/%d | %.2f |",
                s.scene.c_str(), s.visible, pr(s.classes[1]).c_str(), pr(s.classes[2]).c_str(),
                pr(s.classes[3]).c_str(), tolerant, pr(s.classes[4]).c_str(), s.floorRecall3m(),
                s.truth_bump_as_obstacle, s.truth_obstacle_as_floor, s.false_obstacle_on_floor,
                s.reachable_obstacle_core, s.reachable_obstacle_fringe, s.classify_ms);
  return buf;
}

}  // namespace test
}  // namespace floor_features
