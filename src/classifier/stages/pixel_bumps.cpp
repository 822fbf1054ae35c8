// Bump evidence at the sensor's own resolution: see pixel_bumps.h.
#include "floor_features/classifier/stages/pixel_bumps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace floor_features
{
namespace classifier
{
namespace
{
/// The plateaus are taken again without the raised pixels of cells that hold this many times the raised fraction a
/// window needs (countRaisedPixels says why).
constexpr float kTrimFractions = 2.0f;

/// One pass of a 3-cell min (erode) or max (dilate) along rows (step 1) or columns (step rows). No data is held as
/// +inf for a min and -inf for a max, so it never wins against data: no branch per neighbour.
template <bool kMax>
void extremum3(GridShape g, const float* in, float* out, bool along_columns)
{
  auto best = [](float a, float b) { return kMax ? std::max(a, b) : std::min(a, b); };
  if (along_columns)
  {
    const int rows = g.rows, n = g.cells();
    if (g.cols == 1)
    {
      std::copy(in, in + n, out);
      return;
    }
    for (int i = 0; i < rows; ++i)
      out[i] = best(in[i], in[i + rows]);
    for (int i = rows; i < n - rows; ++i)
      out[i] = best(best(in[i - rows], in[i]), in[i + rows]);
    for (int i = n - rows; i < n; ++i)
      out[i] = best(in[i - rows], in[i]);
    return;
  }
  for (int c = 0; c < g.cols; ++c)
  {
    const float* column_in = in + c * g.rows;
    float* column_out = out + c * g.rows;
    if (g.rows == 1)
    {
      column_out[0] = column_in[0];
      continue;
    }
    column_out[0] = best(column_in[0], column_in[1]);
    for (int r = 1; r + 1 < g.rows; ++r)
      column_out[r] = best(best(column_in[r - 1], column_in[r]), column_in[r + 1]);
    column_out[g.rows - 1] = best(column_in[g.rows - 2], column_in[g.rows - 1]);
  }
}

/// Morphological opening of the cell means by 3 x 3 cells, separably: erosion then dilation. A cell without data
/// takes the extremum of the cells with data around it; NaN where there are none. on_cell(i, opened_i) is called
/// for every cell as its value is final (the caller's per-cell work in the same walk).
template <typename OnCell>
void openCells(GridShape g, const Eigen::MatrixXf& means, Eigen::MatrixXf& scratch, Eigen::MatrixXf& opened,
               OnCell on_cell)
{
  const int n = g.cells();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float* a = scratch.data();
  float* b = opened.data();
  const float* m = means.data();
  for (int i = 0; i < n; ++i)
    b[i] = std::isnan(m[i]) ? kInf : m[i];
  extremum3<false>(g, b, a, false);
  extremum3<false>(g, a, b, true);
  for (int i = 0; i < n; ++i)
    b[i] = b[i] == kInf ? -kInf : b[i];
  extremum3<true>(g, b, a, false);
  extremum3<true>(g, a, b, true);
  for (int i = 0; i < n; ++i)
  {
    b[i] = b[i] == -kInf ? kNaN : b[i];
    on_cell(i, b[i]);
  }
}

/// P(X >= k) for X ~ Poisson(lambda).
double poissonTail(double lambda, int k)
{
  // Large lambda: the normal approximation (with continuity), where e^-lambda would underflow and the sum run long.
  if (lambda > 100.0)
    return 0.5 * std::erfc((k - 0.5 - lambda) / std::sqrt(2.0 * lambda));
  double term = std::exp(-lambda), below = 0.0;
  for (int j = 0; j < k; ++j)
  {
    below += term;
    term *= lambda / (j + 1);
  }
  return std::max(0.0, 1.0 - below);
}

/// Per angle (0, 180 / kLineAngles, ... deg), the cells of a line of kLineCells through the cell: (row, column)
/// offsets.
std::array<std::array<std::array<int, 2>, kLineCells>, kLineAngles> lineOffsets()
{
  std::array<std::array<std::array<int, 2>, kLineCells>, kLineAngles> lines {};
  for (int a = 0; a < kLineAngles; ++a)
  {
    // Steps of one cell along the line's main axis (a 45 deg line reaches the window's corners).
    const double angle = M_PI * a / kLineAngles;
    const double along = std::max(std::fabs(std::cos(angle)), std::fabs(std::sin(angle)));
    for (int k = 0; k < kLineCells; ++k)
    {
      const int step = k - kLineCells / 2;
      lines[a][k] = { static_cast<int>(std::lround(step * std::cos(angle) / along)),
                      static_cast<int>(std::lround(step * std::sin(angle) / along)) };
    }
  }
  return lines;
}

}  // namespace

void PixelBumpCounts::allocate(GridShape shape)
{
  seen.assign(static_cast<std::size_t>(shape.cells()), 0);
  raised.assign(static_cast<std::size_t>(shape.cells()), 0);
  clump_ratios.assign(static_cast<std::size_t>(shape.cells()), 0.0f);
  band.assign(static_cast<std::size_t>(shape.cells()), 0);
  noise_only.assign(static_cast<std::size_t>(shape.cells()), 0);
  tall_pixels.assign(static_cast<std::size_t>(shape.cells()), 0);
  obstacle_base_m.assign(static_cast<std::size_t>(shape.cells()), kNaN);
  grown.assign(static_cast<std::size_t>(shape.cells()), 0);
  band_camera_x_m = band_camera_y_m = std::numeric_limits<float>::quiet_NaN();  // none computed yet
  raise_above_m.assign(static_cast<std::size_t>(shape.cells()) + 1, kNaN);
  reference_m.setConstant(shape.rows, shape.cols, kNaN);
  trimmed_m.setConstant(shape.rows, shape.cols, kNaN);
  plateau_m.setConstant(shape.rows, shape.cols, kNaN);
  floor_reference_m.setConstant(shape.rows, shape.cols, kNaN);
  raised_sum_m.assign(static_cast<std::size_t>(shape.cells()), 0.0f);
  opening_scratch_m.setConstant(shape.rows, shape.cols, kNaN);
  counted = false;
}

void countRaisedPixels(GridShape g, const ClassifierParams& params, const FramePixels& pixels,
                       const Eigen::MatrixXf& elevation_m, const Eigen::MatrixXf& floor_m,
                       const Eigen::MatrixXf& slope_rad, const Eigen::MatrixXf& point_count, const ClassMatrix& classes,
                       PixelBumpCounts& counts)
{
  counts.counted = false;
  const bool have_pixels = pixels.cells && pixels.heights && (pixels.depth || pixels.cloud) &&
                           pixels.count == (pixels.depth ? pixels.depth->width * pixels.depth->height
                                                         : static_cast<int>(pixels.cloud->points.size()));
  if (!have_pixels || !(params.bumps.pixel_bump_sigmas > 0.0))
    return;
  const DepthNoiseModel noise = resolvePixelNoise(params.noise, pixels.fx_px);
  if (!noise.active())
    return;
  // The least height a pixel must stand above its cell's floor-only mean: pixel_bump_min_height_m; where the mean
  // rounds a slope's kink (a ramp's foot or top), what the box filter can lift or lower it by there: a corner of
  // slope s seen through the window w is off by s (w/2 - d)^2 / (2 w) at d from it, where the mean's own slope
  // is s (w/2 - d) / w, so by at most slope w / 4 (and never more than the kink of the steepest drivable ramp).
  const float bump_min = static_cast<float>(params.bumps.pixel_bump_min_height_m);
  const float window_m = static_cast<float>(smoothingWindowM(params.grid, params.thesis));
  const float kink = static_cast<float>(smoothingKinkM(params.grid, params.thesis, params.ramps));
  const std::uint8_t* cls = classes.data();
  const float* floor = floor_m.data();
  const float* slope = slope_rad.data();
  const float* points = point_count.data();
  const float obstacle_min = static_cast<float>(params.regions.bump_max_height_m);
  // The lowest floor-only mean among each cell's 3 x 3 (the floor under an object's pixels there), by a separable
  // erosion into `lowest_floor` (cells without one held as +inf); obstacle_base, the erosion's scratch, is set from it
  // below.
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float* obstacle_base = counts.obstacle_base_m.data();
  float* lowest_floor = counts.opening_scratch_m.data();  // free until the opening below
  for (int i = 0; i < g.cells(); ++i)
    lowest_floor[i] = isLevelCandidate(cls[i]) && std::isfinite(floor[i]) ? floor[i] : kInf;
  extremum3<false>(g, lowest_floor, obstacle_base, false);
  extremum3<false>(g, obstacle_base, lowest_floor, true);
  float* raise_above = counts.raise_above_m.data() + 1;  // raise_above[-1]: no cell, NaN
  float* reference = counts.reference_m.data();
  float* floor_reference = counts.floor_reference_m.data();
  std::uint16_t* seen = counts.seen.data();
  // The cells' range bands change only with the camera's place over the grid (a new calibration).
  const float camera_x = static_cast<float>(pixels.base_from_camera.translation().x());
  const float camera_y = static_cast<float>(pixels.base_from_camera.translation().y());
  if (!(camera_x == counts.band_camera_x_m && camera_y == counts.band_camera_y_m))
  {
    const float top_x = static_cast<float>(params.grid.center_m.x() + 0.5 * params.grid.length_x_m);
    const float left_y = static_cast<float>(params.grid.center_m.y() + 0.5 * params.grid.length_y_m);
    const float res = static_cast<float>(params.grid.resolution_m);
    for (int c = 0; c < g.cols; ++c)
      for (int r = 0; r < g.rows; ++r)
      {
        const float dx = top_x - (r + 0.5f) * res - camera_x, dy = left_y - (c + 0.5f) * res - camera_y;
        counts.band[static_cast<std::size_t>(r + c * g.rows)] = static_cast<std::uint8_t>(
            std::min(kRangeBands - 1, static_cast<int>(std::sqrt(dx * dx + dy * dy) / kRangeBandM)));
      }
    counts.band_camera_x_m = camera_x;
    counts.band_camera_y_m = camera_y;
  }
  for (int c = 0; c < g.cols; ++c)
    for (int r = 0; r < g.rows; ++r)
    {
      const int i = r + c * g.rows;
      // The pixels of a tested cell are its height map points: the same filters.
      const bool tested = isLevelCandidate(cls[i]) && std::isfinite(floor[i]);
      const float rounding = std::isfinite(slope[i]) ? std::min(kink, std::fabs(slope[i]) * window_m / 4.0f) : kink;
      raise_above[i] = tested ? floor[i] + std::max(bump_min, rounding) : kNaN;
      floor_reference[i] = tested ? floor[i] + rounding : kNaN;  // a plateau may lift it, below
      seen[i] = tested ? static_cast<std::uint16_t>(std::min(points[i], 65535.0f)) : 0;
      // An object's pixels above a bump's height over the floor around (below), bump cells' too.
      const bool held = (tested || cls[i] == kBumpId) && lowest_floor[i] < kInf;
      obstacle_base[i] = held ? lowest_floor[i] + obstacle_min : kNaN;
      if (!tested)
        raise_above[i] = obstacle_base[i];
    }
  // The candidates: pixels above their cell's floor by the least height that counts (NaN: not tested). Most pixels
  // are floor and leave at this first test, with no store.
  const int* cells = pixels.cells;
  const float* heights = pixels.heights;
  if (counts.candidates.size() < static_cast<std::size_t>(pixels.count))  // allocates only on a larger image
  {
    counts.candidates.resize(static_cast<std::size_t>(pixels.count));
    counts.candidate_limit2_m2.resize(static_cast<std::size_t>(pixels.count));
  }
  int* candidates = counts.candidates.data();
  int candidate_count = 0;
  for (int k = 0; k < pixels.count; ++k)
  {
    const int cell = cells[k];
    if (heights[k] > raise_above[cell])  // seldom taken
      candidates[candidate_count++] = k;
  }
  // Each candidate's noise variance, times the sigmas asked for.
  const float sigmas = static_cast<float>(params.bumps.pixel_bump_sigmas);
  const auto height_noise = PixelHeightNoise<float>::of(noise, pixels.base_from_camera.translation().z());
  float* limit2 = counts.candidate_limit2_m2.data();
  for (int j = 0; j < candidate_count; ++j)
  {
    const int k = candidates[j];
    limit2[j] = sigmas * sigmas * height_noise.variance(heights[k], pixels.depthM(k));
  }
  // The plateaus: the cells' means opened by 3 x 3 cells (erosion, then dilation). What is wider than two cells keeps
  // its height, edges included (a sill, a mat); a cord, thinner than a cell, is gone and leaves the floor. A candidate
  // is raised when it stands above the plateau under it (or the floor and its kink, where higher) by its noise.
  // With `tall`, also each cell's pixels standing above the floor around it by more than a bump can (bump_max_height_m)
  // and their noise: an object's that the cell's mean may hide (a castor's edge in a cell of floor).
  auto count_raised = [&](const Eigen::MatrixXf& means, std::uint16_t* raised, float* raised_sum_m, std::uint16_t* tall)
  {
    openCells(g, means, counts.opening_scratch_m, counts.plateau_m,
              [&](int i, float plateau)
              {
                reference[i] = floor_reference[i];
                if (std::isfinite(plateau) && plateau > reference[i])
                  reference[i] = plateau;
                raised[i] = 0;
              });
    for (int j = 0; j < candidate_count; ++j)
    {
      const int k = candidates[j], cell = cells[k];
      const float height = heights[k];
      const float h = height - reference[cell];
      if (h > 0.0f && h * h > limit2[j])
      {
        raised[cell] = static_cast<std::uint16_t>(std::min<int>(raised[cell] + 1, 65535));
        if (raised_sum_m)
          raised_sum_m[cell] += height;
      }
      if (tall)
      {
        const float above = height - obstacle_base[cell];
        if (above > 0.0f && above * above > limit2[j])
          tall[cell] = static_cast<std::uint16_t>(std::min<int>(tall[cell] + 1, 65535));
      }
    }
  };
  // Twice: a cord smeared along the rays over a few rows of cells (one lying across on a cell border) lifts its own
  // cells' means into a plateau that hides part of it; so the second time the plateaus are those of the means without
  // the pixels the first found raised, in the cells where they are kTrimFractions times the fraction a window needs.
  // A sill's quantised noise raises that many in a few of its cells at 1 times (door_sill_5mm: 11 false cells in one
  // frame), none at 1.5 times; 2 keeps a margin and frees the cord (recall 0.76 -> 0.90).
  std::uint16_t* raised = counts.raised.data();
  float* raised_sum = counts.raised_sum_m.data();
  std::fill(raised_sum, raised_sum + g.cells(), 0.0f);
  std::uint16_t* tall = counts.tall_pixels.data();
  std::fill(tall, tall + g.cells(), std::uint16_t { 0 });
  count_raised(elevation_m, raised, raised_sum, tall);
  float* trimmed = counts.trimmed_m.data();
  const float trim_fraction = kTrimFractions * static_cast<float>(params.bumps.pixel_bump_min_fraction);
  const float* means = elevation_m.data();
  bool any_trimmed = false;
  for (int i = 0; i < g.cells(); ++i)
  {
    const float rest = points[i] - static_cast<float>(raised[i]);
    const bool trim = raised[i] > 0 && rest > 0.5f && raised[i] >= trim_fraction * points[i];
    trimmed[i] = trim ? (means[i] * points[i] - raised_sum[i]) / rest : means[i];
    any_trimmed = any_trimmed || trim;
  }
  if (any_trimmed)  // else the second count is the first
    count_raised(counts.trimmed_m, raised, nullptr, nullptr);
  counts.patch_area_px = static_cast<float>(noise.correlation_px * noise.correlation_px);
  counts.counted = true;
}

void markObstaclePixelCells(GridShape g, PixelBumpCounts& counts, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes)
{
  if (!counts.counted)
    return;
  const int rows = g.rows, cols = g.cols;
  std::uint8_t* cls = classes.data();
  float* hazard = hazard_codes.data();
  const std::uint16_t* tall = counts.tall_pixels.data();
  const float thin = static_cast<float>(HazardCode::kThinObject);
  auto holds_object = [&](int i)
  { return tall[i] >= kMinObstaclePixels && (isLevelCandidate(cls[i]) || cls[i] == kBumpId); };
  // From the obstacles and the thin objects' cells through the cells that hold such pixels: an object taller than a
  // bump, reaching over cells whose means hide it. One such cell alone is no obstacle (an outlier or two).
  int* queue = counts.grown.data();
  int tail = 0;
  auto take = [&](int j)
  {
    cls[j] = kObstacleId;
    hazard[j] = static_cast<float>(HazardCode::kNone);
    queue[tail++] = j;
  };
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      if (!holds_object(i))
        continue;
      bool seed = hazard[i] == thin;
      g.forEach3x3(r, c, [&](int j) { seed = seed || cls[j] == kObstacleId; });
      if (seed)
        take(i);
    }
  for (int head = 0; head < tail; ++head)
    g.forEach3x3(queue[head] % rows, queue[head] / rows,
                 [&](int j)
                 {
                   if (holds_object(j))
                     take(j);
                 });
}

void markRaisedPixelCells(GridShape g, const BumpTestParams& params, PixelBumpCounts& counts, ClassMatrix& classes)
{
  if (!counts.counted)
    return;
  const int rows = g.rows, cols = g.cols;
  std::uint8_t* cls = classes.data();
  const std::uint16_t* seen = counts.seen.data();
  const std::uint16_t* raised = counts.raised.data();
  // The rate at which floor pixels are raised by the noise alone, measured on this frame per band of range (a
  // sensor's tails are heavier than its sigma says, more so far away), never below the normal tail the sigmas
  // promise. A cord's few hundred pixels hardly move a band's tens of thousands.
  // Without the cells whose 3 x 3 neighbourhood holds an object's evidence (kTrimFractions times the fraction a window
  // needs, in at least kMinRaisedSamples samples): where a drop or the view's edge leaves a band little floor, a
  // cable's pixels would otherwise be most of its raised ones, and raise the rate it is held against.
  // Pixel counts: integers, so in the order of the cells or not the sums are the same.
  std::array<std::int64_t, kRangeBands> band_seen {}, band_raised {};
  std::array<int, kRangeBands + 1> begin {};  // per band + 1, then from it: where the band's clump ratios start
  const std::uint8_t* band = counts.band.data();
  const float object_fraction = kTrimFractions * static_cast<float>(params.pixel_bump_min_fraction);
  const float object_pixels = static_cast<float>(kMinRaisedSamples) * counts.patch_area_px;
  auto box_sums = [&](int r, int c, int& box_seen, int& box_raised)
  {
    box_seen = box_raised = 0;
    g.forEach3x3(r, c,
                 [&](int j)
                 {
                   box_seen += seen[j];
                   box_raised += raised[j];
                 });
  };
  std::uint8_t* noise_only = counts.noise_only.data();
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      noise_only[i] = 0;
      if (seen[i] == 0)
        continue;
      if (raised[i] > 0)
      {
        int box_seen = 0, box_raised = 0;
        box_sums(r, c, box_seen, box_raised);
        if (box_raised >= object_fraction * box_seen && box_raised >= object_pixels)
          continue;
      }
      noise_only[i] = 1;
      const int b = band[i];
      band_seen[b] += seen[i];
      band_raised[b] += raised[i];
      if (raised[i] > 0)
        ++begin[b + 1];
    }
  const double normal_tail = 0.5 * std::erfc(params.pixel_bump_sigmas / std::sqrt(2.0));
  std::array<float, kRangeBands> band_rate {};
  for (int b = 0; b < kRangeBands; ++b)
    band_rate[b] = static_cast<float>(std::max(
        normal_tail, band_seen[b] > 0 ? static_cast<double>(band_raised[b]) / static_cast<double>(band_seen[b]) : 0.0));
  const float inv_patch = 1.0f / counts.patch_area_px;
  // How the noise clusters its raised pixels, measured too: a real sensor's errors are correlated over more than
  // its matching patch (the D415's low-frequency ripple), so its raised pixels come in clumps that a Poisson count
  // of single samples would take for an object. Per band, the median over the cells the raised pixels touch of
  // their count against what independent samples would leave there (lambda / (1 - e^-lambda) given one); the
  // median, so a cord's few dozen cells among hundreds of touched ones do not count. Counts are then taken in
  // clumps of that size.
  std::array<float, kRangeBands> band_clump {};
  band_clump.fill(1.0f);
  {
    for (int b = 0; b < kRangeBands; ++b)
      begin[b + 1] += begin[b];
    std::array<int, kRangeBands> fill = {};
    float* ratios = counts.clump_ratios.data();
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r)
      {
        const int i = r + c * rows;
        if (raised[i] == 0 || !noise_only[i])
          continue;
        const int b = band[i];
        const double lambda = seen[i] * inv_patch * band_rate[b];
        const double given_one = lambda > 1e-6 ? lambda / -std::expm1(-lambda) : 1.0;
        ratios[begin[b] + fill[b]++] = static_cast<float>(raised[i] * inv_patch / given_one);
      }
    for (int b = 0; b < kRangeBands; ++b)
      if (begin[b + 1] - begin[b] >= kMinClumpCells)
      {
        float* mid = ratios + begin[b] + (begin[b + 1] - begin[b]) / 2;
        std::nth_element(ratios + begin[b], mid, ratios + begin[b + 1]);
        band_clump[b] = std::max(1.0f, *mid);
      }
  }
  // A cell the raised pixels touch is a bump when the cells around it hold more of them than the noise explains:
  // a thin object is a line of raised pixels, whatever its angle and phase. The windows: its 3 x 3 neighbourhood
  // (a short or bent piece) and lines of kLineCells cells through it at kLineAngles angles (a cord far away, a pixel or
  // two in each cell, pooled along its length). In independent samples (patches of c x c pixels): at least
  // kMinRaisedSamples, and so many that the noise's Poisson count reaches them with a chance below
  // pixel_bump_false_rate over all the windows tried.
  const double false_rate = params.pixel_bump_false_rate / (1 + kLineAngles);
  const float min_fraction = static_cast<float>(params.pixel_bump_min_fraction);

  static const std::array<std::array<std::array<int, 2>, kLineCells>, kLineAngles> lines = lineOffsets();
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      if (raised[i] == 0 || !isLevelCandidate(cls[i]))
        continue;
      const int b = band[i];
      const double rate = band_rate[b];
      const float per_clump = inv_patch / band_clump[b];
      auto significant = [&](int sum_seen, int sum_raised)
      {
        const int clumps = static_cast<int>(static_cast<float>(sum_raised) * per_clump);
        if (clumps < kMinRaisedSamples || static_cast<float>(sum_raised) < min_fraction * static_cast<float>(sum_seen))
          return false;
        // Up to 2 sigmas above the expected count the tail is above 1 % for any lambda: no need to sum it.
        const double expected = static_cast<double>(sum_seen) * per_clump * rate;
        if (false_rate < 0.01 && clumps <= expected + 2.0 * std::sqrt(expected))
          return false;
        return poissonTail(expected, clumps) < false_rate;
      };
      int box_seen = 0, box_raised = 0;
      box_sums(r, c, box_seen, box_raised);
      bool bump = significant(box_seen, box_raised);
      for (int a = 0; a < kLineAngles && !bump; ++a)
      {
        int line_seen = 0, line_raised = 0;
        for (const auto& offset : lines[a])
        {
          const int rr = r + offset[0], cc = c + offset[1];
          if (rr >= 0 && cc >= 0 && rr < rows && cc < cols)
          {
            line_seen += seen[rr + cc * rows];
            line_raised += raised[rr + cc * rows];
          }
        }
        bump = significant(line_seen, line_raised);
      }
      if (bump)
        cls[i] = kBumpId;
    }
}

}  // namespace classifier
}  // namespace floor_features
