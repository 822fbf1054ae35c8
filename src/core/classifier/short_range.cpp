// Thesis step 3, decided: see short_range.h.
#include "floor_features/core/classifier/short_range.h"

#include <algorithm>
#include <cmath>

namespace floor_features
{
namespace classifier
{
void classifyShortRange(GridShape shape, const GridGeometry& grid, const ThesisParams& thesis, const RampParams& ramps,
                        const Eigen::MatrixXf& filled_m, const Eigen::MatrixXf& gradient_m,
                        const Eigen::MatrixXf& bump_threshold_m, const std::vector<std::uint8_t>& spread_flags,
                        ClassMatrix& classes, Eigen::MatrixXf& hazard_codes)
{
  const int rows = shape.rows, cols = shape.cols;
  const float* h = filled_m.data();
  const float* gradient = gradient_m.data();
  hazard_codes.setZero();
  float* hazard = hazard_codes.data();
  std::uint8_t* cls = classes.data();
  const float obstacle = static_cast<float>(thesis.obstacle_gradient_m);
  const float* threshold = bump_threshold_m.data();
  const std::uint8_t* spread = spread_flags.data();

  // On a ramp of slope s every cell differs from both neighbours along the slope by res s, which the
  // gradient adds up (a 12 deg ramp reads 8.5 mm at 2 cm cells): for floor-or-bump, the part of a monotone
  // pair of differences that a drivable ramp (up to ramp_slope_max_rad) explains is taken off. Peaks
  // (cords) and obstacles keep the thesis's full gradient.
  const float ramp_part = static_cast<float>(grid.resolution_m * std::tan(ramps.ramp_slope_max_rad));
  auto axis_term = [ramp_part](float centre, float before, float after)
  {
    const bool has_before = std::isfinite(before), has_after = std::isfinite(after);
    const float a = has_before ? centre - before : 0.0f;
    const float b = has_after ? centre - after : 0.0f;
    const float sum = std::fabs(a) + std::fabs(b);
    // Without a branch: on noisy floor the two signs are a coin toss, which a branch mispredicts half the time.
    const bool monotone = has_before && has_after && (a > 0.0f) != (b > 0.0f);
    const float ramp_explained = std::min(std::min(std::fabs(a), std::fabs(b)), ramp_part);
    return sum - 2.0f * ramp_explained * static_cast<float>(monotone);  // a factor, so no branch
  };
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      if (!std::isfinite(h[i]))
      {
        cls[i] = kUnknownId;
        continue;
      }
      const float g = gradient[i];
      if (g > obstacle && localStepAt(shape, h, r, c) > obstacle)
      {
        cls[i] = kObstacleId;
        continue;
      }
      const float tx = axis_term(h[i], r > 0 ? h[i - 1] : kNaN, r + 1 < rows ? h[i + 1] : kNaN);
      const float ty = axis_term(h[i], c > 0 ? h[i - rows] : kNaN, c + 1 < cols ? h[i + rows] : kNaN);
      if (tx * tx + ty * ty > threshold[i] * threshold[i] || spread[i])
      {
        cls[i] = kBumpId;
        // The gradient sums both sides, so a thin object reads twice its height: its step decides.
        if (g > obstacle)
          hazard[i] = static_cast<float>(HazardCode::kThinObject);
      }
      else
        cls[i] = kFloorId;
    }
}

}  // namespace classifier
}  // namespace floor_features
