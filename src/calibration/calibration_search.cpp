// The floor search for any depth camera and mount (FloorModeChoice::kNearestSurface).
//
// The thesis's method looks for the floor's tilt in one image band with one pixel baseline, then takes the
// fullest height: it works for a Kinect 1 m up and 30-50 deg down. Low, near-horizontal mounts see the floor
// only in the bottom of the image and far away, noisy cameras smear its heights, and where box fronts or walls
// face the camera the fullest surface is not the floor at all. Here:
//  1. Local normals on a grid over the whole image (any resolution: the grid has a fixed number of columns),
//     each weighted by how well its baseline resolves it against the depth noise at its range.
//  2. Their pitch/roll histogram's peaks are the tilts of the planar surfaces in view; for each, a height
//     histogram of the samples facing that way gives the surfaces of that tilt (floor, treads, box tops).
//  3. Each surface is refined on dense points: gated by the noise its own points show (depth noise moves a
//     point along its ray, so far floor at a grazing angle stays near its plane), and image blocks whose mean
//     residual stands out from that noise (a ramp's start, a mat, a lower level's edge) are cut off.
//  4. The floor is the surface the robot stands on: the one that holds the bottom of the view (the nearest rays
//     down); a lower surface of the same tilt that comes as near is the floor around a box or a table top. A
//     surface farther away (a ramp, a lower level, a box top, a wall) never replaces it.
//  5. What does not pass (seen from above, its own normals, what lies below it) is refused with the reason; the
//     search never falls back to a surface farther up the image.
#include "floor_features/common/angles.h"

#include "calibration_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace floor_features
{
namespace calibration_detail
{
namespace
{

/// The noise prior before a surface has shown its own: the parameters' range coefficient (Kinect-like).
DepthNoiseModel priorNoise(const CalibrationParams& params)
{
  DepthNoiseModel noise;
  noise.a_m = params.min_noise_sigma_m;
  noise.b_per_m = params.range_noise_coeff_per_m;
  return noise;
}

struct NormalSample
{
  Eigen::Vector3f point;
  Eigen::Vector3f normal;  ///< toward the camera
  float weight = 0.0f;     ///< 1 / (angular sigma² + floor)
  double pitch = 0.0;      ///< the camera pitch this normal would mean as the floor's [rad]
  double roll = 0.0;
};

/// A valid point's image position on the dense grid.
struct DensePoint
{
  Eigen::Vector3f point;
  int row = 0;  ///< dense grid row
  int col = 0;
};

struct DenseGrid
{
  int stride = 1;
  int rows = 0;
  int cols = 0;
  std::vector<DensePoint> points;
  std::vector<int> lowest_in_column;  ///< per grid column, indices of its lowest valid points (bottom of the view)
};

std::vector<NormalSample> sampleNormals(const OrganizedCloud& cloud, const CalibrationParams& params)
{
  const int stride = std::max(1, cloud.width / std::max(1, params.normal_sample_columns));
  const DepthNoiseModel prior = priorNoise(params);
  const float max_range = static_cast<float>(params.max_range_m);
  std::vector<NormalSample> samples;
  samples.reserve(static_cast<std::size_t>(cloud.width / stride + 1) *
                  static_cast<std::size_t>(cloud.height / stride + 1));
  for (int row = stride; row + stride < cloud.height; row += stride)
    for (int col = stride; col + stride < cloud.width; col += stride)
    {
      const Eigen::Vector3f& p = cloud.at(row, col);
      const Eigen::Vector3f& left = cloud.at(row, col - stride);
      const Eigen::Vector3f& right = cloud.at(row, col + stride);
      const Eigen::Vector3f& up = cloud.at(row - stride, col);
      const Eigen::Vector3f& down = cloud.at(row + stride, col);
      if (!p.allFinite() || !left.allFinite() || !right.allFinite() || !up.allFinite() || !down.allFinite() ||
          p.z() > max_range)
        continue;
      // A depth edge between the neighbours is no surface.
      const float jump = 0.05f * p.z() + 4.0f * static_cast<float>(prior.sigmaM(p.z()));
      if (std::fabs(left.z() - p.z()) > jump || std::fabs(right.z() - p.z()) > jump ||
          std::fabs(up.z() - p.z()) > jump || std::fabs(down.z() - p.z()) > jump)
        continue;
      const Eigen::Vector3f across = right - left;
      const Eigen::Vector3f along = down - up;
      Eigen::Vector3f n = across.cross(along);
      const float norm = n.norm();
      if (!(norm > 0.0f))
        continue;
      n /= norm;
      if (n.dot(p) > 0.0f)
        n = -n;
      const double baseline = 0.5 * std::min(across.norm(), along.norm());
      const double sigma = prior.sigmaM(p.z()) * 1.4142135623730951 / std::max(baseline, 1e-4);
      NormalSample s;
      s.point = p;
      s.normal = n;
      s.weight = static_cast<float>(1.0 / (sigma * sigma + 0.0004));  // angular floor 1.1 deg
      s.pitch = std::asin(std::max(-1.0f, std::min(1.0f, -n.z())));
      s.roll = std::atan2(static_cast<double>(n.x()), static_cast<double>(-n.y()));
      samples.push_back(s);
    }
  return samples;
}

DenseGrid densePoints(const OrganizedCloud& cloud, const CalibrationParams& params)
{
  DenseGrid grid;
  grid.stride = std::max(1, cloud.width / std::max(1, params.dense_sample_columns));
  grid.rows = cloud.height / grid.stride;
  grid.cols = cloud.width / grid.stride;
  grid.points.reserve(static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.cols));
  const float max_range = static_cast<float>(params.max_range_m);
  std::vector<std::vector<int>> by_column(static_cast<std::size_t>(grid.cols));
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c)
    {
      const Eigen::Vector3f& p = cloud.at(r * grid.stride, c * grid.stride);
      if (!p.allFinite() || !(p.z() > 0.0f) || p.z() > max_range)
        continue;
      by_column[static_cast<std::size_t>(c)].push_back(static_cast<int>(grid.points.size()));
      grid.points.push_back({ p, r, c });
    }
  // The bottom of the view: the lowest few valid points of every column (an eighth of a column's points, at
  // least 2), where a camera looking anywhere between level and straight down sees what is nearest below it.
  for (const std::vector<int>& column : by_column)
  {
    const std::size_t take = std::min(column.size(), std::max<std::size_t>(2, column.size() / 8));
    grid.lowest_in_column.insert(grid.lowest_in_column.end(), column.end() - static_cast<std::ptrdiff_t>(take),
                                 column.end());
  }
  return grid;
}

/// Peaks of a histogram (2-D, row-major rows x cols), strongest first, each the maximum within `radius` bins
/// and at least `min_fraction` of the strongest.
std::vector<int> histogramPeaks(const std::vector<double>& hist, int rows, int cols, int radius, double min_fraction,
                                int max_peaks)
{
  std::vector<double> smooth(hist.size(), 0.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      double sum = 0.0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc)
        {
          const int rr = r + dr, cc = c + dc;
          if (rr >= 0 && rr < rows && cc >= 0 && cc < cols)
            sum += hist[static_cast<std::size_t>(rr * cols + cc)];
        }
      smooth[static_cast<std::size_t>(r * cols + c)] = sum;
    }
  const double top = smooth.empty() ? 0.0 : *std::max_element(smooth.begin(), smooth.end());
  std::vector<int> peaks;
  if (!(top > 0.0))
    return peaks;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
    {
      const double v = smooth[static_cast<std::size_t>(r * cols + c)];
      if (v < min_fraction * top)
        continue;
      bool is_max = true;
      for (int dr = -radius; dr <= radius && is_max; ++dr)
        for (int dc = -radius; dc <= radius; ++dc)
        {
          const int rr = r + dr, cc = c + dc;
          if ((dr == 0 && dc == 0) || rr < 0 || rr >= rows || cc < 0 || cc >= cols)
            continue;
          const double w = smooth[static_cast<std::size_t>(rr * cols + cc)];
          // Ties go to the first bin in scan order.
          if (w > v || (w == v && (dr < 0 || (dr == 0 && dc < 0))))
          {
            is_max = false;
            break;
          }
        }
      if (is_max)
        peaks.push_back(r * cols + c);
    }
  std::sort(peaks.begin(), peaks.end(), [&smooth](int l, int r) { return smooth[l] > smooth[r]; });
  if (static_cast<int>(peaks.size()) > max_peaks)
    peaks.resize(static_cast<std::size_t>(max_peaks));
  return peaks;
}

/// Tilts of the planar surfaces in view: weighted mean normals around the histogram's peaks.
std::vector<Eigen::Vector3d> surfaceTilts(const std::vector<NormalSample>& samples, const CalibrationParams& params)
{
  const double bin = params.normal_bin_rad;
  const double pitch_lo = params.min_pitch_rad, pitch_hi = params.max_pitch_rad;
  const double roll_lim = params.max_abs_roll_rad;
  const int rows = std::max(1, static_cast<int>(std::ceil((pitch_hi - pitch_lo) / bin)));
  const int cols = std::max(1, static_cast<int>(std::ceil(2.0 * roll_lim / bin)));
  std::vector<double> hist(static_cast<std::size_t>(rows * cols), 0.0);
  std::vector<int> sample_bin(samples.size(), -1);
  for (std::size_t i = 0; i < samples.size(); ++i)
  {
    const NormalSample& s = samples[i];
    if (s.pitch < pitch_lo || s.pitch >= pitch_hi || std::fabs(s.roll) >= roll_lim)
      continue;
    const int r = std::min(rows - 1, static_cast<int>((s.pitch - pitch_lo) / bin));
    const int c = std::min(cols - 1, static_cast<int>((s.roll + roll_lim) / bin));
    sample_bin[i] = r * cols + c;
    hist[static_cast<std::size_t>(sample_bin[i])] += s.weight;
  }
  std::vector<Eigen::Vector3d> tilts;
  for (int peak : histogramPeaks(hist, rows, cols, 2, 0.02, params.max_surfaces))
  {
    const int pr = peak / cols, pc = peak % cols;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < samples.size(); ++i)
    {
      if (sample_bin[i] < 0)
        continue;
      const int r = sample_bin[i] / cols, c = sample_bin[i] % cols;
      if (std::abs(r - pr) <= 1 && std::abs(c - pc) <= 1)
        sum += static_cast<double>(samples[i].weight) * samples[i].normal.cast<double>();
    }
    if (sum.norm() > 0.0)
      tilts.push_back(sum.normalized());
  }
  return tilts;
}

/// A planar surface being tested as the floor.
struct Surface
{
  Plane plane;
  Plane first_plane;                          ///< from the histograms, before the refinement
  DepthNoiseModel noise;                      ///< measured on its own points: the gate
  DepthNoiseModel near_noise;                 ///< measured on its nearer half: the block cut
  std::vector<std::uint8_t> inlier;           ///< per dense point
  std::vector<Eigen::Vector3f> points;        ///< its points
  std::vector<Eigen::Vector3f> first_points;  ///< the first gated selection (the thesis's step 4 counterpart)
  std::size_t bottom = 0;                     ///< bottom-of-view points it holds
  double nearest_m = 0.0;                     ///< nearest of its points, horizontally from below the camera [m]
};

/// Surfaces of one tilt: peaks of the height histogram of the samples facing that way.
std::vector<Plane> surfacesOfTilt(const std::vector<NormalSample>& samples, const Eigen::Vector3d& tilt,
                                  const CalibrationParams& params)
{
  const double cos_tol = std::cos(params.surface_normal_tolerance_rad);
  const double bin = params.height_bin_m;
  const int bins = static_cast<int>(std::ceil((params.max_height_m + 0.5) / bin));
  std::vector<double> hist(static_cast<std::size_t>(bins), 0.0);
  std::vector<double> height_sum(static_cast<std::size_t>(bins), 0.0);
  const Eigen::Vector3f n = tilt.cast<float>();
  for (const NormalSample& s : samples)
  {
    if (static_cast<double>(s.normal.dot(n)) < cos_tol)
      continue;
    const double h = -static_cast<double>(n.dot(s.point));
    if (!(h > 0.0) || h >= bins * bin)
      continue;
    const int b = static_cast<int>(h / bin);
    hist[static_cast<std::size_t>(b)] += s.weight;
    height_sum[static_cast<std::size_t>(b)] += s.weight * h;
  }
  std::vector<Plane> planes;
  for (int peak : histogramPeaks(hist, 1, bins, 3, 0.1, 3))
  {
    double w = 0.0, hw = 0.0;
    for (int b = std::max(0, peak - 1); b <= std::min(bins - 1, peak + 1); ++b)
    {
      w += hist[static_cast<std::size_t>(b)];
      hw += height_sum[static_cast<std::size_t>(b)];
    }
    Plane plane;
    plane.normal = tilt;
    plane.d = hw / w;
    planes.push_back(plane);
  }
  return planes;
}

/// The dense points near a plane, gated by the surface's noise (perpendicular sigmas).
void gate(const DenseGrid& grid, const Plane& plane, const DepthNoiseModel& noise, const CalibrationParams& params,
          std::vector<std::uint8_t>& inlier)
{
  inlier.assign(grid.points.size(), 0);
  const Eigen::Vector3f n = plane.normal.cast<float>();
  const float d = static_cast<float>(plane.d);
  for (std::size_t i = 0; i < grid.points.size(); ++i)
  {
    const Eigen::Vector3f& p = grid.points[i].point;
    const float r = n.dot(p) + d;
    const double sigma = perpendicularSigma(noise, p.z(), plane.d, params.min_noise_sigma_m);
    inlier[i] = std::fabs(r) <= std::max(0.5 * params.refine_min_gate_m, params.refine_gate_sigmas * sigma);
  }
}

/// Image blocks (8 x 8 dense points) of the inliers whose mean residual stands out from the noise are cut off.
void cutRaisedBlocks(const DenseGrid& grid, const Plane& plane, const DepthNoiseModel& noise,
                     const CalibrationParams& params, std::vector<std::uint8_t>& inlier)
{
  constexpr int kBlock = 8;
  // Depth noise is correlated over a few pixels (stereo and structured-light matching windows): a block of 64
  // dense points holds about 8 independent samples; a 1 mm floor for unmodelled bias (lens, quantisation).
  constexpr double kIndependentFraction = 0.125;
  constexpr double kBiasFloorM = 0.001;
  const int brows = grid.rows / kBlock + 1, bcols = grid.cols / kBlock + 1;
  std::vector<double> sum(static_cast<std::size_t>(brows * bcols), 0.0), var(sum.size(), 0.0);
  std::vector<int> count(sum.size(), 0);
  const Eigen::Vector3f n = plane.normal.cast<float>();
  const float d = static_cast<float>(plane.d);
  for (std::size_t i = 0; i < grid.points.size(); ++i)
  {
    if (!inlier[i])
      continue;
    const DensePoint& q = grid.points[i];
    const std::size_t b = static_cast<std::size_t>((q.row / kBlock) * bcols + q.col / kBlock);
    sum[b] += n.dot(q.point) + d;
    const double s = perpendicularSigma(noise, q.point.z(), plane.d, params.min_noise_sigma_m);
    var[b] += s * s;
    ++count[b];
  }
  std::vector<std::uint8_t> cut(sum.size(), 0);
  for (std::size_t b = 0; b < sum.size(); ++b)
  {
    if (count[b] == 0)
      continue;
    const double c = count[b];
    const double sigma_mean = std::sqrt(var[b] / c / std::max(1.0, kIndependentFraction * c)) + kBiasFloorM;
    cut[b] = std::fabs(sum[b] / c) > params.block_gate_sigmas * sigma_mean;
  }
  for (std::size_t i = 0; i < grid.points.size(); ++i)
  {
    const DensePoint& q = grid.points[i];
    if (inlier[i] && cut[static_cast<std::size_t>((q.row / kBlock) * bcols + q.col / kBlock)])
      inlier[i] = 0;
  }
}

std::vector<Eigen::Vector3f> selected(const DenseGrid& grid, const std::vector<std::uint8_t>& inlier)
{
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < grid.points.size(); ++i)
    if (inlier[i])
      points.push_back(grid.points[i].point);
  return points;
}

PlaneFit fitWithNoise(const std::vector<Eigen::Vector3f>& points, const Plane& plane, const DepthNoiseModel& noise,
                      const CalibrationParams& params)
{
  return fitPlaneWeighted(points,
                          [&](const Eigen::Vector3f& p)
                          {
                            const double s = perpendicularSigma(noise, p.z(), plane.d, params.min_noise_sigma_m);
                            return 1.0 / (s * s);
                          });
}

/// Horizontal distance of a point from the camera's foot on `plane` [m].
double horizontalDistance(const Plane& plane, const Eigen::Vector3f& p)
{
  const Eigen::Vector3d q = p.cast<double>();
  const Eigen::Vector3d on_plane = q - plane.signedDistance(q) * plane.normal;
  return (on_plane + plane.d * plane.normal).norm();
}

/// The points nearer than their median depth. The noise is measured there and extrapolated: the far bands of a
/// surface are where something else (a ramp's rise, a lower level's edge) can hold most of its points, and a noise
/// measured on them would widen the gate to take still more.
std::vector<Eigen::Vector3f> nearerHalf(const std::vector<Eigen::Vector3f>& points)
{
  std::vector<double> z;
  z.reserve(points.size());
  for (const Eigen::Vector3f& p : points)
    z.push_back(p.z());
  const double half = median(z);
  std::vector<Eigen::Vector3f> nearer;
  nearer.reserve(points.size() / 2 + 1);
  for (const Eigen::Vector3f& p : points)
    if (p.z() <= half)
      nearer.push_back(p);
  return nearer;
}

/// Gate, fit, measure the noise, cut raised blocks, until the selection settles. False when it falls apart.
bool refineSurface(const DenseGrid& grid, const Plane& start, const CalibrationParams& params, Surface& surface)
{
  surface.first_plane = start;
  surface.plane = start;
  surface.noise = priorNoise(params);
  surface.near_noise = surface.noise;
  // Four rounds settle the selection (the cuts keep it from converging exactly); the nearer-half pass below
  // then fixes the plane.
  const int iterations = std::max(2, std::min(4, params.refine_iterations));
  std::size_t previous = 0;
  for (int it = 0; it < iterations; ++it)
  {
    gate(grid, surface.plane, surface.noise, params, surface.inlier);
    if (it > 0)
      cutRaisedBlocks(grid, surface.plane, surface.near_noise, params, surface.inlier);
    surface.points = selected(grid, surface.inlier);
    if (it == 0)
      surface.first_points = surface.points;
    // A seed that gathers less than a quarter of the points a floor needs is no floor: not refined further.
    if (surface.points.size() * 4 < params.min_floor_points || surface.points.size() < 3)
      return false;
    const PlaneFit fit = fitWithNoise(surface.points, surface.plane, surface.noise, params);
    if (!fit.ok)
      return false;
    const double change =
        angleBetweenVectors(fit.plane.normal, surface.plane.normal) + std::fabs(fit.plane.d - surface.plane.d);
    surface.plane = fit.plane;
    DepthNoiseModel measured = surface.noise;
    measureNoise(surface.points, surface.plane, measured);
    if (measured.measured)
      surface.noise = measured;
    DepthNoiseModel near = surface.noise;
    measureNoise(nearerHalf(surface.points), surface.plane, near);
    // The nearer half's noise, extrapolated, never above the whole surface's.
    surface.near_noise = near.measured && near.sigmaM(2.0) < surface.noise.sigmaM(2.0) ? near : surface.noise;
    // A loose fit through several surfaces measures a wide spread, whose wider gate takes still more: the gate
    // never widens past the noisiest camera's (the acceptance limits).
    surface.noise.a_m = std::min(surface.noise.a_m, params.max_noise_a_m);
    surface.noise.b_per_m = std::min(surface.noise.b_per_m, params.max_noise_b_per_m);
    if (it > 1 && surface.points.size() == previous && change < 1e-7)
      break;
    previous = surface.points.size();
  }
  gate(grid, surface.plane, surface.noise, params, surface.inlier);
  cutRaisedBlocks(grid, surface.plane, surface.near_noise, params, surface.inlier);
  surface.points = selected(grid, surface.inlier);
  if (surface.points.size() < 6)
    return false;
  // The floor is continuous with its nearest part: the plane through the nearer half (by horizontal distance)
  // decides, and farther blocks that leave it (a ramp rising, a mat) are cut against that plane, so they cannot
  // tilt it toward themselves.
  std::vector<double> distances;
  distances.reserve(surface.points.size());
  for (const Eigen::Vector3f& p : surface.points)
    distances.push_back(horizontalDistance(surface.plane, p));
  const double half = median(distances);
  std::vector<Eigen::Vector3f> nearer;
  nearer.reserve(surface.points.size() / 2 + 1);
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    if (distances[i] <= half)
      nearer.push_back(surface.points[i]);
  const PlaneFit near_fit = fitWithNoise(nearer, surface.plane, surface.noise, params);
  if (!near_fit.ok)
    return false;
  gate(grid, near_fit.plane, surface.noise, params, surface.inlier);
  cutRaisedBlocks(grid, near_fit.plane, surface.near_noise, params, surface.inlier);
  surface.points = selected(grid, surface.inlier);
  const PlaneFit fit = fitWithNoise(surface.points, near_fit.plane, surface.noise, params);
  if (!fit.ok)
    return false;
  surface.plane = fit.plane;
  return surface.points.size() >= 3;
}

double nearestDistance(const Surface& surface)
{
  std::vector<double> distances;
  distances.reserve(surface.points.size());
  for (const Eigen::Vector3f& p : surface.points)
    distances.push_back(horizontalDistance(surface.plane, p));
  if (distances.empty())
    return 0.0;
  // The 2nd percentile: a few stray points nearer decide nothing.
  const std::size_t k = distances.size() / 50;
  std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k), distances.end());
  return distances[k];
}

}  // namespace

bool refineFromPlane(const OrganizedCloud& cloud, const Plane& start, const CalibrationParams& params, Plane& plane,
                     std::vector<Eigen::Vector3f>& floor_points)
{
  if (!cloud.isOrganized())
    return false;
  const DenseGrid grid = densePoints(cloud, params);
  Surface surface;
  if (grid.points.empty() || !refineSurface(grid, start, params, surface) ||
      surface.points.size() < params.min_floor_points)
    return false;
  plane = surface.plane;
  floor_points = std::move(surface.points);
  return true;
}

bool fitFloorPoints(const std::vector<Eigen::Vector3f>& points, const CalibrationParams& params, Plane& plane,
                    DepthNoiseModel& noise, std::vector<Eigen::Vector3f>& inliers)
{
  noise = priorNoise(params);
  inliers = points;
  PlaneFit fit = fitPlaneWeighted(points, [](const Eigen::Vector3f&) { return 1.0; });
  if (!fit.ok)
    return false;
  for (int it = 0; it < 4; ++it)
  {
    DepthNoiseModel measured = noise;
    measureNoise(inliers, fit.plane, measured);
    if (measured.measured)
      noise = measured;
    const PlaneFit next = fitWithNoise(inliers, fit.plane, noise, params);
    if (!next.ok)
      return false;
    fit = next;
    // Outliers of the accumulated points (a frame's stray selection) go; the frames' own cuts stand.
    std::vector<Eigen::Vector3f> kept;
    kept.reserve(points.size());
    for (const Eigen::Vector3f& p : points)
    {
      const double sigma = perpendicularSigma(noise, p.z(), fit.plane.d, params.min_noise_sigma_m);
      if (std::fabs(fit.plane.signedDistance(p.cast<double>())) <=
          std::max(0.5 * params.refine_min_gate_m, params.refine_gate_sigmas * sigma))
        kept.push_back(p);
    }
    if (kept.size() < 3)
      return false;
    inliers.swap(kept);
  }
  plane = fit.plane;
  DepthNoiseModel measured = noise;
  measureNoise(inliers, plane, measured, true);
  if (measured.measured)
    noise = measured;
  return true;
}

FrameResult searchFloor(const OrganizedCloud& cloud, const CalibrationParams& params)
{
  FrameResult result;
  const std::vector<NormalSample> samples = sampleNormals(cloud, params);
  const DenseGrid grid = densePoints(cloud, params);
  if (grid.points.empty())
  {
    result.reason = "no valid points in the image (all NaN?)";
    return result;
  }
  // 1-2: the planar surfaces in view.
  std::vector<Surface> surfaces;
  for (const Eigen::Vector3d& tilt : surfaceTilts(samples, params))
    for (const Plane& start : surfacesOfTilt(samples, tilt, params))
    {
      Surface surface;
      if (!refineSurface(grid, start, params, surface))
        continue;
      bool duplicate = false;
      for (const Surface& other : surfaces)
        duplicate = duplicate ||
                    (angleBetweenVectors(other.plane.normal, surface.plane.normal) < params.parallel_tolerance_rad &&
                     std::fabs(other.plane.d - surface.plane.d) < 2.0 * params.height_bin_m);
      if (!duplicate)
        surfaces.push_back(std::move(surface));
    }
  if (surfaces.empty())
  {
    result.reason = "no planar surface that could be the floor (pitch " + degrees(params.min_pitch_rad) + ".." +
                    degrees(params.max_pitch_rad) + ", roll within +-" + degrees(params.max_abs_roll_rad) +
                    ") in view: a wall-only view?";
    result.roi_points.reserve(grid.points.size());
    for (const DensePoint& q : grid.points)
      result.roi_points.push_back(q.point);
    return result;
  }
  // 4: the surface holding the bottom of the view.
  // Each bottom point goes to the surface it lies nearest to (in metres: a loose fit through several surfaces
  // has wide gates, and must not win the points its neighbours fit better).
  for (Surface& s : surfaces)
  {
    s.bottom = 0;
    s.nearest_m = nearestDistance(s);
  }
  for (int i : grid.lowest_in_column)
  {
    const Eigen::Vector3d p = grid.points[static_cast<std::size_t>(i)].point.cast<double>();
    Surface* best = nullptr;
    double best_residual = 0.0;
    for (Surface& s : surfaces)
    {
      const double r = std::fabs(s.plane.signedDistance(p));
      if (s.inlier[static_cast<std::size_t>(i)] && (!best || r < best_residual))
      {
        best = &s;
        best_residual = r;
      }
    }
    if (best)
      ++best->bottom;
  }
  std::size_t floor = 0;
  for (std::size_t i = 1; i < surfaces.size(); ++i)
    if (surfaces[i].bottom > surfaces[floor].bottom ||
        (surfaces[i].bottom == surfaces[floor].bottom && surfaces[i].points.size() > surfaces[floor].points.size()))
      floor = i;
  // A lower surface of the same tilt that comes as near is the floor around a box or table top.
  for (bool moved = true; moved;)
  {
    moved = false;
    for (std::size_t i = 0; i < surfaces.size(); ++i)
    {
      const Surface& s = surfaces[i];
      const Surface& f = surfaces[floor];
      if (i == floor || angleBetweenVectors(s.plane.normal, f.plane.normal) > params.parallel_tolerance_rad ||
          s.plane.d < f.plane.d + params.height_bin_m || s.points.size() * 4 < f.points.size())
        continue;
      if (s.nearest_m <= f.nearest_m + params.platform_margin_m)
      {
        floor = i;
        moved = true;
        break;
      }
    }
  }
  Surface& f = surfaces[floor];
  // The view the floor could be in: every point below its horizon.
  const Eigen::Vector3f n = f.plane.normal.cast<float>();
  std::size_t below = 0;
  for (const DensePoint& q : grid.points)
  {
    const float height_of_ray = n.dot(q.point);  // < 0: the ray goes down
    if (!(height_of_ray < 0.0f))
      continue;
    result.roi_points.push_back(q.point);
    const double r = height_of_ray + f.plane.d;
    const double sigma = perpendicularSigma(f.noise, q.point.z(), f.plane.d, params.min_noise_sigma_m);
    if (r < -std::max(params.below_margin_m, 4.0 * sigma))
      ++below;
  }
  result.plane = f.plane;
  result.thesis_plane = f.first_plane;
  result.thesis_points = f.first_points;
  result.floor_points = f.points;
  result.angle_estimate_rad = pitchFromPlane(f.first_plane);
  result.height_estimate_m = f.first_plane.d;
  result.nearest_floor_m = f.nearest_m;
  result.below_fraction =
      result.roi_points.empty() ? 0.0 : static_cast<double>(below) / static_cast<double>(result.roi_points.size());

  // 5: plausibility. Its own points' local normals must agree with it: an envelope through a staircase's nosings
  // holds treads, whose normals lean by the incline (risers, 90 deg off, and edges are left out).
  Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
  constexpr float kCos45 = 0.70710678f;
  for (const NormalSample& s : samples)
    if (std::fabs(n.dot(s.point) + static_cast<float>(f.plane.d)) <=
            3.0f * static_cast<float>(perpendicularSigma(f.noise, s.point.z(), f.plane.d, params.min_noise_sigma_m)) &&
        s.normal.dot(n) > kCos45)
      mean_normal += static_cast<double>(s.weight) * s.normal.cast<double>();
  const double normal_disagreement =
      mean_normal.norm() > 0.0 ? angleBetweenVectors(mean_normal.normalized(), f.plane.normal) : 0.0;
  std::ostringstream why;
  const std::string where = "the nearest surface below the camera (pitch " + degrees(pitchFromPlane(f.plane)) + ", " +
                            std::to_string(f.plane.d).substr(0, 5) + " m down)";
  if (normal_disagreement > params.max_normal_disagreement_rad)
    why << where << " is not a surface: its points' own normals lean " << degrees(normal_disagreement)
        << " off it (a staircase's incline?)";
  else if (result.below_fraction > params.max_below_fraction)
    why << where << " has " << static_cast<int>(result.below_fraction * 100.0 + 0.5) << "% of the view below it (> "
        << static_cast<int>(params.max_below_fraction * 100.0 + 0.5)
        << "%): a wall or box front taken for the floor, or a lower level ahead";
  if (!why.str().empty())
  {
    result.reason = why.str();
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace calibration_detail
}  // namespace floor_features
