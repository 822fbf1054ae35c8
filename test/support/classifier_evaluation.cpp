#include "classifier_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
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
    for (int dc = -1; dc <= 1; ++dc)
      for (int dr = -1; dr <= 1; ++dr)
      {
        const int rr = r + dr, cc = c + dc;
        if (rr < 0 || cc < 0 || rr >= rows || cc >= cols)
          continue;
        const int j = rr + cc * rows;
        if (!reached[static_cast<std::size_t>(j)] && pass(j))
        {
          reached[static_cast<std::size_t>(j)] = 1;
          queue.push_back(j);
        }
      }
  }
  return reached;
}

namespace
{
constexpr double kFar = 1e12;  // [cells^2] no target in the grid

/// Squared distance transform along one line (Felzenszwalb and Huttenlocher): out[q] = min_p (q - p)^2 + f[p].
void distanceLine(const std::vector<double>& f, std::vector<double>& out, std::vector<int>& v, std::vector<double>& z)
{
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  auto meet = [&](int q, int p)
  { return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p)); };
  for (int q = 1; q < n; ++q)
  {
    double s = meet(q, v[static_cast<std::size_t>(k)]);
    while (s <= z[static_cast<std::size_t>(k)])
      s = meet(q, v[static_cast<std::size_t>(--k)]);
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
    z[static_cast<std::size_t>(k) + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[static_cast<std::size_t>(k) + 1] < q)
      ++k;
    const int p = v[static_cast<std::size_t>(k)];
    out[static_cast<std::size_t>(q)] = static_cast<double>(q - p) * (q - p) + f[static_cast<std::size_t>(p)];
  }
}

/// Squared Euclidean distance in cells from each cell of a rows x cols grid (column-major) to the nearest cell of
/// `target`, at least kFar where there is none.
std::vector<double> squaredDistance(int rows, int cols, const std::vector<char>& target)
{
  std::vector<double> d(target.size());
  for (std::size_t i = 0; i < target.size(); ++i)
    d[i] = target[i] ? 0.0 : kFar;
  const int n = std::max(rows, cols);
  std::vector<int> v(static_cast<std::size_t>(n) + 1);
  std::vector<double> z(static_cast<std::size_t>(n) + 2);
  std::vector<double> f, out;
  for (int c = 0; c < cols; ++c)
  {
    f.assign(d.begin() + static_cast<long>(c) * rows, d.begin() + static_cast<long>(c + 1) * rows);
    out.resize(f.size());
    distanceLine(f, out, v, z);
    std::copy(out.begin(), out.end(), d.begin() + static_cast<long>(c) * rows);
  }
  f.resize(static_cast<std::size_t>(cols));
  out.resize(f.size());
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < cols; ++c)
      f[static_cast<std::size_t>(c)] = d[static_cast<std::size_t>(r + c * rows)];
    distanceLine(f, out, v, z);
    for (int c = 0; c < cols; ++c)
      d[static_cast<std::size_t>(r + c * rows)] = out[static_cast<std::size_t>(c)];
  }
  return d;
}
}  // namespace

int SafetyScore::fringe(int tolerance_cells) const
{
  int n = 0;
  for (int d = 1; d <= std::min(tolerance_cells, kMaxDepth); ++d)
    n += reached_by_depth[static_cast<std::size_t>(d)];
  return n;
}

SafetyTruth safetyTruth(std::uint8_t truth_class)
{
  if (truth_class == static_cast<std::uint8_t>(FloorClass::kObstacle))
    return SafetyTruth::kHazard;
  return drivable(truth_class) ? SafetyTruth::kDrivable : SafetyTruth::kUnknown;
}

SafetyScore scoreSafety(int rows, int cols, double resolution_m, const std::vector<char>& drivable_cells,
                        const std::vector<char>& blocked, const std::vector<int>& start,
                        const std::vector<SafetyTruth>& truth, double radius_m, std::vector<char>* swept_out)
{
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  // The disc holds the cells whose centres lie within radius_m of its centre's cell centre.
  const double radius_cells = radius_m / resolution_m;
  const double radius2 = radius_cells * radius_cells + 1e-9;
  const std::vector<double> to_blocked = squaredDistance(rows, cols, blocked);
  auto fits = [&](int i) { return to_blocked[static_cast<std::size_t>(i)] > radius2; };
  std::vector<int> seeds;
  for (int i : start)
    if (fits(i))
      seeds.push_back(i);
  const std::vector<char> centres = floodFill(rows, cols, seeds, fits);
  const std::vector<double> to_centre = squaredDistance(rows, cols, centres);
  SafetyScore s;
  s.frames = 1;
  std::vector<char> swept(n, 0);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const std::size_t i = static_cast<std::size_t>(r + c * rows);
      const bool hazard = truth[i] == SafetyTruth::kHazard;
      s.hazard_cells += hazard ? 1 : 0;
      if (!(to_centre[i] <= radius2))
        continue;
      swept[i] = 1;
      ++s.swept_cells;
      if (!hazard || !drivable_cells[i])
        continue;
      ++s.reached;
      int depth = kMaxDepth;
      for (int d = 1; d < kMaxDepth && depth == kMaxDepth; ++d)
        for (int dc = -d; dc <= d && depth == kMaxDepth; ++dc)
          for (int dr = -d; dr <= d; ++dr)
          {
            if (std::max(std::abs(dr), std::abs(dc)) != d)
              continue;
            const int rr = r + dr, cc = c + dc;
            if (rr >= 0 && cc >= 0 && rr < rows && cc < cols &&
                truth[static_cast<std::size_t>(rr + cc * rows)] == SafetyTruth::kDrivable)
            {
              depth = d;
              break;
            }
          }
      ++s.reached_by_depth[static_cast<std::size_t>(depth)];
      bool flagged = false;
      for (int dc = -kFlaggedWithin; dc <= kFlaggedWithin && !flagged; ++dc)
        for (int dr = -kFlaggedWithin; dr <= kFlaggedWithin && !flagged; ++dr)
        {
          const int rr = r + dr, cc = c + dc;
          flagged =
              rr >= 0 && cc >= 0 && rr < rows && cc < cols && !drivable_cells[static_cast<std::size_t>(rr + cc * rows)];
        }
      s.reached_unflagged += flagged ? 0 : 1;
      s.deepest = std::max(s.deepest, depth);
    }
  s.worst_frame_reached = s.reached;
  if (swept_out)
    *swept_out = std::move(swept);
  return s;
}

namespace
{
/// The predicted drivable / obstacle cells of `grid` and the disc's centre cells at base_footprint's origin.
void classifierInputs(const ClassifiedGrid& grid, std::vector<char>& drivable_cells, std::vector<char>& blocked,
                      std::vector<int>& seeds)
{
  const GridGeometry& g = grid.geometry;
  const int rows = g.rows(), cols = g.cols();
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  drivable_cells.resize(n);
  blocked.resize(n);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      drivable_cells[static_cast<std::size_t>(r + c * rows)] = drivable(grid.classes(r, c));
      blocked[static_cast<std::size_t>(r + c * rows)] =
          grid.classes(r, c) == static_cast<std::uint8_t>(FloorClass::kObstacle);
    }
  seeds.clear();
  int row = 0, col = 0;
  for (double y : { -0.5 * g.resolution_m, 0.5 * g.resolution_m })
    if (g.cellOf(0.5 * g.resolution_m, y, row, col))
      seeds.push_back(row + col * rows);
}
}  // namespace

SafetyScore scoreSafety(const ClassifiedGrid& grid, const std::vector<SafetyTruth>& truth)
{
  std::vector<char> drivable_cells, blocked;
  std::vector<int> seeds;
  classifierInputs(grid, drivable_cells, blocked, seeds);
  return scoreSafety(grid.geometry.rows(), grid.geometry.cols(), grid.geometry.resolution_m, drivable_cells, blocked,
                     seeds, truth, ClassifierParams().regions.robot_half_width_m);
}

CalibrationResult calibrateScene(const Scene& scene, int frames)
{
  FloorCalibrator calibrator;
  SimulatedFrame frame;
  for (int f = 0; f < frames; ++f)
  {
    renderFrame(scene, frame, 100 + f);
    calibrator.addFrame(frame.cloud);
  }
  return calibrator.solve();
}

void addSafety(SafetyScore& total, const SafetyScore& frame)
{
  total.hazard_cells += frame.hazard_cells;
  total.swept_cells += frame.swept_cells;
  total.reached += frame.reached;
  total.reached_unflagged += frame.reached_unflagged;
  for (std::size_t d = 0; d < total.reached_by_depth.size(); ++d)
    total.reached_by_depth[d] += frame.reached_by_depth[d];
  total.deepest = std::max(total.deepest, frame.deepest);
  total.worst_frame_reached = std::max(total.worst_frame_reached, frame.worst_frame_reached);
  total.frames += frame.frames;
}

std::string safetySummary(const SafetyScore& s)
{
  char buf[256];
  std::snprintf(buf, sizeof buf, "hazard %d, swept %d, reached %d (worst frame %d), by depth", s.hazard_cells,
                s.swept_cells, s.reached, s.worst_frame_reached);
  std::string out = buf;
  for (int d = 1; d <= kMaxDepth; ++d)
    if (s.reached_by_depth[static_cast<std::size_t>(d)] > 0)
    {
      std::snprintf(buf, sizeof buf, " %d%s:%d", d, d == kMaxDepth ? "+" : "",
                    s.reached_by_depth[static_cast<std::size_t>(d)]);
      out += buf;
    }
  std::snprintf(buf, sizeof buf, ", deepest %d, no hazard predicted within %d cells %d", s.deepest, kFlaggedWithin,
                s.reached_unflagged);
  return out + buf;
}

int sensorProfileOf(const Scene& scene)
{
  switch (scene.sensor.type)
  {
    case SensorModel::Type::kActiveStereo:
      return kSensorRealSenseD4xx;
    case SensorModel::Type::kTimeOfFlight:
      return kSensorTimeOfFlight;
    default:
      return kSensorKinectV1;
  }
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
  std::vector<char> drivable_cells, blocked, swept;
  std::vector<int> seeds;
  classifierInputs(grid, drivable_cells, blocked, seeds);
  const std::vector<SafetyTruth> no_truth(drivable_cells.size(), SafetyTruth::kUnknown);
  scoreSafety(grid.geometry.rows(), grid.geometry.cols(), grid.geometry.resolution_m, drivable_cells, blocked, seeds,
              no_truth, ClassifierParams().regions.robot_half_width_m, &swept);
  for (std::size_t i = 0; i < swept.size(); ++i)
    swept[i] = swept[i] && drivable_cells[i];
  return swept;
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

  std::vector<SafetyTruth> safety_truth(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
      safety_truth[static_cast<std::size_t>(r + c * rows)] = safetyTruth(truth.classes(r, c));
  s.safety = scoreSafety(grid, safety_truth);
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
  addSafety(total.safety, s.safety);
  total.classify_ms = std::max(total.classify_ms, s.classify_ms);
}

std::string scoreTableHeader()
{
  return "| scene | visible | floor P/R | ramp P/R | bump P/R | bump P/R +-1 cell | obstacle P/R | floor R<=3m | "
         "bump->obst | obst->floor | false obst on floor | hazard reached/deepest | ms |\n"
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
                s.truth_bump_as_obstacle, s.truth_obstacle_as_floor, s.false_obstacle_on_floor, s.safety.reached,
                s.safety.deepest, s.classify_ms);
  return buf;
}

}  // namespace test
}  // namespace floor_features
