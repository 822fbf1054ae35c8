#include "classifier_reference.h"

#include "floor_features/core/types.h"

#include <cmath>
#include <deque>
#include <limits>
#include <vector>

namespace floor_features
{
namespace test
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
bool has(const Eigen::MatrixXf& m, int r, int c)
{
  return r >= 0 && c >= 0 && r < m.rows() && c < m.cols() && std::isfinite(m(r, c));
}
}  // namespace

Eigen::MatrixXf referenceFill(const Eigen::MatrixXf& elevation, int max_iterations)
{
  Eigen::MatrixXf map = elevation;
  for (int iteration = 0; iteration < max_iterations; ++iteration)
  {
    const Eigen::MatrixXf before = map;
    bool changed = false;
    for (int r = 0; r < map.rows(); ++r)
      for (int c = 0; c < map.cols(); ++c)
      {
        if (has(before, r, c))
          continue;
        const bool up = has(before, r - 1, c), down = has(before, r + 1, c);
        const bool left = has(before, r, c - 1), right = has(before, r, c + 1);
        if (up && down && left && right)
          map(r, c) = ((before(r - 1, c) + before(r + 1, c)) + (before(r, c - 1) + before(r, c + 1))) * 0.25f;
        else if (up && down)
          map(r, c) = (before(r - 1, c) + before(r + 1, c)) * 0.5f;
        else if (left && right)
          map(r, c) = (before(r, c - 1) + before(r, c + 1)) * 0.5f;
        else
          continue;
        changed = true;
      }
    if (!changed)
      break;
  }
  return map;
}

Eigen::MatrixXf referenceGradient(const Eigen::MatrixXf& height)
{
  Eigen::MatrixXf g = Eigen::MatrixXf::Constant(height.rows(), height.cols(), kNaN);
  for (int r = 0; r < height.rows(); ++r)
    for (int c = 0; c < height.cols(); ++c)
    {
      if (!has(height, r, c))
        continue;
      const float h = height(r, c);
      const float dx1 = has(height, r - 1, c) ? std::fabs(h - height(r - 1, c)) : 0.0f;
      const float dx2 = has(height, r + 1, c) ? std::fabs(h - height(r + 1, c)) : 0.0f;
      const float dy1 = has(height, r, c - 1) ? std::fabs(h - height(r, c - 1)) : 0.0f;
      const float dy2 = has(height, r, c + 1) ? std::fabs(h - height(r, c + 1)) : 0.0f;
      g(r, c) = std::sqrt((dx1 + dx2) * (dx1 + dx2) + (dy1 + dy2) * (dy1 + dy2));
    }
  return g;
}

Eigen::MatrixXf referenceFloorOnlyMean(const Eigen::MatrixXf& height, const classification::ClassMatrix& classes,
                                       int half_window_cells, bool window_only)
{
  const int rows = static_cast<int>(height.rows());
  const int cols = static_cast<int>(height.cols());
  auto is_candidate = [&](int r, int c)
  {
    return classes(r, c) == static_cast<std::uint8_t>(FloorClass::kFloor) ||
           classes(r, c) == static_cast<std::uint8_t>(FloorClass::kRamp);
  };
  auto passable = [&](int r, int c) {
    return has(height, r, c) && (is_candidate(r, c) || classes(r, c) == static_cast<std::uint8_t>(FloorClass::kBump));
  };
  Eigen::MatrixXf smooth = Eigen::MatrixXf::Constant(rows, cols, kNaN);
  std::vector<char> seen(static_cast<std::size_t>(rows * cols));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      if (!has(height, r, c) || !is_candidate(r, c))
        continue;
      std::fill(seen.begin(), seen.end(), 0);
      std::deque<std::pair<int, int>> queue { { r, c } };
      seen[static_cast<std::size_t>(r + c * rows)] = 1;
      while (!queue.empty())
      {
        const auto [qr, qc] = queue.front();
        queue.pop_front();
        const int next[4][2] = { { qr - 1, qc }, { qr + 1, qc }, { qr, qc - 1 }, { qr, qc + 1 } };
        for (const auto& n : next)
        {
          if (n[0] < 0 || n[1] < 0 || n[0] >= rows || n[1] >= cols ||
              seen[static_cast<std::size_t>(n[0] + n[1] * rows)])
            continue;
          if (window_only && (std::abs(n[0] - r) > half_window_cells || std::abs(n[1] - c) > half_window_cells))
            continue;
          if (!passable(n[0], n[1]))
            continue;
          seen[static_cast<std::size_t>(n[0] + n[1] * rows)] = 1;
          queue.push_back({ n[0], n[1] });
        }
      }
      double sum = 0.0;
      int count = 0;
      for (int wr = std::max(0, r - half_window_cells); wr <= std::min(rows - 1, r + half_window_cells); ++wr)
        for (int wc = std::max(0, c - half_window_cells); wc <= std::min(cols - 1, c + half_window_cells); ++wc)
          if (seen[static_cast<std::size_t>(wr + wc * rows)] && is_candidate(wr, wc))
          {
            sum += height(wr, wc);
            ++count;
          }
      smooth(r, c) = static_cast<float>(sum / count);
    }
  return smooth;
}

}  // namespace test
}  // namespace floor_features
