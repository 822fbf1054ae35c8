// Bump evidence at the sensor's own resolution: see pixel_bumps.h.
#include "floor_features/core/classifier/pixel_bumps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace floor_features
{
namespace classifier
{
namespace
{
/// What a pixel is held against: per cell the height it must pass to be tested further and the surface its noise
/// is measured from [m] (NaN: the cell is not tested), and the sensor's noise per depth.
struct RaisedTest
{
  const float* reference_m;    // floor + its kink, or the plateau under it where higher
  const float* raise_above_m;  // floor + the least height that counts
  float sigmas2;               // pixel_bump_sigmas^2
  float a_m, b_per_m;          // sigma_z = a + b z^2 [m]
  float step2_per_m4;          // (q^2 / 12): the quantisation's variance per z^4 [1/m^2]
  std::uint16_t* raised;       // per cell

  /// One pixel: its cell, its base point's height z_base_m, and depth_of(), its depth (optical) when needed. Most
  /// pixels are floor and leave at the first test, with no store.
  template <typename DepthOf>
  inline void add(int cell, float z_base_m, float camera_z_m, DepthOf depth_of) const
  {
    if (!(z_base_m > raise_above_m[cell]))  // NaN: not floor or ramp, or no floor height
      return;
    const float h = z_base_m - reference_m[cell];
    const float depth_m = depth_of();
    const float depth2 = depth_m * depth_m;
    const float sigma_z = a_m + b_per_m * depth2;
    // A depth error moves the point along its ray: vertically by (z_base - camera z) / depth per metre of depth.
    const float ray_vertical = (z_base_m - camera_z_m) / depth_m;
    const float sigma_h2 = ray_vertical * ray_vertical * (sigma_z * sigma_z + step2_per_m4 * depth2 * depth2);
    if (h > 0.0f && h * h > sigmas2 * sigma_h2)
      raised[cell] =
          static_cast<std::uint16_t>(std::min<int>(raised[cell] + 1, std::numeric_limits<std::uint16_t>::max()));
  }
};

/// One pass of a 3-cell min (erode) or max (dilate) along rows (step 1) or columns (step rows); NaN is no data.
template <bool kMax>
void extremum3(GridShape g, const float* in, float* out, bool along_columns)
{
  for (int c = 0; c < g.cols; ++c)
    for (int r = 0; r < g.rows; ++r)
    {
      const int i = r + c * g.rows;
      float best = in[i];
      auto take = [&](float v)
      {
        if (std::isfinite(v) && (!std::isfinite(best) || (kMax ? v > best : v < best)))
          best = v;
      };
      if (along_columns)
      {
        if (c > 0)
          take(in[i - g.rows]);
        if (c + 1 < g.cols)
          take(in[i + g.rows]);
      }
      else
      {
        if (r > 0)
          take(in[i - 1]);
        if (r + 1 < g.rows)
          take(in[i + 1]);
      }
      out[i] = best;
    }
}

/// Morphological opening of the cell means by 3 x 3 cells, separably: erosion then dilation.
void openCells(GridShape g, const Eigen::MatrixXf& means, Eigen::MatrixXf& scratch, Eigen::MatrixXf& opened)
{
  extremum3<false>(g, means.data(), scratch.data(), false);
  extremum3<false>(g, scratch.data(), opened.data(), true);
  extremum3<true>(g, opened.data(), scratch.data(), false);
  extremum3<true>(g, scratch.data(), opened.data(), true);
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
  band_camera_x_m = band_camera_y_m = std::numeric_limits<float>::quiet_NaN();  // none computed yet
  raise_above_m.setConstant(shape.rows, shape.cols, kNaN);
  reference_m.setConstant(shape.rows, shape.cols, kNaN);
  plateau_m.setConstant(shape.rows, shape.cols, kNaN);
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
  const PixelNoise noise = resolvePixelNoise(params.noise, pixels.fx_px);
  if (!noise.active())
    return;
  std::fill(counts.raised.begin(), counts.raised.end(), 0);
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
  // The plateaus: the cells' means opened by 3 x 3 cells (erosion, then dilation). What is wider than two cells
  // keeps its height, edges included; a cord, thinner than a cell, is gone and leaves the floor.
  openCells(g, elevation_m, counts.opening_scratch_m, counts.plateau_m);
  const float* plateau = counts.plateau_m.data();
  float* raise_above = counts.raise_above_m.data();
  float* reference = counts.reference_m.data();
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
      // Its noise is measured from the floor, as far as the mean may be off there (the kink), or from the surface
      // of a low plateau under it (a 5 mm sill, a mat: its pixels are only noise around that).
      reference[i] = tested ? std::max(floor[i] + rounding, std::isfinite(plateau[i]) ? plateau[i] : -1e9f) : kNaN;
      seen[i] = tested ? static_cast<std::uint16_t>(std::min(points[i], 65535.0f)) : 0;
    }
  const float sigmas = static_cast<float>(params.bumps.pixel_bump_sigmas);
  const RaisedTest test { reference,
                          raise_above,
                          sigmas * sigmas,
                          static_cast<float>(noise.a_m),
                          static_cast<float>(noise.b_per_m),
                          static_cast<float>(noise.step_per_m * noise.step_per_m / 12.0),
                          counts.raised.data() };
  // The height map's pixels: their cells and heights, the depth looked up for the few that pass the first test.
  const int* cells = pixels.cells;
  const float* heights = pixels.heights;
  const float camera_z = static_cast<float>(pixels.base_from_camera.translation().z());
  if (pixels.depth)
  {
    const DepthImageView& depth = *pixels.depth;
    const int width = depth.width;
    for (int k = 0; k < pixels.count; ++k)
      if (cells[k] >= 0)
        test.add(cells[k], heights[k], camera_z, [&] { return depth.depthMetres(k / width, k % width); });
  }
  else
  {
    const Eigen::Vector3f* points = pixels.cloud->points.data();
    for (int k = 0; k < pixels.count; ++k)
      if (cells[k] >= 0)
        test.add(cells[k], heights[k], camera_z, [&] { return points[k].z(); });
  }
  counts.patch_area_px = static_cast<float>(noise.patch_px * noise.patch_px);
  counts.counted = true;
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
  std::array<double, kRangeBands> band_seen {}, band_raised {};
  const std::uint8_t* band = counts.band.data();
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      if (seen[i] == 0)
        continue;
      const int b = band[i];
      band_seen[b] += seen[i];
      band_raised[b] += raised[i];
    }
  const double normal_tail = 0.5 * std::erfc(params.pixel_bump_sigmas / std::sqrt(2.0));
  std::array<float, kRangeBands> band_rate {};
  for (int b = 0; b < kRangeBands; ++b)
    band_rate[b] = static_cast<float>(std::max(normal_tail, band_seen[b] > 0.0 ? band_raised[b] / band_seen[b] : 0.0));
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
    std::array<int, kRangeBands + 1> begin {};
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r)
        if (raised[r + c * rows] > 0)
          ++begin[band[r + c * rows] + 1];
    for (int b = 0; b < kRangeBands; ++b)
      begin[b + 1] += begin[b];
    std::array<int, kRangeBands> fill = {};
    float* ratios = counts.clump_ratios.data();
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r)
      {
        const int i = r + c * rows;
        if (raised[i] == 0)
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
      for (int cc = std::max(0, c - 1); cc <= std::min(cols - 1, c + 1); ++cc)
        for (int rr = std::max(0, r - 1); rr <= std::min(rows - 1, r + 1); ++rr)
        {
          box_seen += seen[rr + cc * rows];
          box_raised += raised[rr + cc * rows];
        }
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
