// Ground truth of a grid in base_footprint: the scene sampled from straight above each cell, and which cells
// a rendered frame actually sees.
#include "floor_features/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floor_features
{
GroundTruthGrid groundTruthGrid(const Scene& scene, const GridGeometry& grid, const SimulatedFrame& frame)
{
  const TruthParams& truth = scene.truth;
  const int rows = grid.rows();
  const int cols = grid.cols();
  const int k = std::max(1, truth.samples_per_cell);
  const float nan = std::numeric_limits<float>::quiet_NaN();

  GroundTruthGrid out;
  out.geometry = grid;
  out.classes = ClassMatrix::Constant(rows, cols, static_cast<std::uint8_t>(FloorClass::kUnknown));
  out.visible = ClassMatrix::Zero(rows, cols);
  out.max_height_m = Eigen::MatrixXf::Constant(rows, cols, nan);
  out.min_height_m = Eigen::MatrixXf::Constant(rows, cols, nan);
  out.point_counts = Eigen::MatrixXi::Zero(rows, cols);

  // Surface samples on a lattice that includes the cell boundaries. Rays go straight down base_footprint's z
  // from high above.
  const int lr = rows * k + 1;
  const int lc = cols * k + 1;
  const double step_m = grid.resolution_m / k;
  const double top_x = grid.center_m.x() + 0.5 * grid.length_x_m;
  const double left_y = grid.center_m.y() + 0.5 * grid.length_y_m;
  constexpr double kAbove = 20.0;  // [m] above base_footprint: above every object of a scene
  const Eigen::Vector3d down = scene.world_from_base.linear() * -Eigen::Vector3d::UnitZ();
  std::vector<float> height(static_cast<std::size_t>(lr) * lc, nan);
  std::vector<std::uint8_t> cls(static_cast<std::size_t>(lr) * lc, static_cast<std::uint8_t>(FloorClass::kUnknown));
  for (int j = 0; j < lc; ++j)
  {
    for (int i = 0; i < lr; ++i)
    {
      const Eigen::Vector3d origin =
          scene.world_from_base * Eigen::Vector3d(top_x - i * step_m, left_y - j * step_m, kAbove);
      const RayHit hit = castRay(scene, origin, down, 1e-9, 1e3);
      if (!hit.hit)
        continue;
      const std::size_t s = static_cast<std::size_t>(j) * lr + i;
      height[s] = static_cast<float>(kAbove - hit.t);
      cls[s] = static_cast<std::uint8_t>(hit.cls);
    }
  }

  for (int c = 0; c < cols; ++c)
  {
    for (int r = 0; r < rows; ++r)
    {
      std::uint8_t worst = static_cast<std::uint8_t>(FloorClass::kUnknown);
      float lo = std::numeric_limits<float>::infinity();
      float hi = -std::numeric_limits<float>::infinity();
      // The cell's samples and a ring one sample spacing outside it: an edge on (or within a spacing of) the
      // boundary marks both cells whatever the rounding, and a thin object touching the cell counts in it.
      for (int j = std::max(0, c * k - 1); j <= std::min(lc - 1, (c + 1) * k + 1); ++j)
      {
        for (int i = std::max(0, r * k - 1); i <= std::min(lr - 1, (r + 1) * k + 1); ++i)
        {
          const std::size_t s = static_cast<std::size_t>(j) * lr + i;
          if (std::isnan(height[s]))
            continue;
          // Class ids are ordered by severity: obstacle > bump > ramp > floor > unknown.
          worst = std::max(worst, cls[s]);
          lo = std::min(lo, height[s]);
          hi = std::max(hi, height[s]);
        }
      }
      if (worst == static_cast<std::uint8_t>(FloorClass::kUnknown))
        continue;
      if (hi - lo > truth.bump_max_height_m)
        worst = static_cast<std::uint8_t>(FloorClass::kObstacle);
      out.classes(r, c) = worst;
      out.max_height_m(r, c) = hi;
      out.min_height_m(r, c) = lo;
    }
  }

  // Visibility: the exact surface points of the pixels that have a return.
  const CameraIntrinsics& kin = frame.intrinsics;
  const Eigen::Isometry3f base_from_camera = frame.base_from_camera.cast<float>();
  for (int v = 0; v < kin.height; ++v)
  {
    for (int u = 0; u < kin.width; ++u)
    {
      const std::size_t i = static_cast<std::size_t>(v) * kin.width + u;
      if (frame.loss[i] != static_cast<std::uint8_t>(PixelLoss::kNone))
        continue;
      const float z = frame.true_depth_m[i];
      const Eigen::Vector3f p = base_from_camera * Eigen::Vector3f(static_cast<float>((u - kin.cx) / kin.fx) * z,
                                                                   static_cast<float>((v - kin.cy) / kin.fy) * z, z);
      if (p.z() > truth.max_visible_height_m)
        continue;
      int r, c;
      if (grid.cellOf(p.x(), p.y(), r, c))
        ++out.point_counts(r, c);
    }
  }
  const auto seen = [&](int r, int c)
  { return r >= 0 && c >= 0 && r < rows && c < cols && out.point_counts(r, c) >= truth.min_visible_points; };
  out.visible_classes = out.classes;
  for (int c = 0; c < cols; ++c)
  {
    for (int r = 0; r < rows; ++r)
    {
      // Far away a pixel's footprint on the floor is larger than a cell, so single rows or columns of cells get
      // no return between seen ones; the classifier fills such gaps (thesis step 2), so they count as seen.
      const bool gap =
          truth.fill_single_cell_gaps && ((seen(r - 1, c) && seen(r + 1, c)) || (seen(r, c - 1) && seen(r, c + 1)));
      out.visible(r, c) = (seen(r, c) || gap) ? 1 : 0;
      if (!out.visible(r, c))
        out.visible_classes(r, c) = static_cast<std::uint8_t>(FloorClass::kUnknown);
    }
  }
  return out;
}

}  // namespace floor_features
