// Floor calibration: thesis appendix B steps 1-5, then a refinement, accumulation, quality figures and
// refusals. The plane fits and the noise measurement are in calibration_fits.cpp.
#include "floor_features/calibration/calibration.h"
#include "floor_features/common/angles.h"
#include "floor_features/common/validation.h"

#include "calibration_internal.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <sstream>

namespace floor_features
{
namespace calibration_detail
{
std::string degrees(double rad)
{
  std::ostringstream out;
  out.precision(3);
  out << rad * kRadToDeg << " deg";
  return out.str();
}

double median(std::vector<double> values)
{
  if (values.empty())
    return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  return values[mid];
}

}  // namespace calibration_detail

namespace
{
using namespace calibration_detail;
constexpr double kHalfPi = 1.5707963267948966;

double noiseSigma(const CalibrationParams& params, float z)
{
  const double range = params.range_noise_coeff_per_m * static_cast<double>(z) * static_cast<double>(z);
  return std::sqrt(params.min_noise_sigma_m * params.min_noise_sigma_m + range * range);
}

// Weighted least squares (weights 1/sigma(z)^2): a depth camera's far points are much noisier than its near
// ones, and the plain fit lets them dominate.
PlaneFit fitPlaneWeightedByRange(const std::vector<Eigen::Vector3f>& points, const CalibrationParams& params)
{
  return fitPlaneWeighted(points,
                          [&params](const Eigen::Vector3f& p)
                          {
                            const double sigma = noiseSigma(params, p.z());
                            return 1.0 / (sigma * sigma);
                          });
}

// The ROI points near the plane, then the weighted fit through them, until the selection settles.
PlaneFit refine(const std::vector<Eigen::Vector3f>& roi, const Plane& start, const CalibrationParams& params,
                std::vector<Eigen::Vector3f>& inliers, std::vector<std::size_t>* inlier_indices = nullptr)
{
  PlaneFit fit;
  fit.ok = true;
  fit.plane = start;
  std::size_t previous = 0;
  const int iterations = std::max(1, params.refine_iterations);
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    inliers.clear();
    if (inlier_indices)
      inlier_indices->clear();
    const Eigen::Vector3f n = fit.plane.normal.cast<float>();
    const float d = static_cast<float>(fit.plane.d);
    for (std::size_t i = 0; i < roi.size(); ++i)
    {
      const Eigen::Vector3f& p = roi[i];
      const double gate = std::max(params.refine_min_gate_m, params.refine_gate_sigmas * noiseSigma(params, p.z()));
      if (std::fabs(n.dot(p) + d) <= gate)
      {
        inliers.push_back(p);
        if (inlier_indices)
          inlier_indices->push_back(i);
      }
    }
    if (params.refine_iterations <= 0)
      break;
    const PlaneFit next = fitPlaneWeightedByRange(inliers, params);
    if (!next.ok)
      return next;
    const double change =
        angleBetweenVectors(next.plane.normal, fit.plane.normal) + std::fabs(next.plane.d - fit.plane.d);
    fit = next;
    if (inliers.size() == previous && change < 1e-7)
      break;
    previous = inliers.size();
  }
  return fit;
}

// Height-mode windows (3 bins) in the order they are tried as the floor.
std::vector<int> floorCandidates(const std::vector<std::size_t>& windows, const CalibrationParams& params)
{
  std::vector<int> order;
  if (windows.empty())
    return order;
  const int fullest = static_cast<int>(std::max_element(windows.begin(), windows.end()) - windows.begin());
  if (params.floor_mode == FloorModeChoice::kLowestWellPopulated)
  {
    const double needed = params.min_mode_fraction * static_cast<double>(windows[fullest]);
    const int n = static_cast<int>(windows.size());
    // Heights grow downward from the camera: the highest bin index is the lowest surface.
    for (int i = n - 1; i >= 0; --i)
    {
      const std::size_t w = windows[i];
      const bool peak = (i == 0 || w >= windows[i - 1]) && (i == n - 1 || w > windows[i + 1]);
      if (i == fullest || (peak && static_cast<double>(w) >= needed))
        order.push_back(i);
    }
  }
  else
  {
    order.push_back(fullest);
  }
  return order;
}

/// The valid ROI points of a frame with their image positions.
struct RoiData
{
  std::vector<Eigen::Vector3f> points;
  std::vector<int> rows;
  std::vector<int> cols;
  std::vector<float> local_slope_rad;  ///< atan2 slope against verify_slope_rows above, NaN when unknown
};

// Column slope angle between p (lower) and q (above it): the pitch for a level floor. Full circle, so
// risers (90 deg + pitch) and overhangs stay distinguishable; NaN without q.
double columnSlope(const Eigen::Vector3f& p, const Eigen::Vector3f& q)
{
  if (!q.allFinite())
    return std::numeric_limits<double>::quiet_NaN();
  // Going up the image the floor recedes (dz > 0) and rises in the image (dy > 0).
  return std::atan2(static_cast<double>(p.y()) - q.y(), static_cast<double>(q.z()) - p.z());
}

// Steps 2-3 at one baseline: angles in 0..90 deg binned; the fullest bin and its neighbours averaged.
bool estimateAngle(const OrganizedCloud& cloud, const RoiData& roi, int baseline_rows, const CalibrationParams& params,
                   double& angle)
{
  const double bin_rad = kHalfPi / params.angle_bins;
  std::vector<std::size_t> counts(static_cast<std::size_t>(params.angle_bins), 0);
  std::vector<double> sums(static_cast<std::size_t>(params.angle_bins), 0.0);
  for (std::size_t i = 0; i < roi.points.size(); ++i)
  {
    const int above = roi.rows[i] - baseline_rows;
    if (above < 0)
      continue;
    const double a = columnSlope(roi.points[i], cloud.at(above, roi.cols[i]));
    if (!(a >= 0.0 && a < kHalfPi))
      continue;  // outside 0..90 deg: a wall, an edge or noise
    const int bin = std::min(params.angle_bins - 1, static_cast<int>(a / bin_rad));
    ++counts[bin];
    sums[bin] += a;
  }
  const int fullest = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  std::size_t members = 0;
  double sum = 0.0;
  for (int b = std::max(0, fullest - 1); b <= std::min(params.angle_bins - 1, fullest + 1); ++b)
  {
    members += counts[b];
    sum += sums[b];
  }
  if (members == 0)
    return false;
  angle = sum / static_cast<double>(members);
  return true;
}

// Step 4 and 5 for one angle estimate: the height modes in order, each fitted, refined and checked.
bool floorAtAngle(const RoiData& roi, double angle, const CalibrationParams& params, FrameResult& result,
                  double& local_disagreement, std::string& reason)
{
  const float cos_a = static_cast<float>(std::cos(angle));
  const float sin_a = static_cast<float>(std::sin(angle));
  const double max_h = params.max_height_m + 3.0 * params.height_bin_m;
  const int height_bins = static_cast<int>(std::ceil(max_h / params.height_bin_m));
  std::vector<std::size_t> counts(static_cast<std::size_t>(height_bins), 0);
  std::vector<int> point_bin(roi.points.size(), -1);
  for (std::size_t i = 0; i < roi.points.size(); ++i)
  {
    const float h = cos_a * roi.points[i].y() + sin_a * roi.points[i].z();
    if (!(h >= 0.0f && h < static_cast<float>(max_h)))
      continue;
    point_bin[i] = std::min(height_bins - 1, static_cast<int>(h / params.height_bin_m));
    ++counts[point_bin[i]];
  }
  std::vector<std::size_t> windows(static_cast<std::size_t>(height_bins), 0);
  for (int b = 0; b < height_bins; ++b)
    for (int k = std::max(0, b - 1); k <= std::min(height_bins - 1, b + 1); ++k)
      windows[b] += counts[k];

  for (int mode : floorCandidates(windows, params))
  {
    if (windows[mode] < 3)
      continue;
    std::vector<Eigen::Vector3f> selected;
    selected.reserve(windows[mode]);
    double h_sum = 0.0;
    for (std::size_t i = 0; i < roi.points.size(); ++i)
      if (point_bin[i] >= mode - 1 && point_bin[i] <= mode + 1)
      {
        selected.push_back(roi.points[i]);
        h_sum += cos_a * roi.points[i].y() + sin_a * roi.points[i].z();
      }
    const PlaneFit thesis = fitPlaneLeastSquares(selected);
    std::vector<Eigen::Vector3f> inliers;
    std::vector<std::size_t> indices;
    PlaneFit refined;
    if (thesis.ok)
      refined = refine(roi.points, thesis.plane, params, inliers, &indices);
    std::ostringstream why;
    if (!thesis.ok || !refined.ok || inliers.size() < 3)
    {
      why << "no plane through the height mode " << (mode + 0.5) * params.height_bin_m << " m below the camera";
    }
    else
    {
      // The column slope of a rolled floor is atan(tan(pitch) / cos(roll)): compare like with like.
      const double pitch = pitchFromPlane(refined.plane);
      const double roll = rollFromPlane(refined.plane);
      const double column_slope = std::atan(std::tan(pitch) / std::max(1e-6, std::cos(roll)));
      std::vector<double> local;
      local.reserve(indices.size());
      for (std::size_t i : indices)
        if (std::isfinite(roi.local_slope_rad[i]))
          local.push_back(roi.local_slope_rad[i]);
      const double local_median = median(local);
      local_disagreement = local.empty() ? kHalfPi : std::fabs(local_median - column_slope);
      if (std::fabs(column_slope - angle) > params.max_angle_disagreement_rad)
        why << "the plane's tilt " << degrees(column_slope) << " disagrees with the slope estimate " << degrees(angle);
      else if (local_disagreement > params.max_local_slope_disagreement_rad)
        why << "the plane at " << degrees(column_slope) << " is not a surface: its points' own slope is "
            << degrees(local_median) << " (a staircase's incline?)";
    }
    if (why.str().empty())
    {
      result.ok = true;
      result.angle_estimate_rad = angle;
      result.height_estimate_m = h_sum / static_cast<double>(selected.size());
      result.thesis_points = std::move(selected);
      result.thesis_plane = thesis.plane;
      result.floor_points = std::move(inliers);
      result.plane = refined.plane;
      return true;
    }
    if (reason.empty())
      reason = why.str();
  }
  if (reason.empty())
    reason = "no height mode with floor points";
  return false;
}

FrameResult analyseFrame(const OrganizedCloud& cloud, const CalibrationParams& params)
{
  FrameResult result;
  if (!cloud.isOrganized())
  {
    result.reason = "the cloud is not organized (" + std::to_string(cloud.width) + "x" + std::to_string(cloud.height) +
                    ", " + std::to_string(cloud.points.size()) + " points): the slope step needs image rows";
    return result;
  }
  if (params.floor_mode == FloorModeChoice::kNearestSurface)
    return searchFloor(cloud, params);
  // Step 1: region of interest.
  const int col_begin = std::max(0, static_cast<int>(std::floor(params.roi_col_begin * cloud.width)));
  const int col_end = std::min(cloud.width, static_cast<int>(std::ceil(params.roi_col_end * cloud.width)));
  const int row_begin = std::max(0, static_cast<int>(std::floor(params.roi_row_begin * cloud.height)));
  const int row_end = std::min(cloud.height, static_cast<int>(std::ceil(params.roi_row_end * cloud.height)));
  RoiData roi;
  const std::size_t capacity = static_cast<std::size_t>(std::max(0, (col_end - col_begin) * (row_end - row_begin)));
  roi.points.reserve(capacity);
  roi.rows.reserve(capacity);
  roi.cols.reserve(capacity);
  roi.local_slope_rad.reserve(capacity);
  for (int row = row_begin; row < row_end; ++row)
  {
    const int above = row - params.verify_slope_rows;
    for (int col = col_begin; col < col_end; ++col)
    {
      const Eigen::Vector3f& p = cloud.at(row, col);
      if (!p.allFinite())
        continue;
      roi.points.push_back(p);
      roi.rows.push_back(row);
      roi.cols.push_back(col);
      roi.local_slope_rad.push_back(above >= 0 ? static_cast<float>(columnSlope(p, cloud.at(above, col)))
                                               : std::numeric_limits<float>::quiet_NaN());
    }
  }
  if (roi.points.empty())
  {
    result.reason = "no valid points in the region of interest (all NaN?)";
    return result;
  }

  // Steps 2-5 with the thesis's baseline, then with shorter ones: a long baseline can see a staircase's
  // incline, a short one sees the treads and the floor. Of the planes found (each a surface of its own slope),
  // the tilt that explains most of the view wins, and of that tilt the lowest surface; on an open floor all
  // baselines find the same plane.
  std::string first_reason;
  double previous_angle = -1.0;
  std::vector<FrameResult> found;
  for (int baseline = params.smooth_constant; baseline >= std::min(params.min_smooth_constant, params.smooth_constant);
       baseline /= 2)
  {
    double angle = 0.0;
    std::string reason;
    if (!estimateAngle(cloud, roi, baseline, params, angle))
      reason = "no floor-like slope in the region of interest (a wall-only view?)";
    else if (angle < params.min_pitch_rad || angle > params.max_pitch_rad)
      reason = "the slope estimate " + degrees(angle) + " is outside the plausible pitch range " +
               degrees(params.min_pitch_rad) + ".." + degrees(params.max_pitch_rad) + " (a wall-only view?)";
    else if (std::fabs(angle - previous_angle) < kHalfPi / params.angle_bins)
      reason = "same estimate";  // already tried
    else
    {
      FrameResult candidate;
      double disagreement = kHalfPi;
      if (floorAtAngle(roi, angle, params, candidate, disagreement, reason))
        found.push_back(std::move(candidate));
    }
    if (first_reason.empty())
    {
      first_reason = reason;
      result.angle_estimate_rad = angle;
    }
    if (reason != "same estimate")
      previous_angle = angle;
    if (baseline <= 1 || params.floor_mode == FloorModeChoice::kFullest)
      break;  // the thesis: one baseline
  }
  if (!found.empty())
  {
    // The tilt that explains most of the view; among planes of that tilt (floor, treads, table tops) the lowest.
    std::size_t best = 0;
    for (std::size_t i = 1; i < found.size(); ++i)
      if (found[i].floor_points.size() > found[best].floor_points.size())
        best = i;
    const Eigen::Vector3d tilt = found[best].plane.normal;
    for (std::size_t i = 0; i < found.size(); ++i)
      if (angleBetweenVectors(found[i].plane.normal, tilt) <= params.parallel_tolerance_rad &&
          found[i].plane.d > found[best].plane.d + params.height_bin_m)
        best = i;
    found[best].roi_points = std::move(roi.points);
    return std::move(found[best]);
  }
  result.reason = first_reason;
  result.roi_points = std::move(roi.points);
  return result;
}

}  // namespace

std::string CalibrationParams::validate() const
{
  Reasons why;
  if (!(roi_col_begin >= 0.0 && roi_col_begin < roi_col_end && roi_col_end <= 1.0))
    why.add() << "ROI columns must satisfy 0 <= begin < end <= 1 (" << roi_col_begin << ".." << roi_col_end << ")";
  if (!(roi_row_begin >= 0.0 && roi_row_begin < roi_row_end && roi_row_end <= 1.0))
    why.add() << "ROI rows must satisfy 0 <= begin < end <= 1 (" << roi_row_begin << ".." << roi_row_end << ")";
  if (smooth_constant < 1)
    why.add() << "smooth_constant must be at least 1 row (" << smooth_constant << ")";
  if (angle_bins < 3 || angle_bins > 100000)
    why.add() << "angle_bins must be in 3..100000 (" << angle_bins << ")";
  if (!(height_bin_m > 0.0005 && height_bin_m < 1.0))
    why.add() << "height_bin_m must be in (0.0005, 1) m (" << height_bin_m << ")";
  if (!(min_mode_fraction > 0.0 && min_mode_fraction <= 1.0))
    why.add() << "min_mode_fraction must be in (0, 1] (" << min_mode_fraction << ")";
  if (refine_iterations < 0 || refine_iterations > 100)
    why.add() << "refine_iterations must be in 0..100 (" << refine_iterations << ")";
  if (!(refine_gate_sigmas > 0.0) || !(refine_min_gate_m > 0.0))
    why.add() << "the refinement gate must be positive";
  if (!(range_noise_coeff_per_m >= 0.0) || !(min_noise_sigma_m > 0.0))
    why.add() << "the noise model must be non-negative with a positive floor";
  if (!(min_inlier_fraction >= 0.0 && min_inlier_fraction <= 1.0))
    why.add() << "min_inlier_fraction must be in 0..1 (" << min_inlier_fraction << ")";
  if (!(max_rms_m > 0.0))
    why.add() << "max_rms_m must be positive (" << max_rms_m << " m)";
  if (!(min_height_m >= 0.0 && min_height_m < max_height_m))
    why.add() << "heights must satisfy 0 <= min < max (" << min_height_m << ".." << max_height_m << " m)";
  if (!(min_pitch_rad >= -0.5 * kHalfPi && min_pitch_rad < max_pitch_rad && max_pitch_rad <= kHalfPi))
    why.add() << "pitch range must satisfy -45 deg <= min < max <= 90 deg";
  if (normal_sample_columns < 16 || dense_sample_columns < 16 || !(normal_bin_rad > 0.0 && normal_bin_rad < 0.5) ||
      max_surfaces < 1 || !(surface_normal_tolerance_rad > 0.0) || !(block_gate_sigmas > 0.0))
    why.add()
        << "the surface search needs >= 16 sample columns, a normal bin in (0, 0.5) rad, >= 1 surface and positive "
           "tolerances";
  if (!(max_range_m > 0.5))
    why.add() << "max_range_m must be above 0.5 m (" << max_range_m << ")";
  if (!(platform_margin_m >= 0.0) || !(max_normal_disagreement_rad > 0.0) ||
      !(max_below_fraction >= 0.0 && max_below_fraction <= 1.0) || !(below_margin_m > 0.0))
    why.add()
        << "platform_margin_m >= 0, max_normal_disagreement_rad > 0, max_below_fraction in 0..1, below_margin_m > 0";
  if (!(max_noise_a_m > 0.0) || !(max_noise_b_per_m > 0.0) || !(expected_height_m >= 0.0) ||
      !(max_height_change_m > 0.0))
    why.add() << "noise limits and max_height_change_m must be positive, expected_height_m >= 0";
  if (!(max_abs_roll_rad > 0.0) || !(max_angle_disagreement_rad > 0.0))
    why.add() << "roll and angle-disagreement limits must be positive";
  if (!(max_gravity_disagreement_rad > 0.0 && max_gravity_disagreement_rad < kHalfPi))
    why.add() << "max_gravity_disagreement_rad must be in (0, 90) deg (" << max_gravity_disagreement_rad << " rad)";
  if (verify_slope_rows < 1 || min_smooth_constant < 1)
    why.add() << "verify_slope_rows and min_smooth_constant must be at least 1 row";
  if (!(max_local_slope_disagreement_rad > 0.0) || !(parallel_tolerance_rad > 0.0))
    why.add() << "max_local_slope_disagreement_rad must be positive";
  if (min_floor_points < 3)
    why.add() << "min_floor_points must be at least 3";
  return why.str();
}

double rmsToPlane(const std::vector<Eigen::Vector3f>& points, const Plane& plane)
{
  double sum = 0.0;
  std::size_t n = 0;
  for (const Eigen::Vector3f& p : points)
  {
    if (!p.allFinite())
      continue;
    const double e = plane.signedDistance(p.cast<double>());
    sum += e * e;
    ++n;
  }
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(sum / static_cast<double>(n));
}

bool fitPlane(const std::vector<Eigen::Vector3f>& points, Plane& plane)
{
  std::vector<Eigen::Vector3f> finite;
  finite.reserve(points.size());
  for (const Eigen::Vector3f& p : points)
    if (p.allFinite())
      finite.push_back(p);
  const PlaneFit fit = fitPlaneLeastSquares(finite);
  if (fit.ok)
    plane = fit.plane;
  return fit.ok;
}

Table4 thesisTable4(const CalibrationResult& result, const CalibrationDiagnostics& diagnostics)
{
  Table4 table;
  table.planes[0] = result.plane;
  fitPlane(diagnostics.roi_points, table.planes[1]);
  table.planes[2] = diagnostics.angle_height_plane;
  for (int p = 0; p < 3; ++p)
  {
    table.rms_m[p][0] = rmsToPlane(diagnostics.floor_points, table.planes[p]);
    table.rms_m[p][1] = rmsToPlane(diagnostics.roi_points, table.planes[p]);
  }
  return table;
}

FloorCalibrator::FloorCalibrator(const CalibrationParams& params) : params_(params) {}

bool FloorCalibrator::addFrame(const OrganizedCloud& cloud, std::string* why)
{
  const std::string invalid = params_.validate();
  if (!invalid.empty())
  {
    last_refusal_ = "invalid parameters: " + invalid;
    if (why)
      *why = last_refusal_;
    return false;
  }
  FrameResult frame = analyseFrame(cloud, params_);
  roi_valid_points_ += frame.roi_points.size();
  if (!frame.ok)
  {
    last_refusal_ = frame.reason;
    if (why)
      *why = frame.reason;
    return false;
  }
  // ~kTriplesPerFrame pixels with their right and lower neighbours, for the noise's correlation: one in each square of
  // a lattice, at a place that varies from square to square (a regular lattice would see only some phases of a
  // sensor's own pixel blocks).
  constexpr double kTriplesPerFrame = 20000.0;
  constexpr std::size_t kMaxTriples = 400000;  // 14 MB at most, however many frames
  const int lattice =
      std::max(3, static_cast<int>(std::sqrt(static_cast<double>(cloud.width) * cloud.height / kTriplesPerFrame)));
  std::uint32_t jitter = 0x9E3779B9u;
  for (int square_row = 0; square_row + lattice < cloud.height && neighbour_triples_.size() < kMaxTriples;
       square_row += lattice)
    for (int square_col = 0; square_col + lattice < cloud.width; square_col += lattice)
    {
      jitter = jitter * 1664525u + 1013904223u;  // a fixed sequence: the same frame measures the same
      const int row = square_row + static_cast<int>((jitter >> 8) % static_cast<std::uint32_t>(lattice));
      const int col = square_col + static_cast<int>((jitter >> 20) % static_cast<std::uint32_t>(lattice));
      const Eigen::Vector3f& p = cloud.at(row, col);
      const Eigen::Vector3f& right = cloud.at(row, col + 1);
      const Eigen::Vector3f& below = cloud.at(row + 1, col);
      if (p.allFinite() && right.allFinite() && below.allFinite())
        neighbour_triples_.push_back({ p, right, below });
    }
  roi_points_.insert(roi_points_.end(), frame.roi_points.begin(), frame.roi_points.end());
  floor_points_.insert(floor_points_.end(), frame.floor_points.begin(), frame.floor_points.end());
  thesis_points_.insert(thesis_points_.end(), frame.thesis_points.begin(), frame.thesis_points.end());
  angle_estimates_rad_.push_back(frame.angle_estimate_rad);
  height_estimates_m_.push_back(frame.height_estimate_m);
  below_fractions_.push_back(frame.below_fraction);
  nearest_floors_m_.push_back(frame.nearest_floor_m);
  ++frames_;
  if (why)
    why->clear();
  return true;
}

int FloorCalibrator::frames() const
{
  return frames_;
}

void FloorCalibrator::reset()
{
  floor_points_.clear();
  neighbour_triples_.clear();
  roi_points_.clear();
  thesis_points_.clear();
  angle_estimates_rad_.clear();
  height_estimates_m_.clear();
  below_fractions_.clear();
  nearest_floors_m_.clear();
  roi_valid_points_ = 0;
  frames_ = 0;
  last_refusal_.clear();
}

void FloorCalibrator::setGravity(const Eigen::Vector3d& up_optical)
{
  has_gravity_ = true;
  gravity_up_optical_ = up_optical;
}

void FloorCalibrator::clearGravity()
{
  has_gravity_ = false;
  gravity_up_optical_.setZero();
}

CalibrationResult FloorCalibrator::solve(CalibrationDiagnostics* diagnostics) const
{
  CalibrationResult result;
  result.frames = frames_;
  auto refuse = [&result](const std::string& reason)
  {
    result.ok = false;
    result.reason = reason;
    return result;
  };
  if (frames_ == 0)
    return refuse(last_refusal_.empty() ? "no frames added" : last_refusal_);

  result.angle_estimate_rad = median(angle_estimates_rad_);
  result.height_estimate_m = median(height_estimates_m_);
  // One plane through the floor of all frames (the thesis: 6.06 -> 5.12 mm with many snapshots), refined again.
  std::vector<Eigen::Vector3f> floor;
  if (params_.floor_mode == FloorModeChoice::kNearestSurface)
  {
    // Each frame chose and cut its own floor; the ROI's other points are not gated in again (a ramp's start).
    if (!fitFloorPoints(floor_points_, params_, result.plane, result.noise, floor))
      return refuse("no plane through the floor points");
    result.below_fraction = median(below_fractions_);
    result.nearest_floor_m = median(nearest_floors_m_);
  }
  else
  {
    const PlaneFit joint = fitPlaneWeightedByRange(floor_points_, params_);
    if (!joint.ok)
      return refuse("no plane through the floor points");
    const PlaneFit fit = refine(roi_points_, joint.plane, params_, floor);
    if (!fit.ok)
      return refuse("the refined plane fit failed");
    result.plane = fit.plane;
  }

  result.rms_m = rmsToPlane(floor, result.plane);
  if (result.noise.measured)
    result.noise.correlation_px =
        measureCorrelationPx(neighbour_triples_, result.plane, result.noise, params_.min_noise_sigma_m);
  // With gravity, pitch and roll from it: the plane normal to "up" through the fitted floor below the camera.
  const std::string gravity_refusal = has_gravity_ ? applyGravity(gravity_up_optical_, params_, result) : "";
  result.pitch_rad = pitchFromPlane(result.plane);
  result.roll_rad = rollFromPlane(result.plane);
  result.height_m = result.plane.d;
  result.floor_points = floor.size();
  result.roi_points = roi_points_.size();
  result.inlier_fraction =
      roi_points_.empty() ? 0.0 : static_cast<double>(floor.size()) / static_cast<double>(roi_points_.size());

  if (diagnostics)
  {
    diagnostics->roi_points = roi_points_;
    diagnostics->floor_points = floor;
    diagnostics->thesis_floor_points = thesis_points_;
    diagnostics->thesis_plane = fitPlaneLeastSquares(thesis_points_).plane;
    diagnostics->angle_height_plane = planeFromPose(result.height_estimate_m, result.angle_estimate_rad, 0.0);
  }

  // Refusals: a pose that cannot be trusted is never returned as good.
  std::ostringstream why;
  if (result.floor_points < params_.min_floor_points)
    why << "too few floor points (" << result.floor_points << " < " << params_.min_floor_points << ")";
  else if (result.inlier_fraction < params_.min_inlier_fraction)
    why << "the floor is only " << result.inlier_fraction * 100.0 << "% of the valid ROI points (< "
        << params_.min_inlier_fraction * 100.0 << "%)";
  else if (!(result.rms_m <= params_.max_rms_m))
    why << "the floor is not flat enough: rms " << result.rms_m * 1000.0 << " mm > " << params_.max_rms_m * 1000.0
        << " mm";
  else if (!gravity_refusal.empty())
    why << gravity_refusal;
  else if (result.height_m < params_.min_height_m || result.height_m > params_.max_height_m)
    why << "implausible camera height " << result.height_m << " m (allowed " << params_.min_height_m << ".."
        << params_.max_height_m << " m)";
  else if (result.pitch_rad < params_.min_pitch_rad || result.pitch_rad > params_.max_pitch_rad)
    why << "implausible pitch " << degrees(result.pitch_rad) << " (allowed " << degrees(params_.min_pitch_rad) << ".."
        << degrees(params_.max_pitch_rad) << ")"
        << (result.pitch_rad > params_.max_pitch_rad ? ": a surface facing the camera (a wall, a box front)" : "");
  else if (std::fabs(result.roll_rad) > params_.max_abs_roll_rad)
    why << "implausible roll " << degrees(result.roll_rad) << " (allowed +-" << degrees(params_.max_abs_roll_rad) << ")"
        << (std::fabs(result.roll_rad) > kHalfPi ? ": a surface facing the camera (a wall, a box front)" : "");
  else if (params_.floor_mode == FloorModeChoice::kNearestSurface &&
           (result.noise.a_m > params_.max_noise_a_m || result.noise.b_per_m > params_.max_noise_b_per_m))
    why << "the floor is too rough for any depth camera's noise: measured sigma_z = " << result.noise.a_m * 1000.0
        << " mm + " << result.noise.b_per_m * 1000.0 << " mm/m2 * z^2 (allowed " << params_.max_noise_a_m * 1000.0
        << " mm + " << params_.max_noise_b_per_m * 1000.0 << " mm/m2 * z^2): not one plane";
  else if (params_.expected_height_m > 0.0 &&
           std::fabs(result.height_m - params_.expected_height_m) > params_.max_height_change_m)
    why << "the floor found is " << result.height_m << " m below the camera, the saved calibration says "
        << params_.expected_height_m << " m (more than " << params_.max_height_change_m
        << " m apart): the camera moved, or this is not the floor";
  if (!why.str().empty())
    return refuse(why.str());
  result.ok = true;
  return result;
}

CalibrationResult calibrate(const OrganizedCloud& cloud, const CalibrationParams& params,
                            CalibrationDiagnostics* diagnostics)
{
  FloorCalibrator calibrator(params);
  calibrator.addFrame(cloud);
  return calibrator.solve(diagnostics);
}

CalibrationResult calibrateWithGravity(const OrganizedCloud& cloud, const Eigen::Vector3d& up_optical,
                                       const CalibrationParams& params, CalibrationDiagnostics* diagnostics)
{
  FloorCalibrator calibrator(params);
  calibrator.setGravity(up_optical);
  calibrator.addFrame(cloud);
  return calibrator.solve(diagnostics);
}

DriftReport checkDrift(const Plane& stored, const OrganizedCloud& live, const CalibrationParams& params)
{
  DriftReport report;
  // Where the floor is still near the stored plane, refining that plane on the live frame is the answer and costs
  // a tenth of a search (it runs beside the pipeline every few seconds); a floor that moved far (more than
  // 10 deg), or no floor near it, takes the full search.
  if (params.floor_mode == FloorModeChoice::kNearestSurface && params.validate().empty())
  {
    Plane live_plane;
    std::vector<Eigen::Vector3f> floor;
    if (refineFromPlane(live, stored, params, live_plane, floor))
    {
      const double angle = angleBetweenVectors(stored.normal, live_plane.normal);
      if (angle < 0.175)
      {
        report.ok = true;
        report.angle_rad = angle;
        report.height_offset_m = live_plane.d - stored.d;
        report.rms_m = rmsToPlane(floor, stored);
        return report;
      }
    }
  }
  CalibrationDiagnostics diagnostics;
  const CalibrationResult now = calibrate(live, params, &diagnostics);
  if (!now.ok)
  {
    report.reason = "no trustworthy floor in the live frame: " + now.reason;
    return report;
  }
  report.ok = true;
  report.angle_rad = angleBetweenVectors(stored.normal, now.plane.normal);
  report.height_offset_m = now.height_m - stored.d;
  report.rms_m = rmsToPlane(diagnostics.floor_points, stored);
  return report;
}

}  // namespace floor_features
