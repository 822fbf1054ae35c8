// Thesis chapter 5, steps 2-5 (see classification_steps.h for the definitions).
#include "floor_features/core/classification_steps.h"

#include "floor_features/core/types.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace floor_features
{
namespace classification
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

inline float floatFromBits(int bits)
{
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
inline int bitsFromFloat(float value)
{
  int bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

// The fill value of an empty cell from its 4 neighbours as `map` stands, or NaN when the thesis's rule
// does not fill it. "Vertical" = along the row index (x), "horizontal" = along the column index (y).
inline float holeValue(const Eigen::MatrixXf& map, int r, int c)
{
  const int rows = static_cast<int>(map.rows());
  const int cols = static_cast<int>(map.cols());
  const float up = r > 0 ? map(r - 1, c) : kNaN;
  const float down = r + 1 < rows ? map(r + 1, c) : kNaN;
  const float left = c > 0 ? map(r, c - 1) : kNaN;
  const float right = c + 1 < cols ? map(r, c + 1) : kNaN;
  const bool vertical = std::isfinite(up) && std::isfinite(down);
  const bool horizontal = std::isfinite(left) && std::isfinite(right);
  if (vertical && horizontal)
    return ((up + down) + (left + right)) * 0.25f;
  if (vertical)
    return (up + down) * 0.5f;
  if (horizontal)
    return (left + right) * 0.5f;
  return kNaN;
}
}  // namespace

int fillIsolatedHoles(const Eigen::MatrixXf& elevation, int max_iterations, Eigen::MatrixXf& filled,
                      std::vector<int>& scratch)
{
  filled = elevation;
  const int rows = static_cast<int>(elevation.rows());
  const int cols = static_cast<int>(elevation.cols());
  const int n = rows * cols;
  // scratch: [candidates | pending cells | pending values | mark], each n.
  scratch.resize(static_cast<std::size_t>(4 * n));
  int* candidates = scratch.data();
  int* pending = candidates + n;
  int* pending_value = pending + n;
  int* mark = pending_value + n;
  std::fill(mark, mark + n, -1);

  int num_candidates = 0;
  float* h = filled.data();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(h[i]))
      candidates[num_candidates++] = i;

  int total = 0;
  for (int iteration = 0; iteration < max_iterations && num_candidates > 0; ++iteration)
  {
    // Jacobi: every cell of this iteration sees the map as the previous iteration left it.
    int num_pending = 0;
    for (int k = 0; k < num_candidates; ++k)
    {
      const int i = candidates[k];
      if (std::isfinite(h[i]))
        continue;
      const float value = holeValue(filled, i % rows, i / rows);
      if (std::isfinite(value))
      {
        pending[num_pending] = i;
        pending_value[num_pending++] = bitsFromFloat(value);
      }
    }
    if (num_pending == 0)
      break;
    for (int k = 0; k < num_pending; ++k)
      h[pending[k]] = floatFromBits(pending_value[k]);
    total += num_pending;
    // Only empty neighbours of what was just filled can change next time.
    num_candidates = 0;
    for (int k = 0; k < num_pending; ++k)
    {
      const int i = pending[k];
      const int r = i % rows;
      const int c = i / rows;
      const int neighbours[4] = { r > 0 ? i - 1 : -1, r + 1 < rows ? i + 1 : -1, c > 0 ? i - rows : -1,
                                  c + 1 < cols ? i + rows : -1 };
      for (int j : neighbours)
        if (j >= 0 && !std::isfinite(h[j]) && mark[j] != iteration)
        {
          mark[j] = iteration;
          candidates[num_candidates++] = j;
        }
    }
  }
  return total;
}

void shortRangeGradient(const Eigen::MatrixXf& height, Eigen::MatrixXf& gradient)
{
  const int rows = static_cast<int>(height.rows());
  const int cols = static_cast<int>(height.cols());
  gradient.resize(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const float h = height(r, c);
      if (!std::isfinite(h))
      {
        gradient(r, c) = kNaN;
        continue;
      }
      // A neighbour without data contributes nothing (NaN compares false).
      auto diff = [h](float other) { return std::isfinite(other) ? std::fabs(h - other) : 0.0f; };
      const float dx1 = r > 0 ? diff(height(r - 1, c)) : 0.0f;
      const float dx2 = r + 1 < rows ? diff(height(r + 1, c)) : 0.0f;
      const float dy1 = c > 0 ? diff(height(r, c - 1)) : 0.0f;
      const float dy2 = c + 1 < cols ? diff(height(r, c + 1)) : 0.0f;
      const float sx = dx1 + dx2;
      const float sy = dy1 + dy2;
      gradient(r, c) = std::sqrt(sx * sx + sy * sy);
    }
}

void localStep(const Eigen::MatrixXf& height, Eigen::MatrixXf& step)
{
  const int rows = static_cast<int>(height.rows());
  const int cols = static_cast<int>(height.cols());
  step.resize(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const float h = height(r, c);
      if (!std::isfinite(h))
      {
        step(r, c) = kNaN;
        continue;
      }
      float lo = h;
      float hi = h;
      auto take = [&lo, &hi](float other)
      {
        if (std::isfinite(other))
        {
          lo = std::min(lo, other);
          hi = std::max(hi, other);
        }
      };
      if (r > 0)
        take(height(r - 1, c));
      if (r + 1 < rows)
        take(height(r + 1, c));
      if (c > 0)
        take(height(r, c - 1));
      if (c + 1 < cols)
        take(height(r, c + 1));
      step(r, c) = hi - lo;
    }
}

void floorOnlyMean(const Eigen::MatrixXf& height, const ClassMatrix& classes, int half_window_cells,
                   Eigen::MatrixXf& smooth, SmoothingScratch& scratch)
{
  const int rows = static_cast<int>(height.rows());
  const int cols = static_cast<int>(height.cols());
  const int n = rows * cols;
  smooth.setConstant(rows, cols, kNaN);
  scratch.label.resize(static_cast<std::size_t>(n));
  scratch.order.resize(static_cast<std::size_t>(n));
  scratch.sum.resize(static_cast<std::size_t>((rows + 1) * (cols + 1)));
  scratch.count.resize(scratch.sum.size());
  int* label = scratch.label.data();
  int* order = scratch.order.data();
  const float* h = height.data();
  const std::uint8_t* cls = classes.data();
  const auto floor_id = static_cast<std::uint8_t>(FloorClass::kFloor);
  const auto ramp_id = static_cast<std::uint8_t>(FloorClass::kRamp);
  const auto bump_id = static_cast<std::uint8_t>(FloorClass::kBump);
  auto candidate = [&](int i) { return cls[i] == floor_id || cls[i] == ramp_id; };
  // Bump cells connect (the thesis cuts only at obstacle edges); obstacles and cells without data cut.
  auto passable = [&](int i) { return std::isfinite(h[i]) && (candidate(i) || cls[i] == bump_id); };
  for (int i = 0; i < n; ++i)
    label[i] = passable(i) ? -1 : -2;

  int next_label = 0;
  for (int seed = 0; seed < n; ++seed)
  {
    if (label[seed] != -1)
      continue;
    // Breadth-first labelling of one component; `order` holds its cells.
    const int component = next_label++;
    int head = 0;
    int tail = 0;
    order[tail++] = seed;
    label[seed] = component;
    int r_min = rows, r_max = -1, c_min = cols, c_max = -1;
    bool has_candidate = false;
    while (head < tail)
    {
      const int i = order[head++];
      const int r = i % rows;
      const int c = i / rows;
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
      c_min = std::min(c_min, c);
      c_max = std::max(c_max, c);
      has_candidate = has_candidate || candidate(i);
      const int neighbours[4] = { r > 0 ? i - 1 : -1, r + 1 < rows ? i + 1 : -1, c > 0 ? i - rows : -1,
                                  c + 1 < cols ? i + rows : -1 };
      for (int j : neighbours)
        if (j >= 0 && label[j] == -1)
        {
          label[j] = component;
          order[tail++] = j;
        }
    }
    if (!has_candidate)
      continue;

    // Integral images of this component's candidate heights and counts over its bounding box: a window
    // clipped to the box holds every cell of the component the full window would.
    const int box_rows = r_max - r_min + 1;
    const int box_cols = c_max - c_min + 1;
    const int stride = box_rows + 1;
    double* sum = scratch.sum.data();
    double* count = scratch.count.data();
    std::fill(sum, sum + stride, 0.0);
    std::fill(count, count + stride, 0.0);
    for (int bc = 1; bc <= box_cols; ++bc)
    {
      double* sum_col = sum + bc * stride;
      double* count_col = count + bc * stride;
      const double* sum_prev = sum_col - stride;
      const double* count_prev = count_col - stride;
      sum_col[0] = 0.0;
      count_col[0] = 0.0;
      double run_sum = 0.0;
      double run_count = 0.0;
      const int base = (c_min + bc - 1) * rows + r_min;
      for (int br = 1; br <= box_rows; ++br)
      {
        const int i = base + br - 1;
        if (label[i] == component && candidate(i))
        {
          run_sum += static_cast<double>(h[i]);
          run_count += 1.0;
        }
        sum_col[br] = sum_prev[br] + run_sum;
        count_col[br] = count_prev[br] + run_count;
      }
    }
    for (int k = 0; k < tail; ++k)
    {
      const int i = order[k];
      if (!candidate(i))
        continue;
      const int r = i % rows;
      const int c = i / rows;
      const int r0 = std::max(r - half_window_cells, r_min) - r_min;
      const int r1 = std::min(r + half_window_cells, r_max) - r_min + 1;
      const int c0 = std::max(c - half_window_cells, c_min) - c_min;
      const int c1 = std::min(c + half_window_cells, c_max) - c_min + 1;
      const double s = sum[c1 * stride + r1] - sum[c0 * stride + r1] - sum[c1 * stride + r0] + sum[c0 * stride + r0];
      const double m =
          count[c1 * stride + r1] - count[c0 * stride + r1] - count[c1 * stride + r0] + count[c0 * stride + r0];
      smooth.data()[i] = static_cast<float>(s / m);
    }
  }
}

void longRangeSlope(const Eigen::MatrixXf& smooth, double resolution_m, Eigen::MatrixXf& slope_rad,
                    Eigen::MatrixXf& uphill_rad)
{
  const int rows = static_cast<int>(smooth.rows());
  const int cols = static_cast<int>(smooth.cols());
  slope_rad.resize(rows, cols);
  uphill_rad.resize(rows, cols);
  const float inv_resolution = static_cast<float>(1.0 / resolution_m);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const float s = smooth(r, c);
      if (!std::isfinite(s))
      {
        slope_rad(r, c) = kNaN;
        uphill_rad(r, c) = kNaN;
        continue;
      }
      // Height gained per cell toward +x (previous row) and toward +y (previous column).
      float rise_x = 0.0f;
      if (r > 0 && std::isfinite(smooth(r - 1, c)))
        rise_x = smooth(r - 1, c) - s;
      else if (r + 1 < rows && std::isfinite(smooth(r + 1, c)))
        rise_x = s - smooth(r + 1, c);
      float rise_y = 0.0f;
      if (c > 0 && std::isfinite(smooth(r, c - 1)))
        rise_y = smooth(r, c - 1) - s;
      else if (c + 1 < cols && std::isfinite(smooth(r, c + 1)))
        rise_y = s - smooth(r, c + 1);
      slope_rad(r, c) = std::atan(std::sqrt(rise_x * rise_x + rise_y * rise_y) * inv_resolution);
      uphill_rad(r, c) = (rise_x == 0.0f && rise_y == 0.0f) ? 0.0f : std::atan2(rise_y, rise_x);
    }
}

}  // namespace classification
}  // namespace floor_features
