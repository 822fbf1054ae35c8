// The bump tests beyond the thesis's gradient: see bump_tests.h.
#include "floor_features/classifier/stages/bump_tests.h"

#include <algorithm>
#include <cmath>

namespace floor_features
{
namespace classifier
{
void suppressSmallBumps(GridShape g, const GridGeometry& grid, const ThesisParams& thesis, ClassMatrix& classes,
                        Scratch& scratch)
{
  const int min_cells = minBumpCells(grid, thesis);
  if (min_cells <= 1)
    return;
  std::uint8_t* cls = classes.data();
  // The thesis's noise: a few cells of bump on open floor. Part of an object's edge is never noise.
  forEachBumpBlob(
      g, classes, scratch, [](std::uint8_t c) { return c == kObstacleId; },
      [&](const int* cells, int count, bool touches_obstacle)
      {
        if (count < min_cells && !touches_obstacle)
          for (int k = 0; k < count; ++k)
            cls[cells[k]] = kFloorId;
      });
}

void markResiduals(GridShape g, const ClassifierParams& params, const Eigen::MatrixXf& filled_m,
                   const Eigen::MatrixXf& smooth_m, const Eigen::MatrixXf& slope_rad, const Eigen::MatrixXf& sigma_m,
                   ClassMatrix& classes, Eigen::MatrixXf& hazard_codes)
{
  const int n = g.cells();
  std::uint8_t* cls = classes.data();
  const float* h = filled_m.data();
  const float* smooth = smooth_m.data();
  const float* slope = slope_rad.data();
  const float* sigma = sigma_m.data();
  float* hazard = hazard_codes.data();
  const float drop = static_cast<float>(params.regions.drop_depth_m);
  const float bump_max = static_cast<float>(params.regions.bump_max_height_m);
  const float residual_sigmas = static_cast<float>(params.bumps.residual_noise_sigmas);
  const float bump_min = static_cast<float>(params.bumps.bump_min_height_m);
  // The mean filter rounds the kink at a ramp's foot and top (smoothingKinkM); on sloped ground that much
  // residual is the filter, not an object.
  const float sloped = static_cast<float>(0.5 * params.ramps.ramp_slope_min_rad);
  const float kink = std::max(bump_min, static_cast<float>(smoothingKinkM(params.grid, params.thesis, params.ramps)));

  for (int i = 0; i < n; ++i)
  {
    // A bump cell well below the floor is a hole's rim or bottom, not something to run over. (Level
    // floor below the robot is judged with its region, so a ramp down stays drivable.)
    if (cls[i] == kBumpId && h[i] < -drop)
    {
      cls[i] = kObstacleId;
      hazard[i] = static_cast<float>(HazardCode::kBelowFloor);
    }
    // Height above the floor-only mean: an object whose edges leak into the floor (a step spread over
    // partly covered cells) still stands out of the smoothed surface by nearly its height, with only one
    // cell's noise (the gradient has about 3 times that).
    else if (cls[i] == kFloorId || cls[i] == kRampId)
    {
      const float residual = std::fabs(h[i] - smooth[i]);
      if (residual > bump_max + residual_sigmas * sigma[i])  // a single noisy cell of few points is no object
      {
        cls[i] = kObstacleId;
        hazard[i] = static_cast<float>(HazardCode::kRaisedRegion);
      }
      else if (residual > std::max(slope[i] > sloped ? kink : bump_min, residual_sigmas * sigma[i]))
        cls[i] = kBumpId;
    }
  }
}

namespace
{
/// How far below a step's least height two blocks' means may differ and still be skipped unjudged [m]: rounding of
/// the block sums' cross products is ~1e-15 m.
constexpr double kLevelMarginM = 1e-9;
}  // namespace

void markBlockSteps(GridShape g, const ClassifierParams& params, const Eigen::MatrixXf& filled_m,
                    const Eigen::MatrixXf& smooth_m, const CellNoise& noise, ClassMatrix& classes, Scratch& scratch)
{
  const int rows = g.rows, cols = g.cols;
  // Beyond the thesis: far away a cell holds a few points and the bump threshold rises with its noise above
  // a 2 cm step (a mat at 2.6 m: 8 sigma of a cell is ~24 mm). Means over blocks of cells on either side of
  // a cell average that noise down by the block's size, so the step is seen where one cell cannot show it.
  // Its rim found, the plateau inside is judged as a region (judgeRegions). Only level floor is tested (a
  // ramp's blocks differ by its slope) and only floor becomes bump: the test can never make an obstacle.
  const int max_half = params.bumps.block_step_max_half_cells;
  if (max_half <= 0 || !(params.bumps.bump_noise_sigmas > 0.0))
    return;
  std::uint8_t* cls = classes.data();
  const float* h = filled_m.data();
  const float* sigma = noise.sigma_m.data();
  const float* threshold = noise.bump_threshold_m.data();
  const float* smooth = smooth_m.data();
  const float bump_gradient = static_cast<float>(params.thesis.bump_gradient_m);
  // Floor and ramp only: an obstacle's height must not leak into a block (that edge is found anyway).
  scratch.box_sums.build(
      [&](int i, double& value, double& weight)
      {
        // Without a branch: it would follow the classes' edges.
        const bool counts = std::isfinite(h[i]) & (cls[i] != kObstacleId) & (cls[i] != kUnknownId);
        value = counts ? h[i] : 0.0;
        weight = counts ? 1.0 : 0.0;
      });
  // A block's sum and cells, false when it holds under half its cells.
  auto block = [&](int half, int rc, int cc, double& sum_m, double& cells)
  {
    const int side = 2 * half + 1;
    return scratch.box_sums.box(rc, cc, half, sum_m, cells) && cells >= 0.5 * side * side;
  };
  const double sigmas = params.bumps.bump_noise_sigmas;
  // Level floor may rise by ramp_slope_min_rad between two blocks' centres.
  const double rise_per_cell = params.grid.resolution_m * std::tan(params.ramps.ramp_slope_min_rad);
  // A cell's own class is read only at that cell (the blocks come from the sums above): its bump is written at once.
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      // Only where the noise raised the cell's own threshold: elsewhere the gradient sees a bump's step.
      // And on the high side of a step only, which stands above the floor-only mean by half the step or more
      // (a mat wider than the window) less the cell's noise: most of the floor is skipped at once.
      if (cls[i] != kFloorId || !(sigma[i] > 0.0f) || !(threshold[i] > bump_gradient) ||
          !(h[i] - smooth[i] > 0.5f * bump_gradient - 2.0f * sigma[i]))
        continue;
      double best = 0.0;
      // Larger blocks see a step farther away; smaller ones keep the rim on the object's edge.
      for (int half = 1; half <= max_half; ++half)
        for (int axis = 0; axis < 2; ++axis)
        {
          // Blocks just clear of the cell on either side: their centres 2 (half + 1) cells apart, over which
          // level floor may still rise by ramp_slope_min_rad.
          const int offset = half + 1;
          const double allowance = 2.0 * offset * rise_per_cell;
          const int dr = axis == 0 ? offset : 0, dc = axis == 0 ? 0 : offset;
          double sum_a = 0.0, sum_b = 0.0, na = 0.0, nb = 0.0;
          if (!block(half, r - dr, c - dc, sum_a, na) || !block(half, r + dr, c + dc, sum_b, nb))
            continue;
          // Most blocks differ by far less than a step: |a - b| na nb = |sum_a nb - sum_b na| tells without the two
          // divisions (the cells are whole numbers; kLevelMarginM is far above the products' rounding).
          const double least_m = params.thesis.bump_gradient_m + allowance - kLevelMarginM;
          if (std::fabs(sum_a * nb - sum_b * na) < least_m * na * nb)
            continue;
          const double a = sum_a / na, b = sum_b / nb;
          const double step = std::fabs(a - b) - allowance;
          // On the high side of the step only: the rim stays on the object, the floor before it stays floor.
          if (!(step > params.thesis.bump_gradient_m && step > best && h[i] - std::min(a, b) > 0.5 * std::fabs(a - b)))
            continue;
          // The cells' noise averages down over each block (neighbouring cells see nearly the same noise
          // level): step > sigmas sigma sqrt(1/na + 1/nb), squared (the hot loop's sqrt stalled it).
          const double noise_m = sigmas * sigma[i];
          if (step * step * na * nb > noise_m * noise_m * (na + nb))
            best = step;
        }
      // Up to a bump's height: a taller step is an obstacle's, and its edge is the gradient's to find.
      if (best > 0.0 && best <= params.regions.bump_max_height_m)
        cls[i] = kBumpId;
    }
}

void dilateBumps(GridShape g, const GridGeometry& grid, const BumpTestParams& bumps, ClassMatrix& classes,
                 Scratch& scratch)
{
  const int rows = g.rows, cols = g.cols;
  // An object covering part of a cell moves its mean by that part only: the cells beside a bump may hold
  // some of it. They become bump too (still drivable, but the planner sees the object's full extent).
  const int passes = std::max(0, static_cast<int>(std::lround(bumps.bump_margin_m / grid.resolution_m)));
  std::uint8_t* cls = classes.data();
  int* grow = scratch.b.data();
  for (int pass = 0; pass < passes; ++pass)
  {
    int num_grow = 0;
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r)
      {
        const int i = r + c * rows;
        if (isLevelCandidate(cls[i]) && g.anyNeighbour4(i, r, c, [&](int j) { return cls[j] == kBumpId; }))
          grow[num_grow++] = i;
      }
    for (int k = 0; k < num_grow; ++k)
      cls[grow[k]] = kBumpId;
  }
}

}  // namespace classifier
}  // namespace floor_features
