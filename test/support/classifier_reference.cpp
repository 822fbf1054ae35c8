#include "classifier_reference.h"

#include "floor_features/common/types.h"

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

Eigen::MatrixXf referenceFloorOnlyMean(const Eigen::MatrixXf& height, const ClassMatrix& classes, int half_window_cells,
                                       MaskRule rule, bool bumps_cut)
{
  const int rows = static_cast<int>(height.rows());
  const int cols = static_cast<int>(height.cols());
  auto is_candidate = [&](int r, int c)
  {
    return has(height, r, c) && (classes(r, c) == static_cast<std::uint8_t>(FloorClass::kFloor) ||
                                 classes(r, c) == static_cast<std::uint8_t>(FloorClass::kRamp));
  };
  auto passable = [&](int r, int c)
  {
    return has(height, r, c) &&
           (is_candidate(r, c) || (!bumps_cut && classes(r, c) == static_cast<std::uint8_t>(FloorClass::kBump)));
  };
  // Straight leg along a row or a column, both ends included.
  auto free_x = [&](int r0, int r1, int c)
  {
    for (int r = std::min(r0, r1); r <= std::max(r0, r1); ++r)
      if (!passable(r, c))
        return false;
    return true;
  };
  auto free_y = [&](int r, int c0, int c1)
  {
    for (int c = std::min(c0, c1); c <= std::max(c0, c1); ++c)
      if (!passable(r, c))
        return false;
    return true;
  };
  Eigen::MatrixXf smooth = Eigen::MatrixXf::Constant(rows, cols, kNaN);
  std::vector<char> seen(static_cast<std::size_t>(rows * cols));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      if (!is_candidate(r, c))
        continue;
      const int r_lo = std::max(0, r - half_window_cells), r_hi = std::min(rows - 1, r + half_window_cells);
      const int c_lo = std::max(0, c - half_window_cells), c_hi = std::min(cols - 1, c + half_window_cells);
      if (rule == MaskRule::kWindowFloodFill)
      {
        std::fill(seen.begin(), seen.end(), 0);
        std::deque<std::pair<int, int>> queue { { r, c } };
        seen[static_cast<std::size_t>(r + c * rows)] = 1;
        while (!queue.empty())
        {
          const auto [qr, qc] = queue.front();
          queue.pop_front();
          const int next[4][2] = { { qr - 1, qc }, { qr + 1, qc }, { qr, qc - 1 }, { qr, qc + 1 } };
          for (const auto& q : next)
          {
            if (q[0] < r_lo || q[1] < c_lo || q[0] > r_hi || q[1] > c_hi ||
                seen[static_cast<std::size_t>(q[0] + q[1] * rows)] || !passable(q[0], q[1]))
              continue;
            seen[static_cast<std::size_t>(q[0] + q[1] * rows)] = 1;
            queue.push_back({ q[0], q[1] });
          }
        }
      }
      double sum = 0.0, count = 0.0;
      for (int wr = r_lo; wr <= r_hi; ++wr)
        for (int wc = c_lo; wc <= c_hi; ++wc)
        {
          if (!is_candidate(wr, wc))
            continue;
          double weight = 0.0;
          if (rule == MaskRule::kWindowFloodFill)
            weight = seen[static_cast<std::size_t>(wr + wc * rows)] ? 1.0 : 0.0;
          else
            weight = ((free_x(r, wr, c) && free_y(wr, c, wc)) ? 1.0 : 0.0) +
                     ((free_y(r, c, wc) && free_x(r, wr, wc)) ? 1.0 : 0.0);
          sum += weight * height(wr, wc);
          count += weight;
        }
      smooth(r, c) = static_cast<float>(sum / count);
    }
  return smooth;
}

}  // namespace test
}  // namespace floor_features
