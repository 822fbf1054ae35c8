// FloorClassifier: the thesis's chapter 5 (height map, hole fill, short-range gradient, floor-only mean,
// long-range gradient) and the hazards a wheelchair needs beyond it. Every buffer is sized in allocate();
// a frame only writes into them.
#include "floor_features/core/classification.h"

#include "floor_features/core/classification_steps.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace floor_features
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr auto kUnknown = static_cast<std::uint8_t>(FloorClass::kUnknown);
constexpr auto kFloorId = static_cast<std::uint8_t>(FloorClass::kFloor);
constexpr auto kRampId = static_cast<std::uint8_t>(FloorClass::kRamp);
constexpr auto kBumpId = static_cast<std::uint8_t>(FloorClass::kBump);
constexpr auto kObstacleId = static_cast<std::uint8_t>(FloorClass::kObstacle);

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

inline bool isDrivable(std::uint8_t c)
{
  return c == kFloorId || c == kRampId || c == kBumpId;
}
inline bool isLevelCandidate(std::uint8_t c)
{
  return c == kFloorId || c == kRampId;
}
}  // namespace

namespace layers
{
const char* name(int index)
{
  static const char* const kNames[kCount] = {
    "elevation",  "elevation_filled", "gradient", "elevation_smooth", "slope",        "class",
    "ramp_slope", "ramp_direction",   "hazard",   "point_count",      "height_sigma", "unknown_reason"
  };
  return index >= 0 && index < kCount ? kNames[index] : "";
}
}  // namespace layers

namespace
{
const char* const kSensorProfileNames[kSensorProfileCount] = { "kinect_v1", "realsense_d4xx", "tof", "measured",
                                                               "custom" };
// The presets (README, Parameters: sensor profiles).
// D4xx: sigma_z = z^2 sigma_d / (f B) with Intel's subpixel RMS sigma_d = 0.08 px and the shorter common
// baseline B = 50 mm (D435; the D415's 55 mm is a little better): 3.8e-3 /m at 848x480 (fx 420 px),
// 1.7e-3 /m at 1280x720 (fx 920 px). a = 1 mm: depth in 1 mm units (1 mm / sqrt(12) = 0.3 mm) and the
// projector's speckle on near floor. Disparity steps of 1/32 px lie below the noise (q 0). The census matching
// window correlates the noise of neighbouring pixels: patches of ~3 px.
constexpr double kD4xxSubpixelPx = 0.08;
constexpr double kD4xxBaselineM = 0.050;
constexpr double kD4xxA = 0.001;
constexpr double kD4xxPatchPx = 3.0;
// Floor without texture for the matcher drops out in blobs a few to ~100 px across (the simulator's floor_holes);
// at 2 m, 1 m up and 420 px a pixel row spans ~1 cm of floor: gaps up to 0.6 m with level floor beyond are holes.
constexpr double kD4xxHoleMaxM = 0.6;
// Time of flight: the a + b z^2 envelope of 1.5 mm + 0.15 % of z (Kinect v2 / Azure Kinect amplitude noise, the
// simulator's timeOfFlight()) over 0.5-4.5 m: never below it by more than 1 % there.
constexpr double kTofA = 0.0032;
constexpr double kTofB = 0.33e-3;
}  // namespace

const char* sensorProfileName(int profile)
{
  return profile >= 0 && profile < kSensorProfileCount ? kSensorProfileNames[profile] : "";
}

bool parseSensorProfile(const std::string& name, int& profile)
{
  for (int i = 0; i < kSensorProfileCount; ++i)
    if (name == kSensorProfileNames[i] || name == std::to_string(i))
    {
      profile = i;
      return true;
    }
  return false;
}

PixelNoise resolvePixelNoise(const ClassifierParams& params, double fx_px)
{
  PixelNoise custom;
  custom.a_m = params.depth_noise_a_m;
  custom.b_per_m = params.depth_noise_per_m;
  custom.step_per_m = params.depth_step_per_m;
  custom.patch_px = params.depth_noise_patch_px;
  custom.texture_hole_max_m = params.texture_hole_max_m;
  PixelNoise noise;
  switch (params.sensor_profile)
  {
    case kSensorKinectV1:
      noise.b_per_m = 1.6e-3;
      noise.step_per_m = 2.9e-3;
      return noise;
    case kSensorRealSenseD4xx:
      noise.a_m = kD4xxA;
      noise.b_per_m = kD4xxSubpixelPx / (std::max(1.0, std::isfinite(fx_px) ? fx_px : 1.0) * kD4xxBaselineM);
      noise.patch_px = kD4xxPatchPx;
      noise.texture_hole_max_m = kD4xxHoleMaxM;
      return noise;
    case kSensorTimeOfFlight:
      noise.a_m = kTofA;
      noise.b_per_m = kTofB;
      return noise;
    case kSensorMeasured:
      if (!params.measured_noise.measured)
        return custom;
      noise.a_m = params.measured_noise.a_m;
      noise.b_per_m = params.measured_noise.b_per_m;
      noise.step_per_m = params.measured_noise.quantisation_per_m;
      noise.patch_px = params.depth_noise_patch_px;
      noise.texture_hole_max_m = params.texture_hole_max_m;
      return noise;
    default:
      return custom;
  }
}

std::string ClassifierParams::validate() const
{
  std::ostringstream why;
  why << grid.validate();
  auto positive = [&why](double value, const char* name)
  {
    if (!(std::isfinite(value) && value > 0.0))
      why << name << " must be positive (" << value << "); ";
  };
  positive(bump_gradient_m, "bump_gradient_m");
  positive(obstacle_gradient_m, "obstacle_gradient_m");
  positive(smoothing_window_m, "smoothing_window_m");
  positive(ramp_slope_min_rad, "ramp_slope_min_rad");
  positive(ramp_slope_max_rad, "ramp_slope_max_rad");
  positive(max_range_m, "max_range_m");
  positive(drop_depth_m, "drop_depth_m");
  positive(max_height_m, "max_height_m");
  positive(level_tolerance_m, "level_tolerance_m");
  positive(bump_max_height_m, "bump_max_height_m");
  positive(bump_min_height_m, "bump_min_height_m");
  if (!(std::isfinite(bump_margin_m) && bump_margin_m >= 0.0))
    why << "bump_margin_m must not be negative; ";
  positive(island_reference_radius_m, "island_reference_radius_m");
  positive(robot_half_width_m, "robot_half_width_m");
  positive(seed_depth_m, "seed_depth_m");
  if (!(std::isfinite(ramp_min_width_m) && ramp_min_width_m >= 0.0))
    why << "ramp_min_width_m must not be negative; ";
  positive(drop_min_sampling, "drop_min_sampling");
  positive(drop_probe_m, "drop_probe_m");
  if (!(std::isfinite(drop_edge_margin_m) && drop_edge_margin_m >= 0.0))
    why << "drop_edge_margin_m must not be negative; ";
  if (!(bump_gradient_m < obstacle_gradient_m))
    why << "bump_gradient_m (" << bump_gradient_m << ") must be below obstacle_gradient_m (" << obstacle_gradient_m
        << "); ";
  if (!(ramp_slope_min_rad < ramp_slope_max_rad && ramp_slope_max_rad < 1.5))
    why << "need ramp_slope_min_rad < ramp_slope_max_rad < 1.5 rad; ";
  if (!(std::isfinite(min_range_m) && min_range_m >= 0.0 && min_range_m < max_range_m))
    why << "need 0 <= min_range_m < max_range_m; ";
  if (why.tellp() == 0 && !(smoothing_window_m >= 3.0 * grid.resolution_m))
    why << "smoothing_window_m must span at least 3 cells; ";
  if (min_bump_cells < 0 || !(std::isfinite(min_bump_area_m2) && min_bump_area_m2 >= 0.0))
    why << "min_bump_cells and min_bump_area_m2 must not be negative; ";
  if (fill_max_iterations < 0)
    why << "fill_max_iterations must not be negative; ";
  if (!(std::isfinite(depth_noise_per_m) && depth_noise_per_m >= 0.0) ||
      !(std::isfinite(depth_noise_a_m) && depth_noise_a_m >= 0.0) ||
      !(std::isfinite(depth_step_per_m) && depth_step_per_m >= 0.0) ||
      !(std::isfinite(bump_noise_sigmas) && bump_noise_sigmas >= 0.0) ||
      !(std::isfinite(unjudgeable_sigmas) && unjudgeable_sigmas >= 0.0))
    why << "depth_noise_a_m, depth_noise_per_m, bump_noise_sigmas and unjudgeable_sigmas must not be negative; ";
  if (!(std::isfinite(depth_noise_patch_px) && depth_noise_patch_px >= 1.0))
    why << "depth_noise_patch_px must be at least 1; ";
  if (!(std::isfinite(texture_hole_max_m) && texture_hole_max_m >= 0.0))
    why << "texture_hole_max_m must not be negative; ";
  if (sensor_profile < 0 || sensor_profile >= kSensorProfileCount)
    why << "sensor_profile must be 0 .. " << kSensorProfileCount - 1 << " (kinect_v1, realsense_d4xx, tof, measured, "
        << "custom); ";
  if (sensor_profile == kSensorMeasured && measured_noise.measured &&
      !(std::isfinite(measured_noise.a_m) && measured_noise.a_m >= 0.0 && std::isfinite(measured_noise.b_per_m) &&
        measured_noise.b_per_m >= 0.0 && std::isfinite(measured_noise.quantisation_per_m) &&
        measured_noise.quantisation_per_m >= 0.0 && measured_noise.a_m + measured_noise.b_per_m > 0.0))
    why << "the measured noise model must have finite a, b, q >= 0 and a + b > 0; ";
  if (!(std::isfinite(spread_noise_sigmas) && spread_noise_sigmas >= 0.0) || spread_min_points < 2)
    why << "spread_noise_sigmas must not be negative, spread_min_points at least 2; ";
  if (!(std::isfinite(occlusion_margin_m) && occlusion_margin_m >= 0.0))
    why << "occlusion_margin_m must not be negative; ";
  if (block_step_max_half_cells < 0 || block_step_max_half_cells > 8)
    why << "block_step_max_half_cells must be 0 .. 8; ";
  return why.str();
}

const Eigen::MatrixXf& ClassifiedGrid::layer(const std::string& name) const
{
  for (std::size_t i = 0; i < layer_names.size(); ++i)
    if (layer_names[i] == name)
      return layers[i];
  throw std::out_of_range("no layer '" + name + "'");
}

FloorClassifier::FloorClassifier(const ClassifierParams& params)
{
  setParams(params);
}

void FloorClassifier::setParams(const ClassifierParams& params)
{
  const std::string why = params.validate();
  if (!why.empty())
    throw std::invalid_argument("classifier parameters: " + why);
  params_ = params;
  allocate();
}

const ClassifierParams& FloorClassifier::params() const
{
  return params_;
}

void FloorClassifier::allocate()
{
  rows_ = params_.grid.rows();
  cols_ = params_.grid.cols();
  const int n = rows_ * cols_;
  // The thesis's window is 30 cells; an odd count keeps the cell at its centre.
  half_window_cells_ =
      std::max(1, static_cast<int>(std::lround(0.5 * params_.smoothing_window_m / params_.grid.resolution_m)));
  grid_.geometry = params_.grid;
  grid_.layer_names.clear();
  for (int i = 0; i < layers::kCount; ++i)
    grid_.layer_names.emplace_back(layers::name(i));
  grid_.layers.assign(layers::kCount, Eigen::MatrixXf::Constant(rows_, cols_, kNaN));
  grid_.classes.setConstant(rows_, cols_, kUnknown);
  grid_.class_counts.fill(0);
  grid_.class_counts[0] = n;
  grid_.times = StageTimes();
  sums_.assign(static_cast<std::size_t>(n), CellSums());
  bump_threshold_.setConstant(rows_, cols_, static_cast<float>(params_.bump_gradient_m));
  cell_sigma_.setConstant(rows_, cols_, 0.0f);
  mask_.assign(static_cast<std::size_t>(n), 0);
  scratch_a_.assign(static_cast<std::size_t>(4 * n), 0);
  scratch_b_.assign(static_cast<std::size_t>(n), 0);
  scratch_c_.assign(static_cast<std::size_t>(n), 0);
  smoothing_.resize(rows_, cols_);
  box_sums_.allocate(rows_, cols_);
  mask_counts_.allocate(rows_, cols_);
  ramp_slopes_.assign(static_cast<std::size_t>(2 * n), 0.0f);
  region_sum_.assign(static_cast<std::size_t>(n), 0.0);
  region_ref_.assign(static_cast<std::size_t>(n), 0.0);
  region_n_.assign(static_cast<std::size_t>(n), 0);
  region_nref_.assign(static_cast<std::size_t>(n), 0);
  region_iref_.assign(static_cast<std::size_t>(n), 0.0);
  region_niref_.assign(static_cast<std::size_t>(n), 0);
  region_var_.assign(static_cast<std::size_t>(n), 0.0);
  reached_.assign(static_cast<std::size_t>(n), 0);
  shadow_.assign(static_cast<std::size_t>(n), 0);
}

void FloorClassifier::beginFrame()
{
  std::fill(sums_.begin(), sums_.end(), CellSums());
}

void FloorClassifier::finishHeightMap()
{
  float* elevation = grid_.layers[layers::kElevation].data();
  float* point_count = grid_.layers[layers::kPointCount].data();
  const int n = rows_ * cols_;
  float highest = -1.0f;
  for (int i = 0; i < n; ++i)
  {
    const CellSums& sums = sums_[i];
    elevation[i] = sums.count > 0 ? sums.z / static_cast<float>(sums.count) : kNaN;
    point_count[i] = static_cast<float>(sums.count);
    highest = std::max(highest, sums.count > 0 ? elevation[i] : -1.0f);
  }
  highest_m_ = highest;
}

namespace
{
// Where a base_footprint point falls in the grid: cell index or -1. Hot loop, so the geometry is flattened.
struct CellLocator
{
  float top_x, left_y, inv_resolution;
  int rows, cols;
  explicit CellLocator(const GridGeometry& g, int rows_in, int cols_in)
    : top_x(static_cast<float>(g.center_m.x() + 0.5 * g.length_x_m)),
      left_y(static_cast<float>(g.center_m.y() + 0.5 * g.length_y_m)),
      inv_resolution(static_cast<float>(1.0 / g.resolution_m)),
      rows(rows_in),
      cols(cols_in)
  {
  }
  inline int index(float x, float y) const
  {
    const float fr = (top_x - x) * inv_resolution;
    const float fc = (left_y - y) * inv_resolution;
    if (!(fr >= 0.0f) || !(fc >= 0.0f))
      return -1;
    const int r = static_cast<int>(fr);
    const int c = static_cast<int>(fc);
    return (r < rows && c < cols) ? r + c * rows : -1;
  }
};

// Where a floor cell's centre falls in the image the sensor covers: outside it, within the ragged border
// (a registered Kinect leaves blank bands up to sensor_band_max_px wide, and a cell's points may come from
// anywhere in its footprint), or well inside.
enum class ViewPlace
{
  kOutside,
  kBorder,
  kInside
};
struct ViewBounds
{
  Eigen::Isometry3d camera_from_base;
  CameraIntrinsics k;
  double focal, col_begin, col_end, row_begin, row_end, margin_px, resolution;
  ViewBounds(const ViewModel& view, const ClassifierParams& params)
    : camera_from_base(view.base_from_camera.inverse()),
      k(view.intrinsics),
      focal(std::min(view.intrinsics.fx, view.intrinsics.fy)),
      margin_px(params.image_margin_px),
      resolution(params.grid.resolution_m)
  {
    // A blank block wider than the sensor's band is the scene (the rows above a drop return nothing).
    const int band = params.sensor_band_max_px;
    col_begin = view.valid_col_begin <= band ? view.valid_col_begin : 0;
    col_end = k.width - view.valid_col_end <= band ? view.valid_col_end : k.width;
    row_begin = view.valid_row_begin <= band ? view.valid_row_begin : 0;
    row_end = k.height - view.valid_row_end <= band ? view.valid_row_end : k.height;
  }
  ViewPlace place(const Eigen::Vector2d& floor_point) const
  {
    const Eigen::Vector3d in_camera = camera_from_base * Eigen::Vector3d(floor_point.x(), floor_point.y(), 0.0);
    if (!(in_camera.z() > 0.0))
      return ViewPlace::kOutside;
    const double u = k.fx * in_camera.x() / in_camera.z() + k.cx;
    const double v = k.fy * in_camera.y() / in_camera.z() + k.cy;
    if (u < col_begin || u > col_end - 1 || v < row_begin || v > row_end - 1)
      return ViewPlace::kOutside;
    const double margin = margin_px + 0.5 * focal * resolution / in_camera.z();
    const bool inside =
        !(u < col_begin + margin || u > col_end - 1 - margin || v < row_begin + margin || v > row_end - 1 - margin);
    return inside ? ViewPlace::kInside : ViewPlace::kBorder;
  }
};

template <typename DepthT>
inline float depthAt(const std::uint8_t* row_ptr, int col, float scale);
template <>
inline float depthAt<std::uint16_t>(const std::uint8_t* row_ptr, int col, float scale)
{
  std::uint16_t raw;
  __builtin_memcpy(&raw, row_ptr + static_cast<std::size_t>(col) * 2u, 2u);
  return raw == 0 ? kNaN : static_cast<float>(raw) * scale;
}
template <>
inline float depthAt<float>(const std::uint8_t* row_ptr, int col, float)
{
  float metres;
  __builtin_memcpy(&metres, row_ptr + static_cast<std::size_t>(col) * 4u, 4u);
  return (std::isfinite(metres) && metres > 0.0f) ? metres : kNaN;
}
}  // namespace

template <typename DepthT>
void FloorClassifier::accumulateDepth(const DepthImageView& depth, const CameraIntrinsics& intrinsics,
                                      const Eigen::Isometry3d& base_from_camera, ViewModel& view)
{
  const CellLocator locate(params_.grid, rows_, cols_);
  const Eigen::Matrix3f rotation = base_from_camera.linear().cast<float>();
  const Eigen::Vector3f translation = base_from_camera.translation().cast<float>();
  const float inv_fx = static_cast<float>(1.0 / intrinsics.fx);
  const float inv_fy = static_cast<float>(1.0 / intrinsics.fy);
  const float cx = static_cast<float>(intrinsics.cx);
  const float cy = static_cast<float>(intrinsics.cy);
  const float min_range2 = static_cast<float>(params_.min_range_m * params_.min_range_m);
  const float max_range2 = static_cast<float>(params_.max_range_m * params_.max_range_m);
  const float max_height = static_cast<float>(params_.max_height_m);
  const float scale = static_cast<float>(depth.depth_scale_m);
  int col_begin = depth.width, col_end = 0, row_begin = depth.height, row_end = 0;
  column_rays_.resize(static_cast<std::size_t>(depth.width));  // allocates only when the width changes
  for (int u = 0; u < depth.width; ++u)
  {
    const float xu = (static_cast<float>(u) - cx) * inv_fx;
    column_rays_[static_cast<std::size_t>(u)] = { rotation.col(0) * xu, xu * xu };
  }
  const ColumnRay* columns = column_rays_.data();
  // A pixel's base point is z * (ray_u + ray_v) + t, with the column and row parts of the rotated ray.
  struct Row
  {
    const std::uint8_t* data;
    Eigen::Vector3f ray_v;
    float q_v;
    bool any;  // the sensor covers a pixel of this row, whatever the range
  };
  auto row_at = [&](int v)
  {
    const float yv = (static_cast<float>(v) - cy) * inv_fy;
    return Row { depth.data + static_cast<std::size_t>(v) * depth.step_bytes, rotation.col(1) * yv + rotation.col(2),
                 1.0f + yv * yv, false };
  };
  auto pixel = [&](Row& row, int u)
  {
    const float z = depthAt<DepthT>(row.data, u, scale);
    if (!(z > 0.0f))
      return;
    row.any = true;
    col_begin = std::min(col_begin, u);
    col_end = std::max(col_end, u + 1);
    const ColumnRay& column = columns[u];
    const float range2 = z * z * (row.q_v + column.xu2);
    if (range2 < min_range2 || range2 > max_range2)
      return;
    const Eigen::Vector3f p = z * (column.ray_u + row.ray_v) + translation;
    if (p.z() > max_height)
      return;
    const int i = locate.index(p.x(), p.y());
    if (i >= 0)
      addPoint(i, p.z());
  };
  auto finish_row = [&](const Row& row, int v)
  {
    if (row.any)
    {
      row_begin = std::min(row_begin, v);
      row_end = std::max(row_end, v + 1);
    }
  };
  // Two rows half an image apart in step: neighbouring pixels of one row mostly fall in the same cell, and
  // each sum would wait for the previous pixel's store; the other row's pixel, in another cell, fills that wait.
  const int half = (depth.height + 1) / 2;
  for (int v = 0; v < half; ++v)
  {
    Row upper = row_at(v);
    const int v_lower = v + half;
    if (v_lower < depth.height)
    {
      Row lower = row_at(v_lower);
      for (int u = 0; u < depth.width; ++u)
      {
        pixel(upper, u);
        pixel(lower, u);
      }
      finish_row(lower, v_lower);
    }
    else
      for (int u = 0; u < depth.width; ++u)
        pixel(upper, u);
    finish_row(upper, v);
  }
  view.base_from_camera = base_from_camera;
  view.intrinsics = intrinsics;
  view.intrinsics.width = depth.width;
  view.intrinsics.height = depth.height;
  view.valid_col_begin = col_begin;
  view.valid_col_end = col_end;
  view.valid_row_begin = row_begin;
  view.valid_row_end = row_end;
}

const ClassifiedGrid& FloorClassifier::classify(const DepthImageView& depth, const CameraIntrinsics& intrinsics,
                                                const Eigen::Isometry3d& base_from_camera)
{
  if (!depth.validate().empty() ||
      !(std::isfinite(intrinsics.fx) && intrinsics.fx > 0.0 && std::isfinite(intrinsics.fy) && intrinsics.fy > 0.0 &&
        std::isfinite(intrinsics.cx) && std::isfinite(intrinsics.cy)) ||
      !base_from_camera.matrix().allFinite())
    return unknownGrid();
  const auto start = Clock::now();
  beginFrame();
  if (depth.encoding == DepthEncoding::kUnsigned16)
    accumulateDepth<std::uint16_t>(depth, intrinsics, base_from_camera, view_);
  else
    accumulateDepth<float>(depth, intrinsics, base_from_camera, view_);
  finishHeightMap();
  grid_.times.height_map_ms = millisecondsSince(start);
  runStages(view_.valid_col_end > view_.valid_col_begin ? &view_ : nullptr);
  grid_.times.total_ms = millisecondsSince(start);
  return grid_;
}

const ClassifiedGrid& FloorClassifier::classify(const OrganizedCloud& cloud, const Eigen::Isometry3d& base_from_camera)
{
  if (cloud.width <= 0 || cloud.height <= 0 ||
      cloud.points.size() != static_cast<std::size_t>(cloud.width) * static_cast<std::size_t>(cloud.height) ||
      !base_from_camera.matrix().allFinite())
    return unknownGrid();
  const auto start = Clock::now();
  beginFrame();
  const CellLocator locate(params_.grid, rows_, cols_);
  const Eigen::Matrix3f rotation = base_from_camera.linear().cast<float>();
  const Eigen::Vector3f translation = base_from_camera.translation().cast<float>();
  const float min_range2 = static_cast<float>(params_.min_range_m * params_.min_range_m);
  const float max_range2 = static_cast<float>(params_.max_range_m * params_.max_range_m);
  const float max_height = static_cast<float>(params_.max_height_m);
  // For the ray-based stages an organized cloud gives its pinhole back: column = fx x/z + cx (least
  // squares on a sparse sample), and the image area that returned points.
  double su = 0, sa = 0, saa = 0, sau = 0, sv = 0, sb = 0, sbb = 0, sbv = 0;
  int samples = 0;
  int col_begin = cloud.width, col_end = 0, row_begin = cloud.height, row_end = 0;
  for (int v = 0; v < cloud.height; ++v)
  {
    const Eigen::Vector3f* row = cloud.points.data() + static_cast<std::size_t>(v) * cloud.width;
    bool any = false;
    for (int u = 0; u < cloud.width; ++u)
    {
      const Eigen::Vector3f& q = row[u];
      if (!(q.z() > 0.0f) || !std::isfinite(q.x()) || !std::isfinite(q.y()))
        continue;
      any = true;
      col_begin = std::min(col_begin, u);
      col_end = std::max(col_end, u + 1);
      const float range2 = q.squaredNorm();
      if (range2 < min_range2 || range2 > max_range2)
        continue;
      if ((u & 7) == 0 && (v & 7) == 0)
      {
        const double a = q.x() / q.z();
        const double b = q.y() / q.z();
        su += u;
        sa += a;
        saa += a * a;
        sau += a * u;
        sv += v;
        sb += b;
        sbb += b * b;
        sbv += b * v;
        ++samples;
      }
      const Eigen::Vector3f p = rotation * q + translation;
      if (p.z() > max_height)
        continue;
      const int i = locate.index(p.x(), p.y());
      if (i < 0)
        continue;
      addPoint(i, p.z());
    }
    if (any)
    {
      row_begin = std::min(row_begin, v);
      row_end = v + 1;
    }
  }
  finishHeightMap();
  grid_.times.height_map_ms = millisecondsSince(start);

  const ViewModel* view = nullptr;
  if (cloud.isOrganized() && samples >= 20)
  {
    const double det_u = samples * saa - sa * sa;
    const double det_v = samples * sbb - sb * sb;
    if (det_u > 1e-9 && det_v > 1e-9)
    {
      view_.base_from_camera = base_from_camera;
      view_.intrinsics.fx = (samples * sau - sa * su) / det_u;
      view_.intrinsics.cx = (su - view_.intrinsics.fx * sa) / samples;
      view_.intrinsics.fy = (samples * sbv - sb * sv) / det_v;
      view_.intrinsics.cy = (sv - view_.intrinsics.fy * sb) / samples;
      view_.intrinsics.width = cloud.width;
      view_.intrinsics.height = cloud.height;
      view_.valid_col_begin = col_begin;
      view_.valid_col_end = col_end;
      view_.valid_row_begin = row_begin;
      view_.valid_row_end = row_end;
      if (view_.intrinsics.fx > 1.0 && view_.intrinsics.fy > 1.0 && col_end > col_begin)
        view = &view_;
    }
  }
  runStages(view);
  grid_.times.total_ms = millisecondsSince(start);
  return grid_;
}

const ClassifiedGrid& FloorClassifier::classifyElevation(const Eigen::MatrixXf& elevation_m, const ViewModel* view)
{
  if (elevation_m.rows() != rows_ || elevation_m.cols() != cols_)
    return unknownGrid();
  const auto start = Clock::now();
  grid_.layers[layers::kElevation] = elevation_m;
  float* point_count = grid_.layers[layers::kPointCount].data();
  const int n = rows_ * cols_;
  highest_m_ = -1.0;
  for (int i = 0; i < n; ++i)
  {
    sums_[i] = CellSums();
    if (std::isfinite(elevation_m.data()[i]))
    {
      addPoint(i, elevation_m.data()[i]);  // one sample: no spread to judge
      highest_m_ = std::max(highest_m_, static_cast<double>(elevation_m.data()[i]));
    }
    point_count[i] = static_cast<float>(sums_[i].count);
  }
  grid_.times.height_map_ms = millisecondsSince(start);
  runStages(view);
  grid_.times.total_ms = millisecondsSince(start);
  return grid_;
}

const ClassifiedGrid& FloorClassifier::unknownGrid()
{
  for (auto& layer : grid_.layers)
    layer.setConstant(kNaN);
  grid_.layers[layers::kClass].setConstant(static_cast<float>(kUnknown));
  grid_.layers[layers::kHazard].setConstant(0.0f);
  grid_.layers[layers::kPointCount].setConstant(0.0f);
  grid_.layers[layers::kUnknownReason].setConstant(static_cast<float>(UnknownReason::kNoData));
  grid_.classes.setConstant(kUnknown);
  grid_.class_counts.fill(0);
  grid_.class_counts[0] = rows_ * cols_;
  grid_.times = StageTimes();
  return grid_;
}

void FloorClassifier::runStages(const ViewModel* view)
{
  auto& L = grid_.layers;
  auto t = Clock::now();
  classification::fillIsolatedHoles(L[layers::kElevation], params_.fill_max_iterations, L[layers::kElevationFilled],
                                    scratch_a_);
  grid_.times.fill_ms = millisecondsSince(t);

  t = Clock::now();
  classification::shortRangeGradient(L[layers::kElevationFilled], L[layers::kGradient]);
  L[layers::kHazard].setZero();
  classifyShortRange(view);
  suppressSmallBumps();
  grid_.times.gradient_ms = millisecondsSince(t);

  t = Clock::now();
  classification::floorOnlyMean(L[layers::kElevationFilled], grid_.classes, half_window_cells_,
                                params_.smoothing_cuts_at_bumps, L[layers::kElevationSmooth], smoothing_);
  grid_.times.smooth_ms = millisecondsSince(t);

  t = Clock::now();
  classification::longRangeSlope(L[layers::kElevationSmooth], params_.grid.resolution_m, L[layers::kSlope], nullptr);
  const int n = rows_ * cols_;
  std::uint8_t* cls = grid_.classes.data();
  const float* slope = L[layers::kSlope].data();
  const float ramp_min = static_cast<float>(params_.ramp_slope_min_rad);
  // Beyond the thesis: a ramp is a surface, not a line. Where an edge lets the mean filter see a little of
  // another surface along a single row or column, the slope jumps along that line only; an opening of the
  // ramp mask drops features narrower than ramp_min_width_m.
  std::uint8_t* mask = mask_.data();
  bool any_ramp = false;
  for (int i = 0; i < n; ++i)
  {
    const bool ramp = cls[i] == kFloorId && slope[i] > ramp_min;
    any_ramp = any_ramp || ramp;
    mask[i] = (ramp || cls[i] == kBumpId) ? 1 : 0;  // bumps: as set
  }
  if (any_ramp)
  {
    openMask(rampOpeningRadius());
    peelRampBorders();
  }
  for (int i = 0; i < n; ++i)
    if (cls[i] == kFloorId && mask[i])
      cls[i] = kRampId;
  grid_.times.classify_ms = millisecondsSince(t);

  t = Clock::now();
  markBelowFloorAndSteep();
  markBlockSteps();
  suppressSmallBumps();  // the residual test's single cells are the same noise
  if (view)
    markDropEdges(*view);
  if (view)
    markOcclusionShadows(*view);
  else
    std::fill(shadow_.begin(), shadow_.end(), 0);
  judgeRegions(view);
  joinRimsToRaisedRegions();
  enclosedBumpsToObstacles();
  dilateBumps();
  if (view)
    guardEdges(*view);
  markUnjudgeable();
  float* ramp_slope = L[layers::kRampSlope].data();
  float* ramp_direction = L[layers::kRampDirection].data();
  float* class_layer = L[layers::kClass].data();
  const Eigen::MatrixXf& smooth = L[layers::kElevationSmooth];
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      const bool ramp = cls[i] == kRampId;
      ramp_slope[i] = ramp ? slope[i] : kNaN;
      ramp_direction[i] = ramp ? classification::uphillAt(smooth, r, c) : kNaN;
      class_layer[i] = static_cast<float>(cls[i]);
    }
  countClasses();
  grid_.times.hazards_ms = millisecondsSince(t);
}

void FloorClassifier::markUnjudgeable()
{
  // Confidence, last: every stage before judged with the cells' classes as found, so no noisy cell turned
  // unknown here can fake a drop edge or cut the floor's reachability. Pure noise passes both obstacle tests
  // (gradient and local step) at 6 cell sigmas in 1.6e-4 of cells: where unjudgeable_sigmas of them reach
  // obstacle_gradient_m, noise alone can make an obstacle and hide one no taller, so neither floor nor an
  // obstacle of that gradient can be told. A step this many sigmas above the noise is still an edge: gradient
  // obstacles whose gradient and local step both exceed it stay, and so does every hazard of its own test
  // (drops, holes, steep ramps: each of them judged against the noise already) but raised regions (below).
  const int n = rows_ * cols_;
  std::uint8_t* cls = grid_.classes.data();
  const float* h = grid_.layers[layers::kElevationFilled].data();
  const float* gradient = grid_.layers[layers::kGradient].data();
  float* hazard = grid_.layers[layers::kHazard].data();
  float* reason = grid_.layers[layers::kUnknownReason].data();
  float* height_sigma = grid_.layers[layers::kHeightSigma].data();
  const float* sigma = cell_sigma_.data();
  const float k = static_cast<float>(params_.unjudgeable_sigmas);
  const float obstacle = static_cast<float>(params_.obstacle_gradient_m);
  for (int i = 0; i < n; ++i)
  {
    const bool data = std::isfinite(h[i]);
    height_sigma[i] = data ? sigma[i] : kNaN;
    const float noise = k * sigma[i];
    if (data && k > 0.0f && noise > obstacle && cls[i] != kUnknown)
    {
      // A raised region's cells are judged by the region's mean, but its interior in cells this noisy may be
      // noise pooled (far floor of one or two points a cell): its rim stays where it is an edge.
      const bool own_hazard = cls[i] == kObstacleId && hazard[i] != static_cast<float>(HazardCode::kNone) &&
                              hazard[i] != static_cast<float>(HazardCode::kThinObject) &&
                              hazard[i] != static_cast<float>(HazardCode::kRaisedRegion);
      const bool edge = cls[i] == kObstacleId && gradient[i] > noise && localStepAt(h, i % rows_, i / rows_) > noise;
      if (!own_hazard && !edge)
      {
        cls[i] = kUnknown;
        hazard[i] = static_cast<float>(HazardCode::kNone);
        reason[i] = static_cast<float>(UnknownReason::kUnjudgeable);
        continue;
      }
    }
    reason[i] = static_cast<float>(cls[i] == kUnknown ? UnknownReason::kNoData : UnknownReason::kJudged);
  }
}

float FloorClassifier::localStepAt(const float* h, int r, int c) const
{
  // classification::localStep() for one cell: only cells past the obstacle gradient need it.
  const int i = r + c * rows_;
  float lo = h[i], hi = h[i];
  auto take = [&](float other)
  {
    if (std::isfinite(other))
    {
      lo = std::min(lo, other);
      hi = std::max(hi, other);
    }
  };
  if (r > 0)
    take(h[i - 1]);
  if (r + 1 < rows_)
    take(h[i + 1]);
  if (c > 0)
    take(h[i - rows_]);
  if (c + 1 < cols_)
    take(h[i + rows_]);
  return hi - lo;
}

void FloorClassifier::classifyShortRange(const ViewModel* view)
{
  const float* h = grid_.layers[layers::kElevationFilled].data();
  const float* gradient = grid_.layers[layers::kGradient].data();
  float* hazard = grid_.layers[layers::kHazard].data();
  std::uint8_t* cls = grid_.classes.data();
  const float bump = static_cast<float>(params_.bump_gradient_m);
  const float obstacle = static_cast<float>(params_.obstacle_gradient_m);

  // Predicted noise of a cell's mean height: a point at range r seen from height H moves vertically by
  // sigma_z(r) H / r = (a / r^2 + b) r H; a cell of n points averages that down by sqrt(n / c^2) (c: the
  // sensor's noise correlation patch).
  float* threshold = bump_threshold_.data();
  const PixelNoise pixel_noise = resolvePixelNoise(params_, view ? view->intrinsics.fx : 0.0);
  const bool noise_model = view != nullptr && pixel_noise.active() && params_.bump_noise_sigmas > 0.0;
  const Eigen::Vector3d camera = view ? Eigen::Vector3d(view->base_from_camera.translation()) : Eigen::Vector3d::Zero();
  const float k_noise = static_cast<float>(pixel_noise.b_per_m);
  const float k_noise2 = static_cast<float>(pixel_noise.b_per_m * pixel_noise.b_per_m);
  const float a_noise = static_cast<float>(pixel_noise.a_m);
  const bool has_a = pixel_noise.a_m > 0.0;
  const float k_step2 = static_cast<float>(pixel_noise.step_per_m * pixel_noise.step_per_m / 12.0);
  const float inv_patch_area = static_cast<float>(1.0 / (pixel_noise.patch_px * pixel_noise.patch_px));
  const bool correlated = pixel_noise.patch_px > 1.0;
  const float sigmas = static_cast<float>(params_.bump_noise_sigmas);
  // Spread of the points inside a cell (second moment): a cord covering part of a cell hides in the cell's
  // mean (a 12 mm cord leaves at most 5.6 mm in a 2 cm cell) but spreads its points by ~5 mm around it. A
  // step of height h spreads them by at most h / 2, so an excess spread above bump_min_height_m / 2 is an
  // object no sill can be; it must also stand out of what the sensor's noise spreads a floor cell by.
  const bool spread_test = noise_model && params_.spread_noise_sigmas > 0.0;
  const double min_excess_var = 0.25 * params_.bump_min_height_m * params_.bump_min_height_m;
  const double step_var_per_m4 = pixel_noise.step_per_m * pixel_noise.step_per_m / 12.0;
  const double b_var_per_m4 = pixel_noise.b_per_m * pixel_noise.b_per_m;
  std::uint8_t* spread = mask_.data();
  const float top_x = static_cast<float>(params_.grid.center_m.x() + 0.5 * params_.grid.length_x_m);
  const float left_y = static_cast<float>(params_.grid.center_m.y() + 0.5 * params_.grid.length_y_m);
  const float res = static_cast<float>(params_.grid.resolution_m);
  const float cam_x = static_cast<float>(camera.x()), cam_y = static_cast<float>(camera.y());
  const float cam_z = static_cast<float>(camera.z());
  for (int c = 0; c < cols_; ++c)
  {
    const float dy = left_y - (c + 0.5f) * res - cam_y;
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      float t = bump;
      float sigma = 0.0f;
      if (noise_model && std::isfinite(h[i]))
      {
        const float dx = top_x - (r + 0.5f) * res - cam_x;
        const float height = std::max(0.05f, cam_z - h[i]);
        // (range x height)^2: every noise term scales with it, so one sqrt gives sigma.
        const float range2 = dx * dx + dy * dy + height * height;
        const float rh2 = range2 * (height * height);
        // Per pixel, vertically: (a / r^2 + b)^2 r^2 H^2 (a = 0, the Kinect: b^2 r^2 H^2).
        float pixel2 = k_noise2;
        if (has_a)
        {
          const float per_m = k_noise + a_noise / range2;
          pixel2 = per_m * per_m;
        }
        // Noise averages down over the cell's independent samples; the depth quantisation (steps of q z^2,
        // the same for neighbouring pixels) does not: step / sqrt(12) of it stays, seen vertically as H / r.
        const int points = sums_[i].count;
        const float samples = correlated ? std::max(1.0f, static_cast<float>(points) * inv_patch_area)
                                         : static_cast<float>(std::max(1, points));
        sigma = std::sqrt(rh2 * (pixel2 / samples + k_step2));
        t = std::max(t, sigmas * sigma);
        spread[i] = 0;
        if (spread_test && points >= params_.spread_min_points)
        {
          // Per point: noise and quantisation (uniform within a step) both seen vertically as H / r of depth.
          const double per_m4 = has_a ? static_cast<double>(pixel2) : b_var_per_m4;
          const double floor_var = (per_m4 + step_var_per_m4) * rh2;
          const double mean = sums_[i].z / points;
          const double var = std::max(0.0, (sums_[i].z2 - sums_[i].z * mean) / (points - 1));
          // The sample variance of n normal points scatters by var sqrt(2 / (n - 1)).
          const double excess = var - floor_var;
          spread[i] = (excess > min_excess_var &&
                       excess > params_.spread_noise_sigmas * floor_var * std::sqrt(2.0 / (points - 1)))
                          ? 1
                          : 0;
        }
      }
      else
        spread[i] = 0;
      threshold[i] = t;
      cell_sigma_.data()[i] = sigma;
    }
  }

  // On a ramp of slope s every cell differs from both neighbours along the slope by res s, which the
  // gradient adds up (a 12 deg ramp reads 8.5 mm at 2 cm cells): for floor-or-bump, the part of a monotone
  // pair of differences that a drivable ramp (up to ramp_slope_max_rad) explains is taken off. Peaks
  // (cords) and obstacles keep the thesis's full gradient.
  const float ramp_part = static_cast<float>(params_.grid.resolution_m * std::tan(params_.ramp_slope_max_rad));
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
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      if (!std::isfinite(h[i]))
      {
        cls[i] = kUnknown;
        continue;
      }
      const float g = gradient[i];
      if (g > obstacle && localStepAt(h, r, c) > obstacle)
      {
        cls[i] = kObstacleId;
        continue;
      }
      const float tx = axis_term(h[i], r > 0 ? h[i - 1] : kNaN, r + 1 < rows_ ? h[i + 1] : kNaN);
      const float ty = axis_term(h[i], c > 0 ? h[i - rows_] : kNaN, c + 1 < cols_ ? h[i + rows_] : kNaN);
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

int FloorClassifier::minBumpCells() const
{
  const double cell_area = params_.grid.resolution_m * params_.grid.resolution_m;
  return std::max(params_.min_bump_cells, static_cast<int>(std::ceil(params_.min_bump_area_m2 / cell_area - 1e-9)));
}

void FloorClassifier::suppressSmallBumps()
{
  const int min_cells = minBumpCells();
  if (min_cells <= 1)
    return;
  const int n = rows_ * cols_;
  std::uint8_t* cls = grid_.classes.data();
  int* visited = scratch_b_.data();
  int* queue = scratch_c_.data();
  std::fill(visited, visited + n, 0);
  for (int seed = 0; seed < n; ++seed)
  {
    if (cls[seed] != kBumpId || visited[seed])
      continue;
    int head = 0, tail = 0;
    queue[tail++] = seed;
    visited[seed] = 1;
    bool touches_obstacle = false;
    while (head < tail)
    {
      const int i = queue[head++];
      const int r = i % rows_;
      const int c = i / rows_;
      const auto neighbours = neighbours4(i, r, c);
      for (int j : neighbours)
      {
        if (j < 0)
          continue;
        if (cls[j] == kObstacleId)
          touches_obstacle = true;
        else if (cls[j] == kBumpId && !visited[j])
        {
          visited[j] = 1;
          queue[tail++] = j;
        }
      }
    }
    // The thesis's noise: a few cells of bump on open floor. Part of an object's edge is never noise.
    if (tail < min_cells && !touches_obstacle)
      for (int k = 0; k < tail; ++k)
        cls[queue[k]] = kFloorId;
  }
}

void FloorClassifier::markBelowFloorAndSteep()
{
  const int n = rows_ * cols_;
  std::uint8_t* cls = grid_.classes.data();
  const float* h = grid_.layers[layers::kElevationFilled].data();
  const float* smooth = grid_.layers[layers::kElevationSmooth].data();
  const float* slope = grid_.layers[layers::kSlope].data();
  const float* sigma = cell_sigma_.data();
  float* hazard = grid_.layers[layers::kHazard].data();
  const float steep = static_cast<float>(params_.ramp_slope_max_rad);
  const float drop = static_cast<float>(params_.drop_depth_m);
  const float bump_max = static_cast<float>(params_.bump_max_height_m);
  const float residual_sigmas = static_cast<float>(params_.residual_noise_sigmas);
  const float bump_min = static_cast<float>(params_.bump_min_height_m);
  // The mean filter rounds the kink at a ramp's foot and top by up to tan(slope) window / 8 (half the window
  // of a box filter over a corner); on sloped ground that much residual is the filter, not an object.
  const float sloped = static_cast<float>(0.5 * params_.ramp_slope_min_rad);
  const float kink =
      std::max(bump_min, static_cast<float>(std::tan(params_.ramp_slope_max_rad) * (2 * half_window_cells_ + 1) *
                                            params_.grid.resolution_m / 8.0));

  // A ramp is one surface: where enough of it is too steep, all of it is (the mean filter spreads the
  // kink at its foot over half a window, which would leave a drivable-looking strip at the start).
  int* queue = scratch_b_.data();
  int* seen = scratch_c_.data();
  std::fill(seen, seen + n, 0);
  const int min_steep = minBumpCells();
  std::uint8_t* mask = mask_.data();
  // Bump cells (noise, the kink) count as set for the opening, so that they do not erode the surface away.
  bool any_steep = false;
  for (int i = 0; i < n; ++i)
  {
    const bool too_steep = cls[i] == kRampId && slope[i] > steep;
    any_steep = any_steep || too_steep;
    mask[i] = (too_steep || cls[i] == kBumpId) ? 1 : 0;
  }
  if (any_steep)
    openMask(rampOpeningRadius());
  for (int i = 0; i < n; ++i)
    mask[i] = (mask[i] && cls[i] == kRampId) ? 1 : 0;
  // Two passes: the second takes in ramp surfaces that only touch a too-steep one (its gentle foot).
  for (int pass = 0; pass < 2; ++pass)
  {
    if (pass == 1)
      std::fill(seen, seen + n, 0);
    for (int seed = 0; seed < n; ++seed)
    {
      if (cls[seed] != kRampId || seen[seed])
        continue;
      // Through bump cells too: noise or the kink at the foot can part the gentle start from the steep rest.
      int head = 0, tail = 0, too_steep = 0;
      queue[tail++] = seed;
      seen[seed] = 1;
      while (head < tail)
      {
        const int i = queue[head++];
        too_steep += mask[i];
        const int r = i % rows_, c = i / rows_;
        const auto neighbours = neighbours4(i, r, c);
        if (pass == 1)
          for (int j : neighbours)
            if (j >= 0 && cls[j] == kObstacleId && hazard[j] == static_cast<float>(HazardCode::kSteepRamp))
              too_steep = n;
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
      if (too_steep >= std::max(min_steep, ramp_cells / 10))
        for (int k = 0; k < tail; ++k)
        {
          cls[queue[k]] = kObstacleId;
          hazard[queue[k]] = static_cast<float>(HazardCode::kSteepRamp);
        }
    }
  }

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

void FloorClassifier::markBlockSteps()
{
  // Beyond the thesis: far away a cell holds a few points and the bump threshold rises with its noise above
  // a 2 cm step (a mat at 2.6 m: 8 sigma of a cell is ~24 mm). Means over blocks of cells on either side of
  // a cell average that noise down by the block's size, so the step is seen where one cell cannot show it.
  // Its rim found, the plateau inside is judged as a region (judgeRegions). Only level floor is tested (a
  // ramp's blocks differ by its slope) and only floor becomes bump: the test can never make an obstacle.
  const int max_half = params_.block_step_max_half_cells;
  if (max_half <= 0 || !(params_.bump_noise_sigmas > 0.0))
    return;
  const int n = rows_ * cols_;
  std::uint8_t* cls = grid_.classes.data();
  const float* h = grid_.layers[layers::kElevationFilled].data();
  const float* sigma = cell_sigma_.data();
  const float* threshold = bump_threshold_.data();
  const float* smooth = grid_.layers[layers::kElevationSmooth].data();
  const float bump_gradient = static_cast<float>(params_.bump_gradient_m);
  // Floor and ramp only: an obstacle's height must not leak into a block (that edge is found anyway).
  box_sums_.build(
      [&](int i, double& value, double& weight)
      {
        if (std::isfinite(h[i]) && cls[i] != kObstacleId && cls[i] != kUnknown)
        {
          value = h[i];
          weight = 1.0;
        }
      });
  auto block = [&](int half, int rc, int cc, double& mean_m, double& cells)
  {
    const int side = 2 * half + 1;
    double sum = 0.0;
    if (!box_sums_.box(rc, cc, half, sum, cells) || cells < 0.5 * side * side)
      return false;
    mean_m = sum / cells;
    return true;
  };
  const double sigmas = params_.bump_noise_sigmas;
  // Level floor may rise by ramp_slope_min_rad between two blocks' centres.
  const double rise_per_cell = params_.grid.resolution_m * std::tan(params_.ramp_slope_min_rad);
  std::uint8_t* mark = mask_.data();
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      mark[i] = 0;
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
          double a = 0.0, b = 0.0, na = 0.0, nb = 0.0;
          if (!block(half, r - dr, c - dc, a, na) || !block(half, r + dr, c + dc, b, nb))
            continue;
          const double step = std::fabs(a - b) - allowance;
          // On the high side of the step only: the rim stays on the object, the floor before it stays floor.
          if (!(step > params_.bump_gradient_m && step > best && h[i] - std::min(a, b) > 0.5 * std::fabs(a - b)))
            continue;
          // The cells' noise averages down over each block (neighbouring cells see nearly the same noise
          // level): step > sigmas sigma sqrt(1/na + 1/nb), squared (the hot loop's sqrt stalled it).
          const double noise = sigmas * sigma[i];
          if (step * step * na * nb > noise * noise * (na + nb))
            best = step;
        }
      // Up to a bump's height: a taller step is an obstacle's, and its edge is the gradient's to find.
      mark[i] = best > 0.0 && best <= params_.bump_max_height_m ? 1 : 0;
    }
  for (int i = 0; i < n; ++i)
    if (mark[i])
      cls[i] = kBumpId;
}

void FloorClassifier::peelRampBorders()
{
  // The floor-only mean blurs a ramp's foot and top by half a window: floor there sees part of the ramp, and
  // its slope rises linearly from 0 half a window out to half the ramp's slope at the foot (and on to the
  // full slope half a window up the ramp). So from the floor inward, a ramp candidate flatter than half its
  // region's median slope is floor: the border moves to the foot. Only cells joined to level floor through
  // such cells are peeled, so a ramp's inside never turns to floor.
  const int n = rows_ * cols_;
  const std::uint8_t* cls = grid_.classes.data();
  const float* slope = grid_.layers[layers::kSlope].data();
  std::uint8_t* mask = mask_.data();
  int* label = scratch_c_.data();
  int* queue = scratch_b_.data();
  float* values = ramp_slopes_.data();
  float* half_median = values + n;
  auto candidate = [&](int i) { return cls[i] == kFloorId && mask[i] != 0; };
  const float steep = static_cast<float>(params_.ramp_slope_max_rad);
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
      for (int j : neighbours4(i, i % rows_, i / rows_))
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
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      if (candidate(i) && slope[i] < half_median[label[i]] &&
          anyNeighbour4(i, r, c, [&](int j) { return cls[j] == kFloorId && mask[j] == 0; }))
        peel(i);
    }
  while (head < tail)
  {
    const int i = queue[head++];
    for (int j : neighbours4(i, i % rows_, i / rows_))
      if (j >= 0 && candidate(j) && slope[j] < half_median[label[j]])
        peel(j);
  }
}

int FloorClassifier::rampOpeningRadius() const
{
  return std::max(0, static_cast<int>((params_.ramp_min_width_m / params_.grid.resolution_m - 1.0) / 2.0));
}

void FloorClassifier::openMask(int radius)
{
  if (radius <= 0)
    return;
  // Binary opening (erosion, then dilation inside the original mask) with a (2 radius + 1)^2 square, by
  // integral images; cells outside the grid count as set, so the grid's border erodes nothing.
  std::uint8_t* mask = mask_.data();
  auto build = [&](int bit) { mask_counts_.build([&](int i, int&, int& weight) { weight = (mask[i] >> bit) & 1; }); };
  auto box = [&](int r, int c, int& area)
  {
    const int r0 = std::max(0, r - radius), r1 = std::min(rows_, r + radius + 1);
    const int c0 = std::max(0, c - radius), c1 = std::min(cols_, c + radius + 1);
    area = (r1 - r0) * (c1 - c0);
    int unused = 0, set = 0;
    mask_counts_.box(r, c, radius, unused, set);
    return set;
  };
  build(0);
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      int area = 0;
      if ((mask[i] & 1) && box(r, c, area) == area)
        mask[i] |= 2;  // survives the erosion
    }
  build(1);
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      int area = 0;
      mask[i] = ((mask[i] & 1) && box(r, c, area) > 0) ? 1 : 0;
    }
}

void FloorClassifier::dilateBumps()
{
  // An object covering part of a cell moves its mean by that part only: the cells beside a bump may hold
  // some of it. They become bump too (still drivable, but the planner sees the object's full extent).
  const int passes = std::max(0, static_cast<int>(std::lround(params_.bump_margin_m / params_.grid.resolution_m)));
  std::uint8_t* cls = grid_.classes.data();
  int* grow = scratch_b_.data();
  for (int pass = 0; pass < passes; ++pass)
  {
    int num_grow = 0;
    for (int c = 0; c < cols_; ++c)
      for (int r = 0; r < rows_; ++r)
      {
        const int i = r + c * rows_;
        if (isLevelCandidate(cls[i]) && anyNeighbour4(i, r, c, [&](int j) { return cls[j] == kBumpId; }))
          grow[num_grow++] = i;
      }
    for (int k = 0; k < num_grow; ++k)
      cls[grow[k]] = kBumpId;
  }
}

void FloorClassifier::guardEdges(const ViewModel& view)
{
  // Beyond the thesis, for the person on the chair: an obstacle that reaches the ragged border of the image
  // goes on beyond it. The drivable cells beside it within the border, partly seen, may hold its unseen part
  // (a wall's foot where the side of the view cuts it): floor and ramp cells there join it, for two cells
  // along the border.
  std::uint8_t* cls = grid_.classes.data();
  float* hazard = grid_.layers[layers::kHazard].data();
  int* grow = scratch_b_.data();
  float* grow_hazard = reinterpret_cast<float*>(scratch_a_.data());
  const ViewBounds bounds(view, params_);
  for (int pass = 0; pass < 2; ++pass)
  {
    int num_grow = 0;
    for (int c = 0; c < cols_; ++c)
      for (int r = 0; r < rows_; ++r)
      {
        const int i = r + c * rows_;
        if (!isLevelCandidate(cls[i]))  // floor and ramp: a bump stays a bump
          continue;
        int obstacle = -1;
        for (int j : neighbours4(i, r, c))
          if (j >= 0 && cls[j] == kObstacleId)
            obstacle = j;
        if (obstacle < 0 || bounds.place(params_.grid.cellCenter(r, c)) != ViewPlace::kBorder)
          continue;
        grow_hazard[num_grow] = hazard[obstacle];
        grow[num_grow++] = i;
      }
    for (int k = 0; k < num_grow; ++k)
    {
      cls[grow[k]] = kObstacleId;
      hazard[grow[k]] = grow_hazard[k];
    }
    if (num_grow == 0)
      break;
  }
}

void FloorClassifier::enclosedBumpsToObstacles()
{
  // A bump that touches no floor or ramp is inside an obstacle (speckle on a too-steep ramp, a box's
  // rim): nothing leads onto it, so nothing may drive there.
  const int n = rows_ * cols_;
  std::uint8_t* cls = grid_.classes.data();
  float* hazard = grid_.layers[layers::kHazard].data();
  int* queue = scratch_b_.data();
  int* seen = scratch_c_.data();
  std::fill(seen, seen + n, 0);
  for (int seed = 0; seed < n; ++seed)
  {
    if (cls[seed] != kBumpId || seen[seed])
      continue;
    int head = 0, tail = 0;
    bool open = false;
    queue[tail++] = seed;
    seen[seed] = 1;
    while (head < tail)
    {
      const int i = queue[head++];
      const int r = i % rows_, c = i / rows_;
      const auto neighbours = neighbours4(i, r, c);
      for (int j : neighbours)
      {
        if (j < 0)
          continue;
        if (isLevelCandidate(cls[j]))
          open = true;
        else if (cls[j] == kBumpId && !seen[j])
        {
          seen[j] = 1;
          queue[tail++] = j;
        }
      }
    }
    if (!open)
      for (int k = 0; k < tail; ++k)
      {
        cls[queue[k]] = kObstacleId;
        hazard[queue[k]] = static_cast<float>(HazardCode::kRaisedRegion);
      }
  }
}

void FloorClassifier::markDropEdges(const ViewModel& view)
{
  const Eigen::Vector3d camera = view.base_from_camera.translation();
  const double camera_height = camera.z();
  if (!(camera_height > 0.05))
    return;
  const CameraIntrinsics& k = view.intrinsics;
  const double focal = std::min(k.fx, k.fy);
  const double resolution = params_.grid.resolution_m;
  // The gap that counts as evidence is at least drop_probe_m long (fine cells are sparsely hit far away even
  // on level floor; a drop leaves a long gap).
  const double probe = std::max(resolution, params_.drop_probe_m);
  const int probe_cells = std::max(1, static_cast<int>(std::lround(probe / resolution)));
  const double max_spacing = params_.drop_min_sampling * probe;
  // The structured-light projector sits beside the camera: floor it cannot light returns nothing either,
  // so shadow from its viewpoint is excused too (Kinect v1 baseline 7.5 cm; both sides, sign varies).
  const double projector_baseline_m = 0.075;
  const Eigen::Vector3d camera_x_in_base = view.base_from_camera.linear().col(0);
  const Eigen::Vector3d sources[3] = { camera, camera + projector_baseline_m * camera_x_in_base,
                                       camera - projector_baseline_m * camera_x_in_base };
  const float* h = grid_.layers[layers::kElevationFilled].data();
  float* hazard = grid_.layers[layers::kHazard].data();
  std::uint8_t* cls = grid_.classes.data();
  const float bump = static_cast<float>(params_.bump_gradient_m);
  const CellLocator locate(params_.grid, rows_, cols_);

  const ViewBounds bounds(view, params_);

  const double highest_m = highest_m_;  // the hole fill's means never exceed it

  // Candidates first (marking changes the classes the frontier test reads).
  int* frontier = scratch_b_.data();
  int num_frontier = 0;
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      if (cls[i] != kUnknown)
        continue;
      const bool next_to_drivable = (r > 0 && isDrivable(cls[i - 1])) || (r + 1 < rows_ && isDrivable(cls[i + 1])) ||
                                    (c > 0 && isDrivable(cls[i - rows_])) ||
                                    (c + 1 < cols_ && isDrivable(cls[i + rows_]));
      if (next_to_drivable)
        frontier[num_frontier++] = i;
    }

  int* deferred = scratch_a_.data();
  float* deferred_range = reinterpret_cast<float*>(scratch_a_.data() + rows_ * cols_);
  int num_deferred = 0;
  auto markEdge = [&](int i, double range)
  {
    const int r = i % rows_, c = i / rows_;
    cls[i] = kObstacleId;
    hazard[i] = static_cast<float>(HazardCode::kDropEdge);
    // The edge itself is the danger (thesis: "the edges of stairs, going up and going down"), and depth
    // noise spills floor points a little past it: the drivable cells across the edge join it, for
    // drop_edge_margin_m and then for as long as they hold fewer points than level floor there would.
    const double expected_points = resolution * resolution * k.fx * k.fy * camera_height / (range * range * range);
    const int margin_cells = std::max(1, static_cast<int>(std::lround(params_.drop_edge_margin_m / resolution)));
    // The diagonals too, for the margin only: where the edge turns a corner its margin goes round it.
    const int steps[8][2] = { { -1, 0 }, { 1, 0 }, { 0, -1 }, { 0, 1 }, { -1, -1 }, { -1, 1 }, { 1, -1 }, { 1, 1 } };
    for (const auto& step : steps)
    {
      const bool diagonal = step[0] != 0 && step[1] != 0;
      int rr = r, cc = c;
      for (int k_back = 1; k_back <= (diagonal ? margin_cells : margin_cells + 2); ++k_back)
      {
        rr += step[0];
        cc += step[1];
        if (rr < 0 || cc < 0 || rr >= rows_ || cc >= cols_)
          break;
        const int j = rr + cc * rows_;
        if (!isDrivable(cls[j]) || (k_back > margin_cells && sums_[j].count >= 0.5 * expected_points))
          break;
        cls[j] = kObstacleId;
        hazard[j] = static_cast<float>(HazardCode::kDropEdge);
      }
    }
  };

  // A gap behind something standing up is its shadow, not a drop: the floor point cannot be seen. A drivable
  // object (a cable, a mat) casts a shadow a few cm long, and it may lie right at a real drop's edge: its
  // shadow excuses the gap only where the rays find the floor again beyond the gap, level with the floor
  // before the object, no farther than the shadow the tallest bump could cast from there. A drop shows
  // lower floor there, or nothing.
  const double tan_ramp = std::tan(params_.ramp_slope_max_rad);
  const double ray_step = std::max(0.5 * resolution, 0.01);
  struct Ray
  {
    Eigen::Vector2d from, unit;
    double distance;  // ground distance from the source to the edge point [m]
  };
  auto cell_on = [&](const Ray& ray, double s_m)
  {
    const Eigen::Vector2d q = ray.from + s_m * ray.unit;
    return locate.index(static_cast<float>(q.x()), static_cast<float>(q.y()));
  };
  // Mean height of the floor and ramp cells on the ray between s0 and s1 lower than below_m [m], or 0 (the
  // robot's floor).
  auto floor_on = [&](const Ray& ray, double s0, double s1, double below_m)
  {
    double sum = 0.0;
    int cells = 0;
    for (double s_m = std::max(0.0, s0); s_m < s1; s_m += 0.5 * resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j >= 0 && (cls[j] == kFloorId || cls[j] == kRampId) && std::isfinite(h[j]) && h[j] < below_m)
      {
        sum += h[j];
        ++cells;
      }
    }
    return cells > 0 ? sum / cells : 0.0;
  };
  // The first cells with data beyond the edge on the ray, pooled until they hold half the points one cell of
  // level floor would there and 2 at least (far away a fine cell holds one point or none), in min_cells cells or
  // more: their mean height, the sum of their predicted variances, and where that happened. False when the ray
  // leaves the grid or reaches end_m first.
  const float* sigma = cell_sigma_.data();
  struct Pooled
  {
    double mean_m = 0.0, var_m2 = 0.0, s_m = 0.0;
    int cells = 0;
  };
  auto pool_beyond = [&](const Ray& ray, double end_m, double eye_height, int min_cells, Pooled& out)
  {
    out = Pooled();
    double sum = 0.0, points = 0.0;
    int last = -1;
    for (double s_m = ray.distance + 0.5 * resolution; s_m <= end_m; s_m += 0.5 * resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j < 0)
        return false;
      if (j == last || !std::isfinite(h[j]) || sums_[j].count == 0)
        continue;
      last = j;
      sum += static_cast<double>(h[j]) * sums_[j].count;
      points += sums_[j].count;
      out.var_m2 += static_cast<double>(sigma[j]) * sigma[j];
      ++out.cells;
      const double range = std::hypot(s_m, eye_height);
      const double expected = resolution * resolution * k.fx * k.fy * eye_height / (range * range * range);
      if (points >= std::max(2.0, 0.5 * expected) && out.cells >= min_cells)
      {
        out.mean_m = sum / points;
        out.s_m = s_m;
        return true;
      }
    }
    return false;
  };
  auto low_blocker_explains = [&](const Ray& ray, double source_z, double blocker_s, double floor_m)
  {
    const double eye_height = source_z - floor_m;
    const double tallest = params_.bump_max_height_m;
    const double shadow_end = blocker_s * eye_height / std::max(0.05, eye_height - tallest) + 2.0 * resolution;
    // A point scattered into the shadow (noise off the object's top, spill past an edge) is no floor.
    Pooled pooled;
    if (!pool_beyond(ray, shadow_end, eye_height, 1, pooled))
      return false;
    // Level, or lower by a bump's height at most (a mat's far side steps down to the floor it lies on).
    const double rise = pooled.mean_m - floor_m;
    const double allowance = params_.level_tolerance_m + (pooled.s_m - blocker_s) * tan_ramp;
    return rise <= allowance && rise >= -params_.bump_max_height_m - allowance;
  };
  // The ray from a source (camera or projector) to the edge point; false when the point is too near it.
  auto ray_to = [&](const Eigen::Vector2d& edge, const Eigen::Vector3d& source, Ray& ray)
  {
    ray.from = source.head<2>();
    const Eigen::Vector2d along = edge - ray.from;
    ray.distance = along.norm();
    if (!(ray.distance > 4.0 * resolution))
      return false;
    ray.unit = along / ray.distance;
    return true;
  };
  auto in_shadow = [&](const Ray& ray, const Eigen::Vector3d& source)
  {
    const double end = ray.distance - 1.5 * resolution;
    // Nothing in the grid stands higher than highest_m: the ray can only be blocked where it is lower.
    const double low_enough = ray.distance * (1.0 - (highest_m + params_.occlusion_margin_m) / source.z());
    for (double s_m = std::max(ray_step, low_enough); s_m < end; s_m += ray_step)
    {
      const int j = cell_on(ray, s_m);
      if (j < 0 || !std::isfinite(h[j]))
        continue;
      const double ray_z = source.z() * (1.0 - s_m / ray.distance);
      if (!(h[j] > bump && h[j] > ray_z - params_.occlusion_margin_m))
        continue;
      // The floor the object stands on: before it on the ray, leaving out its own top (a box's top is floor
      // to the classifier until its region is judged).
      const double floor_m = floor_on(ray, s_m - 1.0, s_m - 0.5 * resolution, h[j] - params_.bump_min_height_m);
      if (h[j] - floor_m > params_.bump_max_height_m || low_blocker_explains(ray, source.z(), s_m, floor_m))
        return true;
    }
    return false;
  };
  // The cells right before the edge are left out above: level floor's noise there must not excuse a real
  // drop. A cable there is a bump, or its cells (which mix it with floor) stand out of the floor before it by
  // bump_min_height_m; it still casts a shadow a few fine cells long.
  auto bump_at_edge = [&](const Ray& ray, const Eigen::Vector3d& source)
  {
    const double zone = 2.0 * resolution;
    const double floor_m = floor_on(ray, ray.distance - zone - 3.0 * resolution, ray.distance - zone,
                                    std::numeric_limits<double>::infinity());
    for (double s_m = ray.distance - zone; s_m < ray.distance; s_m += 0.5 * resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j < 0 || !std::isfinite(h[j]) || h[j] - floor_m > params_.bump_max_height_m)
        continue;
      if (cls[j] == kBumpId || h[j] - floor_m > params_.bump_min_height_m)
        return low_blocker_explains(ray, source.z(), s_m, floor_m);
    }
    return false;
  };

  // Active stereo: a texture hole. The floor before the gap and the floor the camera's ray finds again beyond
  // it, within texture_hole_max_m, are one level (level_tolerance_m and 3 sigmas of their noise): nothing
  // there dropped. A drop shows lower floor beyond, or nothing.
  const double hole_max = resolvePixelNoise(params_, k.fx).texture_hole_max_m;
  auto texture_hole = [&](const Ray& ray, double source_z)
  {
    double before_sum = 0.0, before_var = 0.0;
    int before = 0;
    for (double s_m = ray.distance - 0.3; s_m < ray.distance - 0.5 * resolution; s_m += resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j >= 0 && (cls[j] == kFloorId || cls[j] == kRampId) && std::isfinite(h[j]))
      {
        before_sum += h[j];
        before_var += static_cast<double>(sigma[j]) * sigma[j];
        ++before;
      }
    }
    if (before < 3)
      return false;
    const double floor_m = before_sum / before;
    Pooled pooled;
    if (!pool_beyond(ray, ray.distance + hole_max, source_z - floor_m, 2, pooled))
      return false;
    const double noise =
        3.0 * std::sqrt(before_var / (before * before) + pooled.var_m2 / (pooled.cells * pooled.cells));
    return std::fabs(pooled.mean_m - floor_m) <= params_.level_tolerance_m + noise;
  };

  for (int k_cell = 0; k_cell < num_frontier; ++k_cell)
  {
    const int i = frontier[k_cell];
    const int r = i % rows_;
    const int c = i / rows_;
    const Eigen::Vector2d cell_centre = params_.grid.cellCenter(r, c);
    // The floor would have gone on across the edge this cell shares with the drivable ones: the rays are
    // followed to there.
    Eigen::Vector2d toward_known = Eigen::Vector2d::Zero();
    if (r > 0 && isDrivable(cls[i - 1]))
      toward_known.x() += 1.0;  // the previous row is at +x
    if (r + 1 < rows_ && isDrivable(cls[i + 1]))
      toward_known.x() -= 1.0;
    if (c > 0 && isDrivable(cls[i - rows_]))
      toward_known.y() += 1.0;
    if (c + 1 < cols_ && isDrivable(cls[i + rows_]))
      toward_known.y() -= 1.0;
    const Eigen::Vector2d centre =
        cell_centre +
        (toward_known.norm() > 0.0 ? 0.49 * resolution * toward_known.normalized() : Eigen::Vector2d::Zero().eval());
    const Eigen::Vector3d floor_point(centre.x(), centre.y(), 0.0);
    const double range = (floor_point - camera).norm();
    if (range < std::max(params_.min_range_m, params_.sensor_min_range_m) || range > params_.max_range_m - resolution)
      continue;
    // Rays sample level floor every range^2 / (f H) along the line of sight: only where that is well
    // below a cell does an empty cell mean "no floor" rather than "no ray happened to land here".
    if (range * range / (focal * camera_height) > max_spacing)
      continue;
    if (probe_cells > 1)
    {
      // The gap must go on for the probe's length away from the floor.
      const int dr = toward_known.x() > 0.0 ? 1 : (toward_known.x() < 0.0 ? -1 : 0);  // away: +row is -x
      const int dc = toward_known.y() > 0.0 ? 1 : (toward_known.y() < 0.0 ? -1 : 0);
      bool long_gap = true;
      for (int k_out = 1; k_out < probe_cells && long_gap; ++k_out)
      {
        const int rr = r + dr * k_out, cc = c + dc * k_out;
        long_gap = rr >= 0 && cc >= 0 && rr < rows_ && cc < cols_ && !std::isfinite(h[rr + cc * rows_]);
      }
      if (!long_gap)
        continue;
    }
    // The view test at the cell's own centre: the edge it shares with the floor may be inside the image
    // while the cell is outside (the side of the field of view). Within the ragged border the evidence is
    // weak on its own; it counts where an edge found inside leads.
    const ViewPlace place = bounds.place(cell_centre);
    if (place == ViewPlace::kOutside)
      continue;
    const bool inside_margin = place == ViewPlace::kInside;
    // Shadow of something standing up between the eye (or the projector) and this floor point?
    bool shadowed = false;
    for (const Eigen::Vector3d& source : sources)
    {
      Ray ray;
      shadowed = shadowed || (ray_to(centre, source, ray) && (in_shadow(ray, source) || bump_at_edge(ray, source)));
    }
    if (shadowed)
      continue;
    if (hole_max > 0.0)
    {
      Ray ray;
      if (ray_to(centre, camera, ray) && texture_hole(ray, camera.z()))
        continue;
    }
    if (inside_margin)
      markEdge(i, range);
    else
    {
      deferred[num_deferred] = i;
      deferred_range[num_deferred++] = static_cast<float>(range);
    }
  }
  // The edge goes on into the border where it was found inside it.
  for (int pass = 0; pass < 4; ++pass)
    for (int d = 0; d < num_deferred; ++d)
    {
      const int i = deferred[d];
      if (cls[i] != kUnknown)
        continue;
      const int r = i % rows_, c = i / rows_;
      const auto edge = static_cast<float>(HazardCode::kDropEdge);
      if ((r > 0 && hazard[i - 1] == edge) || (r + 1 < rows_ && hazard[i + 1] == edge) ||
          (c > 0 && hazard[i - rows_] == edge) || (c + 1 < cols_ && hazard[i + rows_] == edge))
        markEdge(i, deferred_range[d]);
    }
}

void FloorClassifier::markOcclusionShadows(const ViewModel& view)
{
  // Beyond the thesis: the far edge of a low object (a 2 cm mat) faces away from the camera and casts a
  // shadow on the floor behind it: a band of cells with few points or none (depth noise scatters a few of
  // the top's points into it), which the hole fill and those points bridge in steps smaller than a bump's.
  // Without this the reachable floor flows over the band into the object's top, and the top reads as floor.
  // Along each camera ray: well-sampled cells, a sparse band no longer than the shadow their step casts,
  // then well-sampled cells lower by more than the noise. The reachable floor does not go through such a
  // band (judgeRegions), so the top is judged as a region. Bit 0 of shadow_: in a shadow; bit 1: sparse.
  std::fill(shadow_.begin(), shadow_.end(), 0);
  const Eigen::Vector3d camera = view.base_from_camera.translation();
  const double camera_height = camera.z();
  if (!(camera_height > 0.1))
    return;
  const float* h = grid_.layers[layers::kElevationFilled].data();
  const float* point_count = grid_.layers[layers::kPointCount].data();  // dense floats: fewer cache misses
  const float* sigma = cell_sigma_.data();
  const double resolution = params_.grid.resolution_m;
  const CameraIntrinsics& k = view.intrinsics;
  const double focal = std::min(k.fx, k.fy);
  // Level floor at range d puts points_per_cell_m3 / d^3 points in a cell; a cell with under half of them
  // is sparse. Only where that half is a point or more does a sparse cell say anything.
  const double points_per_cell_m3 = resolution * resolution * k.fx * k.fy * camera_height;
  const double max_dense_range = std::cbrt(0.5 * points_per_cell_m3);
  const double min_step = params_.level_tolerance_m;
  const double max_step = params_.bump_max_height_m;  // a taller edge is an obstacle's, which cuts anyway
  constexpr std::uint8_t kShadow = 1, kSparse = 2;
  bool any_sparse = false;
  {
    // count < expected / 2 as count^2 range^6 < ppc^2 / 4, without a root or a division per cell; cells
    // beyond max_dense_range are never sparse.
    const float top_x = static_cast<float>(params_.grid.center_m.x() + 0.5 * params_.grid.length_x_m - camera.x());
    const float left_y = static_cast<float>(params_.grid.center_m.y() + 0.5 * params_.grid.length_y_m - camera.y());
    const float res = static_cast<float>(resolution);
    const float height2 = static_cast<float>(camera_height * camera_height);
    const float max_range2 = static_cast<float>(max_dense_range * max_dense_range);
    const float quarter_ppc2 = static_cast<float>(0.25 * points_per_cell_m3 * points_per_cell_m3);
    for (int c = 0; c < cols_; ++c)
    {
      const float dy = left_y - (c + 0.5f) * res;
      const float base2 = dy * dy + height2;
      for (int r = 0; r < rows_; ++r)
      {
        const float dx = top_x - (r + 0.5f) * res;
        const float range2 = base2 + dx * dx;
        const int i = r + c * rows_;
        const float count = point_count[i];
        if (range2 <= max_range2 && count * count * range2 * range2 * range2 < quarter_ppc2)
        {
          shadow_[i] = kSparse;
          any_sparse = true;
        }
      }
    }
  }
  if (!any_sparse)
    return;
  const double ds = 0.5 * resolution;
  const CellLocator locate(params_.grid, rows_, cols_);
  int* band = scratch_b_.data();
  // Well sampled: points, and not sparse (beyond max_dense_range any cell with points counts).
  auto dense = [&](int j) { return j >= 0 && point_count[j] > 0.0f && !(shadow_[j] & kSparse); };
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r)
    {
      const int i = r + c * rows_;
      // A band starts beyond a well-sampled cell: a sparse neighbour on the far side along the ray (rows run
      // toward -x, columns toward -y).
      if (!dense(i))
        continue;
      const Eigen::Vector2d centre = params_.grid.cellCenter(r, c);
      const Eigen::Vector2d along = centre - camera.head<2>();
      const bool far_row =
          along.x() > 0.0 ? (r > 0 && (shadow_[i - 1] & kSparse)) : (r + 1 < rows_ && (shadow_[i + 1] & kSparse));
      const bool far_col = along.y() > 0.0 ? (c > 0 && (shadow_[i - rows_] & kSparse))
                                           : (c + 1 < cols_ && (shadow_[i + rows_] & kSparse));
      if (!far_row && !far_col)
        continue;
      const double distance2 = along.squaredNorm();
      if (!(distance2 > resolution * resolution) ||
          distance2 + camera_height * camera_height > max_dense_range * max_dense_range)
        continue;
      const double distance = std::sqrt(distance2);
      const Eigen::Vector2d unit = along / distance;
      // Mean height of up to three well-sampled cells from `t` on along the ray (direction `sign`), by points.
      auto side = [&](double t, double sign, double& mean_m, double& sigma_m)
      {
        double sum = 0.0, points = 0.0, var = 0.0;
        int cells = 0, last = -1;
        for (double u = 0.0; cells < 3 && u <= 3.0 * resolution; u += ds)
        {
          const Eigen::Vector2d q = centre + (t + sign * u) * unit;
          const int j = locate.index(static_cast<float>(q.x()), static_cast<float>(q.y()));
          if (j == last)
            continue;
          last = j;
          if (!dense(j))
            break;
          sum += static_cast<double>(h[j]) * point_count[j];
          points += point_count[j];
          var += static_cast<double>(sigma[j]) * sigma[j];
          ++cells;
        }
        if (cells == 0)
          return false;
        mean_m = sum / points;
        sigma_m = std::sqrt(var) / cells;  // the cells' means averaged
        return true;
      };
      const double slack = 2.0 * resolution + distance * distance / (focal * camera_height);
      const double max_band = distance * max_step / std::max(0.05, camera_height - max_step) + slack;
      int band_cells = 0, last = i;
      double far_t = -1.0;
      for (double t = ds; t <= max_band + resolution; t += ds)
      {
        const Eigen::Vector2d q = centre + t * unit;
        const int j = locate.index(static_cast<float>(q.x()), static_cast<float>(q.y()));
        if (j < 0)
          break;
        if (j == last)
          continue;
        last = j;
        if (dense(j))
        {
          far_t = t;
          break;
        }
        band[band_cells++] = j;
      }
      if (far_t < 0.0 || band_cells == 0)
        continue;
      double near_m = 0.0, near_sigma = 0.0, far_m = 0.0, far_sigma = 0.0;
      if (!side(0.0, -1.0, near_m, near_sigma) || !side(far_t, 1.0, far_m, far_sigma))
        continue;
      const double step = near_m - far_m;
      if (!(step > std::max(min_step, 2.0 * std::hypot(near_sigma, far_sigma))) || step > max_step)
        continue;
      // A ray grazing the edge (at height near_m) meets the lower floor this much farther on.
      const double shadow = distance * step / std::max(0.05, camera_height - near_m);
      if (far_t - resolution > shadow + slack)
        continue;
      for (int b = 0; b < band_cells; ++b)
        shadow_[band[b]] |= kShadow;
    }
  // Where a ray crosses an edge at a grazing angle its shadow is narrower than a cell: a line of single
  // sparse cells, each between well-sampled cells on the camera's side and lower ones beyond.
  for (int c = 1; c + 1 < cols_; ++c)
    for (int r = 1; r + 1 < rows_; ++r)
    {
      const int j = r + c * rows_;
      if (shadow_[j] != kSparse || !std::isfinite(h[j]))
        continue;
      const Eigen::Vector2d to_camera = camera.head<2>() - params_.grid.cellCenter(r, c);
      const double distance2 = to_camera.squaredNorm();
      if (!(distance2 > resolution * resolution) ||
          distance2 + camera_height * camera_height > max_dense_range * max_dense_range)
        continue;
      const double distance = std::sqrt(distance2);
      // Grid steps: +row is -x, +column is -y.
      const double ux = to_camera.x() / distance, uy = to_camera.y() / distance;
      double near_sum = 0.0, near_var = 0.0, far_sum = 0.0, far_var = 0.0;
      int near_cells = 0, far_cells = 0;
      for (int dc = -1; dc <= 1; ++dc)
        for (int dr = -1; dr <= 1; ++dr)
        {
          const int q = j + dr + dc * rows_;
          const double toward = -dr * ux - dc * uy;  // > 0: nearer the camera
          if ((dr == 0 && dc == 0) || !dense(q) || std::fabs(toward) < 0.3)
            continue;
          const double var = static_cast<double>(sigma[q]) * sigma[q];
          if (toward > 0.0)
          {
            near_sum += h[q];
            near_var += var;
            ++near_cells;
          }
          else
          {
            far_sum += h[q];
            far_var += var;
            ++far_cells;
          }
        }
      if (near_cells == 0 || far_cells == 0)
        continue;
      const double step = near_sum / near_cells - far_sum / far_cells;
      const double noise = 2.0 * std::sqrt(near_var / (near_cells * near_cells) + far_var / (far_cells * far_cells));
      if (step > std::max(min_step, noise) && step <= max_step)
        shadow_[j] |= kShadow;
    }
}

void FloorClassifier::judgeRegions(const ViewModel* view)
{
  const int n = rows_ * cols_;
  std::uint8_t* cls = grid_.classes.data();
  const float* h = grid_.layers[layers::kElevationFilled].data();
  float* hazard = grid_.layers[layers::kHazard].data();
  const float level_step = static_cast<float>(params_.bump_gradient_m);
  int* queue = scratch_b_.data();
  int* label = scratch_c_.data();
  std::fill(reached_.begin(), reached_.end(), 0);

  // Seeds: level floor in front of the robot, the first floor the camera sees across the robot's width.
  const Eigen::Vector2d camera =
      view ? Eigen::Vector2d(view->base_from_camera.translation().head<2>()) : Eigen::Vector2d::Zero();
  int near_row = -1;
  for (int c = 0; c < cols_; ++c)
  {
    const double y = params_.grid.cellCenter(0, c).y();
    if (std::fabs(y - camera.y()) > params_.robot_half_width_m)
      continue;
    for (int r = rows_ - 1; r > near_row; --r)
      if (std::isfinite(h[r + c * rows_]) && cls[r + c * rows_] != kUnknown)
      {
        near_row = r;
        break;
      }
  }
  int head = 0, tail = 0;
  if (near_row >= 0)
  {
    const int band = static_cast<int>(std::lround(params_.seed_depth_m / params_.grid.resolution_m));
    for (int c = 0; c < cols_; ++c)
    {
      const double y = params_.grid.cellCenter(0, c).y();
      if (std::fabs(y - camera.y()) > params_.robot_half_width_m)
        continue;
      for (int r = std::max(0, near_row - band); r <= near_row; ++r)
      {
        const int i = r + c * rows_;
        if (isLevelCandidate(cls[i]) && std::fabs(h[i]) <= level_step)
        {
          reached_[i] = 1;
          queue[tail++] = i;
        }
      }
    }
  }
  // Reachable floor: through floor and ramp cells whose heights join without a step. A cell beside a bump
  // or an obstacle is reached but not gone through: along a slanted edge the partly covered cells rise by
  // small steps from the floor to the object's top, and a one-cell gap in an object's rim is no way in.
  auto beside_edge = [&](int i, int r, int c)
  {
    return anyNeighbour4(i, r, c,
                         [&](int j) { return cls[j] == kBumpId || cls[j] == kObstacleId || (shadow_[j] & 1); });
  };
  while (head < tail)
  {
    const int i = queue[head++];
    const int r = i % rows_;
    const int c = i / rows_;
    if (beside_edge(i, r, c))
      continue;
    const auto neighbours = neighbours4(i, r, c);
    for (int j : neighbours)
      if (j >= 0 && !reached_[j] && !(shadow_[j] & 1) && isLevelCandidate(cls[j]) &&
          std::fabs(h[j] - h[i]) <= level_step)
      {
        reached_[j] = 1;
        queue[tail++] = j;
      }
  }

  // Reference: mean height of the reachable floor near each cell (box sums over the grid).
  box_sums_.build(
      [&](int i, double& value, double& weight)
      {
        if (reached_[i])
        {
          value = h[i];
          weight = 1.0;
        }
      });
  const int radius =
      std::max(1, static_cast<int>(std::lround(params_.island_reference_radius_m / params_.grid.resolution_m)));

  // Every other floor-like region: label it and compare it with the reachable floor beside it.
  std::fill(label, label + n, -1);
  int num_regions = 0;
  for (int seed = 0; seed < n; ++seed)
  {
    if (reached_[seed] || label[seed] >= 0 || (shadow_[seed] & 1) || !isLevelCandidate(cls[seed]))
      continue;
    const int region = num_regions++;
    region_sum_[region] = 0.0;
    region_ref_[region] = 0.0;
    region_n_[region] = 0;
    region_nref_[region] = 0;
    region_iref_[region] = 0.0;
    region_niref_[region] = 0;
    region_var_[region] = 0.0;
    head = tail = 0;
    queue[tail++] = seed;
    label[seed] = region;
    while (head < tail)
    {
      const int i = queue[head++];
      const int r = i % rows_;
      const int c = i / rows_;
      region_sum_[region] += h[i];
      region_var_[region] += static_cast<double>(cell_sigma_.data()[i]) * cell_sigma_.data()[i];
      ++region_n_[region];
      double s = 0.0, m = 0.0;
      box_sums_.box(r, c, radius, s, m);
      if (m >= 3.0)
      {
        region_ref_[region] += h[i] - s / m;
        ++region_nref_[region];
        // Cells on the region's rim may be partly covered by what is around it (a box side): the interior
        // gives the height of a plateau.
        bool interior = r > 0 && r + 1 < rows_ && c > 0 && c + 1 < cols_;
        for (int j : { i - 1, i + 1, i - rows_, i + rows_ })
          interior = interior && !reached_[j] && isLevelCandidate(cls[j]) && std::fabs(h[j] - h[i]) <= level_step;
        if (interior)
        {
          region_iref_[region] += h[i] - s / m;
          ++region_niref_[region];
        }
      }
      // A cell beside a shadow joins the region but leads nowhere: the line of single shadow cells along a
      // grazing edge has gaps, and the top must not leak through one into the floor behind it.
      if (anyNeighbour4(i, r, c, [&](int j) { return (shadow_[j] & 1) != 0; }))
        continue;
      const auto neighbours = neighbours4(i, r, c);
      for (int j : neighbours)
        if (j >= 0 && !reached_[j] && label[j] < 0 && !(shadow_[j] & 1) && isLevelCandidate(cls[j]) &&
            std::fabs(h[j] - h[i]) <= level_step)
        {
          label[j] = region;
          queue[tail++] = j;
        }
    }
  }
  // A region level with the floor beside it (floor past a cord, past a shadow) keeps its class; one that is
  // not is a box top, a tread or a pit: not floor the robot can reach. Without reachable floor nearby the
  // robot's own floor (z = 0) is the reference.
  const double tolerance = params_.level_tolerance_m;
  const int min_region_cells = minBumpCells();
  for (int i = 0; i < n; ++i)
  {
    const int region = label[i];
    if (region < 0)
      continue;
    const double dh = region_niref_[region] >= 3 ? region_iref_[region] / region_niref_[region]
                      : region_nref_[region] > 0 ? region_ref_[region] / region_nref_[region]
                                                 : region_sum_[region] / region_n_[region];
    // Level with the robot's own floor (z = 0) is floor too, whatever lies between (floor beside a ramp
    // cut into the floor, behind a wall).
    const double mean_height = region_sum_[region] / region_n_[region];
    if (std::fabs(mean_height) <= tolerance && std::fabs(dh) > tolerance)
      continue;
    if (dh < -params_.drop_depth_m)
    {
      cls[i] = kObstacleId;
      hazard[i] = static_cast<float>(HazardCode::kBelowFloor);
    }
    // A region's mean is as uncertain as its few cells are noisy (a one-cell gap in a far mat's rim): it is
    // an obstacle only beyond that noise, a bump short of it (drivable, still an object).
    else if (dh > params_.bump_max_height_m +
                      params_.residual_noise_sigmas * std::sqrt(region_var_[region]) / region_n_[region])
    {
      cls[i] = kObstacleId;
      hazard[i] = static_cast<float>(HazardCode::kRaisedRegion);
    }
    // A region of noise size off the floor by less than an obstacle is the thesis's noise again (the blob
    // suppression just made it floor); only a real object of bump height becomes a bump.
    else if (std::fabs(dh) > tolerance && region_n_[region] >= min_region_cells)
      cls[i] = kBumpId;
  }

  // The cells of a shadow band were left out of the regions; they are unseen floor between a judged top
  // and what lies behind it, and take the most severe class beside them (a tread's band is no floor).
  for (int pass = 0; pass < 4; ++pass)
  {
    bool changed = false;
    for (int c = 0; c < cols_; ++c)
      for (int r = 0; r < rows_; ++r)
      {
        const int i = r + c * rows_;
        if (!(shadow_[i] & 1) || reached_[i] || !isLevelCandidate(cls[i]))
          continue;
        int worst = -1;
        for (int j : neighbours4(i, r, c))
          if (j >= 0 && (cls[j] == kObstacleId || cls[j] == kBumpId) && (worst < 0 || cls[j] > cls[worst]))
            worst = j;
        if (worst < 0)
          continue;
        cls[i] = cls[worst];
        hazard[i] = hazard[worst];
        changed = true;
      }
    if (!changed)
      break;
  }

  // Every bump blob, measured the same way: an object whose top stands higher above the reachable floor
  // beside it than a bump may (a 30 mm foot whose rim reads as bump) is an obstacle. The upper quartile of
  // its cells' heights reads the top, not the partly covered rim, and not one noisy cell.
  std::fill(label, label + n, -1);
  float* heights = reinterpret_cast<float*>(scratch_a_.data());  // 4 n ints: room for n floats
  for (int seed = 0; seed < n; ++seed)
  {
    if (cls[seed] != kBumpId || label[seed] >= 0)
      continue;
    head = tail = 0;
    queue[tail++] = seed;
    label[seed] = 0;
    int measured = 0;
    while (head < tail)
    {
      const int i = queue[head++];
      const int r = i % rows_;
      const int c = i / rows_;
      double s = 0.0, m = 0.0;
      box_sums_.box(r, c, radius, s, m);
      if (m >= 3.0)
      {
        heights[measured++] = static_cast<float>(h[i] - s / m);
      }
      const auto neighbours = neighbours4(i, r, c);
      for (int j : neighbours)
        if (j >= 0 && label[j] < 0 && cls[j] == kBumpId)
        {
          label[j] = 0;
          queue[tail++] = j;
        }
    }
    if (measured == 0)
      continue;
    float* upper = heights + (3 * measured) / 4;
    std::nth_element(heights, upper, heights + measured);
    float* lower = heights + measured / 4;
    std::nth_element(heights, lower, upper);
    HazardCode code = HazardCode::kNone;
    if (*upper > params_.bump_max_height_m)
      code = HazardCode::kRaisedRegion;
    else if (*lower < -params_.drop_depth_m)
      code = HazardCode::kBelowFloor;
    if (code != HazardCode::kNone)
      for (int k = 0; k < tail; ++k)
      {
        cls[queue[k]] = kObstacleId;
        hazard[queue[k]] = static_cast<float>(code);
      }
  }
}

void FloorClassifier::joinRimsToRaisedRegions()
{
  // The edge of a too-tall object reads as bump where its step is below the obstacle gradient (a 30 mm
  // foot): it belongs to the object. So does a bump cell below the floor at the rim of a hole or a drop
  // (partly over the edge). A step that falls inside a cell spreads the rim over two cells.
  float* hazard = grid_.layers[layers::kHazard].data();
  std::uint8_t* cls = grid_.classes.data();
  const float* h = grid_.layers[layers::kElevationFilled].data();
  const auto raised = static_cast<float>(HazardCode::kRaisedRegion);
  const auto below = static_cast<float>(HazardCode::kBelowFloor);
  const auto drop_edge = static_cast<float>(HazardCode::kDropEdge);
  const float tolerance = static_cast<float>(params_.level_tolerance_m);
  int* rim = scratch_b_.data();
  float* rim_code = reinterpret_cast<float*>(scratch_c_.data());
  for (int pass = 0; pass < 2; ++pass)
  {
    int num_rim = 0;
    for (int c = 0; c < cols_; ++c)
      for (int r = 0; r < rows_; ++r)
      {
        const int i = r + c * rows_;
        if (cls[i] != kBumpId)
          continue;
        const auto neighbours = neighbours4(i, r, c);
        for (int j : neighbours)
        {
          if (j < 0 || cls[j] != kObstacleId)
            continue;
          const bool joins_raised = hazard[j] == raised;
          const bool joins_pit = (hazard[j] == below || hazard[j] == drop_edge) && h[i] < -tolerance;
          if (joins_raised || joins_pit)
          {
            rim_code[num_rim] = hazard[j];
            rim[num_rim++] = i;
            break;
          }
        }
      }
    for (int k = 0; k < num_rim; ++k)
    {
      cls[rim[k]] = kObstacleId;
      hazard[rim[k]] = rim_code[k];
    }
  }
}

void FloorClassifier::countClasses()
{
  grid_.class_counts.fill(0);
  const std::uint8_t* cls = grid_.classes.data();
  const int n = rows_ * cols_;
  for (int i = 0; i < n; ++i)
    ++grid_.class_counts[std::min<int>(cls[i], kNumFloorClasses - 1)];
}

}  // namespace floor_features
