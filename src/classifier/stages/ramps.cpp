// Thesis step 5, decided, and the ramps beyond it: see ramps.h.
#include "floor_features/classifier/stages/ramps.h"

#include "floor_features/classifier/thesis_steps.h"

#include <algorithm>
#include <cmath>

namespace floor_features
{
namespace classifier
{
namespace
{
/// mask[i] = 1 where too_steep(i) or cell i is a bump (the bumps on a steep surface hold it together for the opening),
/// else 0. True when any cell is too steep.
template <typename TooSteep>
bool maskTooSteepWithBumps(int n, const std::uint8_t* cls, std::uint8_t* mask, TooSteep too_steep)
{
  bool any_steep = false;
  for (int i = 0; i < n; ++i)
  {
    const bool steep = too_steep(i);
    any_steep = any_steep || steep;
    mask[i] = (steep || cls[i] == kBumpId) ? 1 : 0;
  }
  return any_steep;
}

void peelRampBorders(GridShape g, const RampParams& ramps, const ClassMatrix& classes, const Eigen::MatrixXf& slope_rad,
                     Scratch& scratch)
{
  const int rows = g.rows, cols = g.cols;
  // The floor-only mean blurs a ramp's foot and top by half a window: floor there sees part of the ramp, and
  // its slope rises linearly from 0 half a window out to half the ramp's slope at the foot (and on to the
  // full slope half a window up the ramp). So from the floor inward, a ramp candidate flatter than half its
  // region's median slope is floor: the border moves to the foot. Only cells joined to level floor through
  // such cells are peeled, so a ramp's inside never turns to floor.
  const int n = rows * cols;
  const std::uint8_t* cls = classes.data();
  const float* slope = slope_rad.data();
  std::uint8_t* mask = scratch.mask.data();
  int* label = scratch.c.data();
  int* queue = scratch.b.data();
  float* values = scratch.ramp_slopes.data();
  float* half_median = values + n;
  auto candidate = [&](int i) { return cls[i] == kFloorId && mask[i] != 0; };
  const float steep = static_cast<float>(ramps.ramp_slope_max_rad);
  std::fill(label, label + n, -1);
  int regions = 0;
  for (int seed = 0; seed < n; ++seed)
  {
    if (!candidate(seed) || label[seed] >= 0)
      continue;
    const int region = regions++;
    int head = 0, tail = 0;
    queue[tail++] = seed;
    label[seed] = region;
    while (head < tail)
    {
      const int i = queue[head++];
      values[head - 1] = slope[i];
      for (int j : g.neighbours4(i, i % rows, i / rows))
        if (j >= 0 && label[j] < 0 && candidate(j))
        {
          label[j] = region;
          queue[tail++] = j;
        }
    }
    std::nth_element(values, values + tail / 2, values + tail);
    // A ramp too steep to take keeps its blurred band: obstacle a little early is the safe side, and its
    // steep cells must stay joined to the rest of it.
    const float median = values[tail / 2];
    half_median[region] = median > steep ? 0.0f : 0.5f * median;
  }
  // Peel from the level floor inward (floor cells that are no candidates).
  int head = 0, tail = 0;
  auto peel = [&](int i)
  {
    mask[i] = 0;
    queue[tail++] = i;
  };
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      if (candidate(i) && slope[i] < half_median[label[i]] &&
          g.anyNeighbour4(i, r, c, [&](int j) { return cls[j] == kFloorId && mask[j] == 0; }))
        peel(i);
    }
  while (head < tail)
  {
    const int i = queue[head++];
    for (int j : g.neighbours4(i, i % rows, i / rows))
      if (j >= 0 && candidate(j) && slope[j] < half_median[label[j]])
        peel(j);
  }
}
}  // namespace

int keepRaisedCellsOutOfMean(GridShape g, const ClassifierParams& params, const Eigen::MatrixXf& filled_m,
                             const Eigen::MatrixXf& smooth_m, const Eigen::MatrixXf& sigma_m, ClassMatrix& classes,
                             Eigen::MatrixXf& hazard_codes)
{
  // A floor cell above the floor-only mean by more than the residual test's obstacle limit (bump_max_height_m and
  // residual_noise_sigmas of its noise) is the residual test's obstacle (markResiduals) already: the top of an object
  // whose edge the sensor smeared into a slope too gentle, against its noise, for the gradient. Left in the mean, it
  // lifts the level floor beside it into ramp.
  const int n = g.cells();
  const float* h = filled_m.data();
  const float* smooth = smooth_m.data();
  const float* sigma = sigma_m.data();
  std::uint8_t* cls = classes.data();
  float* hazard = hazard_codes.data();
  const float bump_max = static_cast<float>(params.regions.bump_max_height_m);
  const float sigmas = static_cast<float>(params.bumps.residual_noise_sigmas);
  int marked = 0;
  for (int i = 0; i < n; ++i)
    if (cls[i] == kFloorId && h[i] - smooth[i] > bump_max + sigmas * sigma[i])  // NaN: false
    {
      cls[i] = kObstacleId;
      hazard[i] = static_cast<float>(HazardCode::kRaisedRegion);
      ++marked;
    }
  return marked;
}

int keepSteepCellsOutOfMean(GridShape g, const GridGeometry& grid, const ThesisParams& thesis, const RampParams& ramps,
                            const Eigen::MatrixXf& gradient_m, const Eigen::MatrixXf& slope_rad, ClassMatrix& classes,
                            Eigen::MatrixXf& hazard_codes, Scratch& scratch)
{
  const int n = g.cells();
  std::uint8_t* cls = classes.data();
  const float* slope = slope_rad.data();
  float* hazard = hazard_codes.data();
  const float steep = static_cast<float>(ramps.ramp_slope_max_rad);
  const float* gradient = gradient_m.data();
  const float bump_gradient = static_cast<float>(thesis.bump_gradient_m);
  std::uint8_t* mask = scratch.mask.data();
  const bool any_steep = maskTooSteepWithBumps(n, cls, mask, [&](int i) {  // NaN: false
    return cls[i] == kFloorId && slope[i] > steep && gradient[i] > bump_gradient;
  });
  if (!any_steep)
    return 0;
  openMask(g, rampOpeningRadius(grid, ramps), scratch.mask, scratch.mask_counts);
  int marked = 0;
  for (int i = 0; i < n; ++i)
    if (mask[i] && cls[i] == kFloorId)
    {
      cls[i] = kObstacleId;
      hazard[i] = static_cast<float>(HazardCode::kSteepRamp);
      ++marked;
    }
  return marked;
}

int rampOpeningRadius(const GridGeometry& grid, const RampParams& ramps)
{
  return std::max(0, static_cast<int>((ramps.ramp_min_width_m / grid.resolution_m - 1.0) / 2.0));
}

void openMask(GridShape g, int radius, std::vector<std::uint8_t>& mask_flags,
              classification::BoxSumsOf<int>& mask_counts)
{
  const int rows = g.rows, cols = g.cols;
  if (radius <= 0)
    return;
  // Binary opening (erosion, then dilation inside the original mask) with a (2 radius + 1)^2 square, by
  // integral images; cells outside the grid count as set, so the grid's border erodes nothing.
  std::uint8_t* mask = mask_flags.data();
  auto build = [&](int bit) { mask_counts.build([&](int i, int&, int& weight) { weight = (mask[i] >> bit) & 1; }); };
  auto box = [&](int r, int c, int& area)
  {
    const int r0 = std::max(0, r - radius), r1 = std::min(rows, r + radius + 1);
    const int c0 = std::max(0, c - radius), c1 = std::min(cols, c + radius + 1);
    area = (r1 - r0) * (c1 - c0);
    int unused = 0, set = 0;
    mask_counts.box(r, c, radius, unused, set);
    return set;
  };
  build(0);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      int area = 0;
      if ((mask[i] & 1) && box(r, c, area) == area)
        mask[i] |= 2;  // survives the erosion
    }
  build(1);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      int area = 0;
      mask[i] = ((mask[i] & 1) && box(r, c, area) > 0) ? 1 : 0;
    }
}

void classifyRamps(GridShape g, const GridGeometry& grid, const RampParams& ramps, const Eigen::MatrixXf& slope_rad,
                   ClassMatrix& classes, Scratch& scratch)
{
  const int n = g.cells();
  std::uint8_t* cls = classes.data();
  const float* slope = slope_rad.data();
  const float ramp_min = static_cast<float>(ramps.ramp_slope_min_rad);
  // Beyond the thesis: a ramp is a surface, not a line. Where an edge lets the mean filter see a little of
  // another surface along a single row or column, the slope jumps along that line only; an opening of the
  // ramp mask drops features narrower than ramp_min_width_m.
  std::uint8_t* mask = scratch.mask.data();
  bool any_ramp = false;
  for (int i = 0; i < n; ++i)
  {
    const bool ramp = cls[i] == kFloorId && slope[i] > ramp_min;
    any_ramp = any_ramp || ramp;
    mask[i] = (ramp || cls[i] == kBumpId) ? 1 : 0;  // bumps: as set
  }
  if (any_ramp)
  {
    openMask(g, rampOpeningRadius(grid, ramps), scratch.mask, scratch.mask_counts);
    peelRampBorders(g, ramps, classes, slope_rad, scratch);
  }
  for (int i = 0; i < n; ++i)
    if (cls[i] == kFloorId && mask[i])
      cls[i] = kRampId;
}

namespace
{
// The cells set in scratch.mask (bump cells as set, so that they do not erode a surface away), opened: floor cells
// left become obstacle with `code`, and so does every ramp surface (through the bump cells on it) with at least
// max(minBumpCells, a tenth of its ramp cells) left, with the ramp surfaces touching such a one.
void condemnRampSurfaces(GridShape g, const GridGeometry& grid, const ThesisParams& thesis, const RampParams& ramps,
                         bool any_set, HazardCode code, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes,
                         Scratch& scratch)
{
  const int n = g.cells(), rows = g.rows;
  std::uint8_t* cls = classes.data();
  float* hazard = hazard_codes.data();
  const float code_value = static_cast<float>(code);
  // A ramp is one surface: where enough of it is too steep, all of it is (the mean filter spreads the
  // kink at its foot over half a window, which would leave a drivable-looking strip at the start).
  int* queue = scratch.b.data();
  int* seen = scratch.c.data();
  std::fill(seen, seen + n, 0);
  const int min_set = minBumpCells(grid, thesis);
  std::uint8_t* mask = scratch.mask.data();
  if (any_set)
    openMask(g, rampOpeningRadius(grid, ramps), scratch.mask, scratch.mask_counts);
  for (int i = 0; i < n; ++i)
  {
    if (mask[i] && cls[i] == kFloorId)
    {
      cls[i] = kObstacleId;
      hazard[i] = code_value;
    }
    mask[i] = (mask[i] && cls[i] == kRampId) ? 1 : 0;
  }
  // Two passes: the second takes in ramp surfaces that only touch a condemned one (its gentle foot).
  for (int pass = 0; pass < 2; ++pass)
  {
    if (pass == 1)
      std::fill(seen, seen + n, 0);
    for (int seed = 0; seed < n; ++seed)
    {
      if (cls[seed] != kRampId || seen[seed])
        continue;
      // Through bump cells too: noise or the kink at the foot can part the gentle start from the steep rest.
      int head = 0, tail = 0, set = 0;
      queue[tail++] = seed;
      seen[seed] = 1;
      while (head < tail)
      {
        const int i = queue[head++];
        set += mask[i];
        const int r = i % rows, c = i / rows;
        const auto neighbours = g.neighbours4(i, r, c);
        if (pass == 1)
          for (int j : neighbours)
            if (j >= 0 && cls[j] == kObstacleId && hazard[j] == code_value)
              set = n;
        for (int j : neighbours)
          if (j >= 0 && !seen[j] && (cls[j] == kRampId || cls[j] == kBumpId))
          {
            seen[j] = 1;
            queue[tail++] = j;
          }
      }
      int ramp_cells = 0;
      for (int k = 0; k < tail; ++k)
        ramp_cells += cls[queue[k]] == kRampId ? 1 : 0;
      if (set >= std::max({ 1, min_set, ramp_cells / 10 }))
        for (int k = 0; k < tail; ++k)
        {
          cls[queue[k]] = kObstacleId;
          hazard[queue[k]] = code_value;
        }
    }
  }
}
}  // namespace

void markSteepRamps(GridShape g, const GridGeometry& grid, const ThesisParams& thesis, const RampParams& ramps,
                    const Eigen::MatrixXf& slope_rad, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes,
                    Scratch& scratch)
{
  const int n = g.cells();
  const std::uint8_t* cls = classes.data();
  const float* slope = slope_rad.data();
  const float steep = static_cast<float>(ramps.ramp_slope_max_rad);
  const bool any_steep =
      maskTooSteepWithBumps(n, cls, scratch.mask.data(), [&](int i) { return cls[i] == kRampId && slope[i] > steep; });
  condemnRampSurfaces(g, grid, thesis, ramps, any_steep, HazardCode::kSteepRamp, classes, hazard_codes, scratch);
}

void markCrossSlopes(GridShape g, const GridGeometry& grid, const ThesisParams& thesis, const RampParams& ramps,
                     const Eigen::MatrixXf& smooth_m, const Eigen::MatrixXf& slope_rad,
                     const Eigen::MatrixXf* cross_slope_rad, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes,
                     Scratch& scratch)
{
  const int n = g.cells(), rows = g.rows;
  const std::uint8_t* cls = classes.data();
  const float* slope = slope_rad.data();
  const float limit = static_cast<float>(ramps.max_cross_slope_rad);
  std::uint8_t* mask = scratch.mask.data();
  int* across_list = scratch.b.data();
  // A cross slope is a surface: only across cells count for the opening (unlike a steep ramp's, whose noise bumps
  // hold it together, a cross slope is judged on the surface itself), so fewer of them than the opening's square
  // holds are edge artefacts of the mean filter (at objects' feet, at the data's edge), and the stage ends there.
  int across_cells = 0;
  for (int i = 0; i < n; ++i)
  {
    // The cross slope is at most the slope: most cells are done with one comparison.
    bool across = false;
    if ((cls[i] == kFloorId || cls[i] == kRampId) && slope[i] > limit)
    {
      across =
          (cross_slope_rad ? cross_slope_rad->data()[i]
                           : classification::crossSlopeAt(smooth_m, grid.resolution_m, i % rows, i / rows)) > limit;
      if (across)
        across_list[across_cells++] = i;
    }
    mask[i] = across ? 1 : 0;
  }
  const int radius = rampOpeningRadius(grid, ramps);
  const int side = 2 * radius + 1;
  if (across_cells < side * side)
    return;
  // So also where no across cell survives the opening's erosion (its square, clipped to the grid, all across): the
  // opening is then empty, and an empty mask condemns nothing (no cell is a cross slope's obstacle before this
  // stage). The squares are read only at the across cells, and most stop at their first cell that is not; past
  // the cost of the full opening the opening decides.
  if (radius > 0)
  {
    const int cols = g.cols;
    long budget = n;
    bool survivor = false;
    for (int k = 0; k < across_cells && !survivor && budget > 0; ++k)
    {
      const int r = across_list[k] % rows, c = across_list[k] / rows;
      const int r0 = std::max(0, r - radius), r1 = std::min(rows, r + radius + 1);
      const int c0 = std::max(0, c - radius), c1 = std::min(cols, c + radius + 1);
      bool full = true;
      for (int cc = c0; cc < c1 && full; ++cc)
        for (int rr = r0; rr < r1 && full; ++rr)
        {
          --budget;
          full = mask[rr + cc * rows] != 0;
        }
      survivor = full;
    }
    if (!survivor && budget > 0)
      return;
  }
  condemnRampSurfaces(g, grid, thesis, ramps, true, HazardCode::kCrossSlope, classes, hazard_codes, scratch);
}

}  // namespace classifier
}  // namespace floor_features
