// What every stage shares: the sizes derived from the parameters, the scratch buffers.
#include "floor_features/classifier/stages/frame.h"

#include <algorithm>
#include <cmath>

namespace floor_features
{
namespace classifier
{
int minBumpCells(const GridGeometry& grid, const ThesisParams& thesis)
{
  const double cell_area = grid.resolution_m * grid.resolution_m;
  return std::max(thesis.min_bump_cells, static_cast<int>(std::ceil(thesis.min_bump_area_m2 / cell_area - 1e-9)));
}

int smoothingHalfWindowCells(const GridGeometry& grid, const ThesisParams& thesis)
{
  return std::max(1, static_cast<int>(std::lround(0.5 * thesis.smoothing_window_m / grid.resolution_m)));
}

double smoothingWindowM(const GridGeometry& grid, const ThesisParams& thesis)
{
  return (2 * smoothingHalfWindowCells(grid, thesis) + 1) * grid.resolution_m;
}

double smoothingKinkM(const GridGeometry& grid, const ThesisParams& thesis, const RampParams& ramps)
{
  return std::tan(ramps.ramp_slope_max_rad) * smoothingWindowM(grid, thesis) / 8.0;
}

void Scratch::allocate(GridShape shape)
{
  const auto n = static_cast<std::size_t>(shape.cells());
  a.assign(4 * n, 0);
  b.assign(n, 0);
  c.assign(n, 0);
  mask.assign(n, 0);
  box_sums.allocate(shape.rows, shape.cols);
  mask_counts.allocate(shape.rows, shape.cols);
  ramp_slopes.assign(2 * n, 0.0f);
  smoothing.resize(shape.rows, shape.cols);
}

}  // namespace classifier
}  // namespace floor_features
