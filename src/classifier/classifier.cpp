// FloorClassifier: the orchestrator. It owns the layers (ClassifiedGrid) and the stages' buffers, sized once in
// allocate(), and calls the stages of include/floor_features/classifier/stages/ in the order of the README's "How it
// classifies" (doc/architecture.md), each with the layers it reads and writes, each timed. A frame only writes
// into the buffers.
#include "floor_features/classifier/classifier.h"

#include "floor_features/classifier/stages/bump_tests.h"
#include "floor_features/classifier/stages/cell_noise.h"
#include "floor_features/classifier/stages/confidence.h"
#include "floor_features/classifier/stages/drop_edges.h"
#include "floor_features/classifier/stages/frame.h"
#include "floor_features/classifier/stages/height_map.h"
#include "floor_features/classifier/stages/outputs.h"
#include "floor_features/classifier/stages/pixel_bumps.h"
#include "floor_features/classifier/stages/ramps.h"
#include "floor_features/classifier/stages/regions.h"
#include "floor_features/classifier/stages/shadows.h"
#include "floor_features/classifier/stages/short_range.h"
#include "floor_features/classifier/stages/speckle.h"
#include "floor_features/classifier/thesis_steps.h"
#include "floor_features/common/validation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace floor_features
{
using classifier::kNaN;
using classifier::kUnknownId;

namespace
{
/// Laps of one frame's stages [ms].
class StageClock
{
public:
  StageClock() : start_(Clock::now()), last_(start_) {}
  /// Time since the previous lap (or the start) [ms].
  double lap()
  {
    const Clock::time_point now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }
  double total() const { return std::chrono::duration<double, std::milli>(Clock::now() - start_).count(); }

private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_, last_;
};

/// The height map's pixels for the stages that go back to them; the caller sets the depth image or cloud.
classifier::FramePixels framePixels(const classifier::HeightMap& height_map, const Eigen::Isometry3d& base_from_camera,
                                    double fx_px)
{
  classifier::FramePixels pixels;
  pixels.cells = height_map.pixelCells().data();
  pixels.heights = height_map.pixelHeights().data();
  pixels.count = static_cast<int>(height_map.pixelCells().size());
  pixels.fx_px = fx_px;
  pixels.base_from_camera = base_from_camera;
  return pixels;
}
void setFrame(classifier::FramePixels& pixels, const DepthImageView& depth)
{
  pixels.depth = &depth;
}
void setFrame(classifier::FramePixels& pixels, const OrganizedCloud& cloud)
{
  pixels.cloud = &cloud;
}

/// A frame with no return at some of its pixels, as the stages after the height map read it: a copy (its buffers
/// allocate only on a new size).
class FrameWithout
{
public:
  const DepthImageView& of(const DepthImageView& depth, const std::vector<int>& left_out)
  {
    const std::size_t pixel_bytes = depth.encoding == DepthEncoding::kUnsigned16 ? 2u : 4u;
    const std::size_t row_bytes = static_cast<std::size_t>(depth.width) * pixel_bytes;
    bytes_.resize(row_bytes * static_cast<std::size_t>(depth.height));
    for (int v = 0; v < depth.height; ++v)
      std::copy_n(depth.data + static_cast<std::size_t>(v) * depth.step_bytes, row_bytes,
                  bytes_.data() + static_cast<std::size_t>(v) * row_bytes);
    for (int i : left_out)  // 0 (16 bits) and 0.0f (32 bits) are no return
      std::fill_n(bytes_.data() + static_cast<std::size_t>(i) * pixel_bytes, pixel_bytes, std::uint8_t { 0 });
    depth_ = depth;
    depth_.data = bytes_.data();
    depth_.step_bytes = row_bytes;
    return depth_;
  }
  const OrganizedCloud& of(const OrganizedCloud& cloud, const std::vector<int>& left_out)
  {
    cloud_.width = cloud.width;
    cloud_.height = cloud.height;
    cloud_.points = cloud.points;
    for (int i : left_out)
      cloud_.points[static_cast<std::size_t>(i)] = Eigen::Vector3f::Constant(kNaN);
    return cloud_;
  }
  /// Room for a depth image of `bytes`, so that the first frame with speckle allocates nothing.
  void reserve(std::size_t bytes) { bytes_.reserve(bytes); }

private:
  std::vector<std::uint8_t> bytes_;
  DepthImageView depth_;
  OrganizedCloud cloud_;
};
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

std::string ThesisParams::validate() const
{
  Reasons why;
  why.positive(bump_gradient_m, "bump_gradient_m");
  why.positive(obstacle_gradient_m, "obstacle_gradient_m");
  why.positive(smoothing_window_m, "smoothing_window_m");
  if (!(bump_gradient_m < obstacle_gradient_m))
    why.add() << "bump_gradient_m (" << bump_gradient_m << ") must be below obstacle_gradient_m ("
              << obstacle_gradient_m << ")";
  why.check(min_bump_cells >= 0 && std::isfinite(min_bump_area_m2) && min_bump_area_m2 >= 0.0,
            "min_bump_cells and min_bump_area_m2 must not be negative");
  why.check(fill_max_iterations >= 0, "fill_max_iterations must not be negative");
  return why.str();
}

std::string HeightMapParams::validate() const
{
  Reasons why;
  why.positive(max_range_m, "max_range_m");
  why.positive(max_height_m, "max_height_m");
  why.check(std::isfinite(min_range_m) && min_range_m >= 0.0 && min_range_m < max_range_m,
            "need 0 <= min_range_m < max_range_m");
  return why.str();
}

std::string NoiseParams::validate() const
{
  Reasons why;
  why.check(std::isfinite(custom.correlation_px) && custom.correlation_px >= 1.0,
            "depth_noise_patch_px must be at least 1");
  why.notNegative(custom.texture_hole_max_m, "texture_hole_max_m");
  if (sensor_profile < 0 || sensor_profile >= kSensorProfileCount)
    why.add() << "sensor_profile must be 0 .. " << kSensorProfileCount - 1
              << " (kinect_v1, realsense_d4xx, tof, measured, custom, auto)";
  const DepthNoiseModel& m = measured_noise;
  // The measured model is checked wherever it is used: measured, and auto (which uses it when it is measured).
  const bool uses_measured = (sensor_profile == kSensorMeasured || sensor_profile == kSensorAuto) && m.measured;
  if (uses_measured)
    why.check(std::isfinite(m.a_m) && m.a_m >= 0.0 && std::isfinite(m.b_per_m) && m.b_per_m >= 0.0 &&
                  std::isfinite(m.quantisation_per_m) && m.quantisation_per_m >= 0.0 && m.a_m + m.b_per_m > 0.0,
              "the measured noise model must have finite a, b, q >= 0 and a + b > 0");
  if (uses_measured)
    why.check(m.correlationValid(), "the measured noise's correlation_px must be 0 (not measured) or 1 .. 32");
  return why.str();
}

std::string BumpTestParams::validate() const
{
  Reasons why;
  why.positive(bump_min_height_m, "bump_min_height_m");
  why.notNegative(bump_margin_m, "bump_margin_m");
  why.check(std::isfinite(spread_noise_sigmas) && spread_noise_sigmas >= 0.0 && spread_min_points >= 2,
            "spread_noise_sigmas must not be negative, spread_min_points at least 2");
  why.positive(pixel_bump_min_height_m, "pixel_bump_min_height_m");
  why.check(
      std::isfinite(pixel_bump_sigmas) && pixel_bump_sigmas >= 0.0 && std::isfinite(pixel_bump_false_rate) &&
          pixel_bump_false_rate > 0.0 && pixel_bump_false_rate < 1.0 && std::isfinite(pixel_bump_min_fraction) &&
          pixel_bump_min_fraction >= 0.0 && pixel_bump_min_fraction <= 1.0,
      "pixel_bump_sigmas must not be negative, pixel_bump_false_rate in (0, 1), pixel_bump_min_fraction in [0, 1]");
  why.check(block_step_max_half_cells >= 0 && block_step_max_half_cells <= 8,
            "block_step_max_half_cells must be 0 .. 8");
  return why.str();
}

std::string RampParams::validate() const
{
  Reasons why;
  why.positive(ramp_slope_min_rad, "ramp_slope_min_rad");
  why.positive(ramp_slope_max_rad, "ramp_slope_max_rad");
  why.notNegative(ramp_min_width_m, "ramp_min_width_m");
  why.check(ramp_slope_min_rad < ramp_slope_max_rad && ramp_slope_max_rad < 1.5,
            "need ramp_slope_min_rad < ramp_slope_max_rad < 1.5 rad");
  if (!(std::isfinite(max_cross_slope_rad) && max_cross_slope_rad > 0.0 && max_cross_slope_rad < 1.5))
    why.add() << "max_cross_slope_rad must be in (0, 1.5) rad (" << max_cross_slope_rad << ")";
  return why.str();
}

std::string RegionParams::validate() const
{
  Reasons why;
  why.positive(level_tolerance_m, "level_tolerance_m");
  why.positive(bump_max_height_m, "bump_max_height_m");
  why.positive(island_reference_radius_m, "island_reference_radius_m");
  why.positive(robot_half_width_m, "robot_half_width_m");
  why.positive(seed_depth_m, "seed_depth_m");
  why.positive(drop_depth_m, "drop_depth_m");
  return why.str();
}

std::string DropParams::validate() const
{
  Reasons why;
  why.positive(drop_min_sampling, "drop_min_sampling");
  why.positive(drop_probe_m, "drop_probe_m");
  why.notNegative(drop_edge_margin_m, "drop_edge_margin_m");
  why.notNegative(occlusion_margin_m, "occlusion_margin_m");
  return why.str();
}

std::string SpeckleParams::validate() const
{
  Reasons why;
  why.check(speckle_max_rows >= 0 && speckle_max_rows <= 64, "speckle_max_rows must be 0 .. 64");
  why.check(std::isfinite(speckle_noise_sigmas) && speckle_noise_sigmas >= 0.0,
            "speckle_noise_sigmas must not be negative");
  why.check(speckle_max_gap_px >= 0 && speckle_max_gap_px <= 64, "speckle_max_gap_px must be 0 .. 64");
  return why.str();
}

std::string ClassifierParams::validate() const
{
  Reasons why;
  const std::string grid_why = grid.validate(), thesis_why = thesis.validate();
  why.include(grid_why);
  why.include(thesis_why);
  why.include(height_map.validate());
  why.include(noise.validate());
  why.include(bumps.validate());
  why.include(ramps.validate());
  why.include(regions.validate());
  why.include(drops.validate());
  why.include(speckle.validate());
  // Across the groups.
  if (grid_why.empty() && thesis_why.empty())
    why.check(thesis.smoothing_window_m >= 3.0 * grid.resolution_m, "smoothing_window_m must span at least 3 cells");
  auto non_negative = [](double value) { return std::isfinite(value) && value >= 0.0; };
  why.check(non_negative(noise.custom.b_per_m) && non_negative(noise.custom.a_m) &&
                non_negative(noise.custom.quantisation_per_m) && non_negative(bumps.bump_noise_sigmas) &&
                non_negative(noise.unjudgeable_sigmas),
            "depth_noise_a_m, depth_noise_per_m, bump_noise_sigmas and unjudgeable_sigmas must not be negative");
  return why.str();
}

/// The stages' own buffers; the layers are grid_'s.
struct FloorClassifier::Stages
{
  classifier::GridShape shape;
  int half_window_cells = 0;
  classifier::HeightMap height_map;
  classifier::CellNoise noise;
  classifier::Scratch scratch;             // scratch.mask carries the spread flags from the noise to step 3
  std::vector<std::uint8_t> shadow_flags;  // occlusion shadows, for the regions
  // Against gravity: heights above a gravity-level plane, their floor-only mean (back in base_footprint; after step 5
  // the chosen mean above the plane), and from it and the robot's the cross slope and uphill direction in the level
  // frame.
  Eigen::MatrixXf level_heights_m, level_smooth_m, cross_slope_rad, uphill_rad;
  Eigen::MatrixXf chosen_smooth_m;  // per cell the mean the slope came from: what the residuals compare with
  classifier::RegionBuffers regions;
  classifier::PixelBumpCounts pixel_bumps;
  // Speckle on glossy floors: its pixels, and the frame without them.
  std::vector<int> speckle;
  FrameWithout without_speckle;
};

FloorClassifier::FloorClassifier(const ClassifierParams& params) : stages_(std::make_unique<Stages>())
{
  setParams(params);
}

FloorClassifier::~FloorClassifier() = default;
FloorClassifier::FloorClassifier(const FloorClassifier& other)
  : params_(other.params_), grid_(other.grid_), view_(other.view_), stages_(std::make_unique<Stages>(*other.stages_))
{
}
FloorClassifier& FloorClassifier::operator=(const FloorClassifier& other)
{
  if (this != &other)
  {
    params_ = other.params_;
    grid_ = other.grid_;
    view_ = other.view_;
    *stages_ = *other.stages_;
  }
  return *this;
}
FloorClassifier::FloorClassifier(FloorClassifier&& other) noexcept = default;
FloorClassifier& FloorClassifier::operator=(FloorClassifier&& other) noexcept = default;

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
  Stages& s = *stages_;
  s.shape = classifier::GridShape { params_.grid.rows(), params_.grid.cols() };
  const int rows = s.shape.rows, cols = s.shape.cols, n = s.shape.cells();
  s.half_window_cells = classifier::smoothingHalfWindowCells(params_.grid, params_.thesis);
  grid_.geometry = params_.grid;
  grid_.layer_names.clear();
  for (int i = 0; i < layers::kCount; ++i)
    grid_.layer_names.emplace_back(layers::name(i));
  grid_.layers.assign(layers::kCount, Eigen::MatrixXf::Constant(rows, cols, kNaN));
  grid_.classes.setConstant(rows, cols, kUnknownId);
  grid_.class_counts.fill(0);
  grid_.class_counts[0] = n;
  grid_.times = StageTimes();
  s.height_map.allocate(s.shape);
  s.noise.allocate(s.shape, params_.thesis);
  s.scratch.allocate(s.shape);
  s.shadow_flags.assign(static_cast<std::size_t>(n), 0);
  s.regions.allocate(s.shape);
  s.pixel_bumps.allocate(s.shape);
  s.level_heights_m.setConstant(rows, cols, kNaN);
  s.level_smooth_m.setConstant(rows, cols, kNaN);
  s.cross_slope_rad.setConstant(rows, cols, kNaN);
  s.uphill_rad.setConstant(rows, cols, kNaN);
  s.chosen_smooth_m.setConstant(rows, cols, kNaN);
}

const ClassifiedGrid& FloorClassifier::classify(const DepthImageView& depth, const CameraIntrinsics& intrinsics,
                                                const Eigen::Isometry3d& base_from_camera, const RobotTilt* tilt)
{
  if (!depth.validate().empty() ||
      !(std::isfinite(intrinsics.fx) && intrinsics.fx > 0.0 && std::isfinite(intrinsics.fy) && intrinsics.fy > 0.0 &&
        std::isfinite(intrinsics.cx) && std::isfinite(intrinsics.cy)) ||
      !base_from_camera.matrix().allFinite())
    return unknownGrid();
  StageClock clock;
  auto& L = grid_.layers;
  // 1. Height map; glossy floors' speckle found in it and left out.
  Stages& s = *stages_;
  bool seen = s.height_map.fromDepth(params_.grid, params_.height_map, depth, intrinsics, base_from_camera,
                                     L[layers::kElevation], L[layers::kPointCount], view_);
  classifier::FramePixels pixels = framePixels(s.height_map, base_from_camera, intrinsics.fx);
  pixels.depth = &depth;
  StageClock speckle_clock;
  reserveSpeckleBuffers(static_cast<std::size_t>(depth.width) *
                        (depth.encoding == DepthEncoding::kUnsigned16 ? 2u : 4u) *
                        static_cast<std::size_t>(depth.height));
  if (seen)
    seen = leaveOutSpeckle(depth, &intrinsics, base_from_camera, pixels);
  grid_.times.speckle_ms = speckle_clock.lap();
  grid_.times.height_map_ms = clock.lap();
  runStages(seen ? &view_ : nullptr, tilt, &pixels);
  grid_.times.total_ms = clock.total();
  return grid_;
}

const ClassifiedGrid& FloorClassifier::classify(const OrganizedCloud& cloud, const Eigen::Isometry3d& base_from_camera,
                                                const RobotTilt* tilt)
{
  if (cloud.width <= 0 || cloud.height <= 0 ||
      cloud.points.size() != static_cast<std::size_t>(cloud.width) * static_cast<std::size_t>(cloud.height) ||
      !base_from_camera.matrix().allFinite())
    return unknownGrid();
  StageClock clock;
  auto& L = grid_.layers;
  // 1. Height map; glossy floors' speckle found in it and left out.
  Stages& s = *stages_;
  bool seen = s.height_map.fromCloud(params_.grid, params_.height_map, cloud, base_from_camera, L[layers::kElevation],
                                     L[layers::kPointCount], view_);
  classifier::FramePixels pixels = framePixels(s.height_map, base_from_camera, view_.intrinsics.fx);
  pixels.cloud = &cloud;
  StageClock speckle_clock;
  reserveSpeckleBuffers(2 * cloud.points.size());
  if (seen && cloud.isOrganized())
    seen = leaveOutSpeckle(cloud, &view_.intrinsics, base_from_camera, pixels);
  grid_.times.speckle_ms = speckle_clock.lap();
  grid_.times.height_map_ms = clock.lap();
  runStages(seen ? &view_ : nullptr, tilt, &pixels);
  grid_.times.total_ms = clock.total();
  return grid_;
}

const ClassifiedGrid& FloorClassifier::classifyElevation(const Eigen::MatrixXf& elevation_m, const ViewModel* view,
                                                         const RobotTilt* tilt)
{
  if (elevation_m.rows() != stages_->shape.rows || elevation_m.cols() != stages_->shape.cols)
    return unknownGrid();
  StageClock clock;
  auto& L = grid_.layers;
  stages_->height_map.fromElevation(elevation_m, L[layers::kElevation], L[layers::kPointCount]);
  grid_.times.height_map_ms = clock.lap();
  runStages(view, tilt, nullptr);
  grid_.times.total_ms = clock.total();
  return grid_;
}

const ClassifiedGrid& FloorClassifier::unknownGrid()
{
  for (auto& layer : grid_.layers)
    layer.setConstant(kNaN);
  grid_.layers[layers::kClass].setConstant(static_cast<float>(kUnknownId));
  grid_.layers[layers::kHazard].setConstant(0.0f);
  grid_.layers[layers::kPointCount].setConstant(0.0f);
  grid_.layers[layers::kUnknownReason].setConstant(static_cast<float>(UnknownReason::kNoData));
  grid_.classes.setConstant(kUnknownId);
  grid_.class_counts.fill(0);
  grid_.class_counts[0] = stages_->shape.cells();
  grid_.times = StageTimes();
  grid_.against_gravity = false;
  return grid_;
}

void FloorClassifier::reserveSpeckleBuffers(std::size_t depth_bytes)
{
  // Sized by the first frame of a size (a cloud's as a 16-bit image of its size), so a depth image with speckle after
  // frames without allocates nothing; a frame with more speckle pixels than a sixteenth of its pixels, more than any
  // before, grows the list once. A cloud's copy (12 bytes a pixel) is made by the first cloud with speckle.
  Stages& s = *stages_;
  s.without_speckle.reserve(depth_bytes);
  s.speckle.reserve(depth_bytes / 2 / 16);
}

template <typename Frame>
bool FloorClassifier::leaveOutSpeckle(const Frame& frame, const CameraIntrinsics* intrinsics,
                                      const Eigen::Isometry3d& base_from_camera, classifier::FramePixels& pixels)
{
  Stages& s = *stages_;
  classifier::findSpeckle(params_, pixels, intrinsics, frame.width, frame.height, s.speckle);
  if (s.speckle.empty())
    return true;
  const Frame& without = s.without_speckle.of(frame, s.speckle);
  auto& L = grid_.layers;
  bool seen = false;
  if constexpr (std::is_same<Frame, OrganizedCloud>::value)  // a cloud's pinhole is fitted again
    seen = s.height_map.leaveOut(s.speckle, without, params_.height_map, base_from_camera, L[layers::kElevation],
                                 L[layers::kPointCount], view_);
  else
    seen = s.height_map.leaveOut(s.speckle, without, L[layers::kElevation], L[layers::kPointCount], view_);
  setFrame(pixels, without);  // the pixels' cells and heights: the same buffers, the speckle's now in no cell
  return seen;
}

void FloorClassifier::runStages(const ViewModel* view, const RobotTilt* tilt, const classifier::FramePixels* pixels)
{
  using namespace classifier;
  Stages& s = *stages_;
  const GridShape g = s.shape;
  const ClassifierParams& p = params_;
  // The layers, by name: each stage below reads the ones before it and writes its own.
  auto& L = grid_.layers;
  const Eigen::MatrixXf& elevation = L[layers::kElevation];
  const Eigen::MatrixXf& points = L[layers::kPointCount];
  Eigen::MatrixXf& filled = L[layers::kElevationFilled];
  Eigen::MatrixXf& gradient = L[layers::kGradient];
  Eigen::MatrixXf& smooth = L[layers::kElevationSmooth];
  Eigen::MatrixXf& slope = L[layers::kSlope];
  Eigen::MatrixXf& hazard = L[layers::kHazard];
  ClassMatrix& classes = grid_.classes;
  CellNoise& noise = s.noise;
  const Eigen::MatrixXf& sigma = noise.sigma_m;
  std::vector<std::uint8_t>& spread = s.scratch.mask;  // from the cell noise to step 3 only
  StageTimes& t = grid_.times;
  // Against gravity: the slopes from the normals turned into the gravity-level frame (no valid tilt: the robot's).
  grid_.against_gravity = tilt && std::isfinite(tilt->angle_rad) && tilt->level_from_base.matrix().allFinite();
  const Eigen::Matrix3f level_from_base = grid_.against_gravity
                                              ? Eigen::Matrix3f(tilt->level_from_base.linear().cast<float>())
                                              : Eigen::Matrix3f::Identity();
  const Eigen::Matrix3f* level = grid_.against_gravity ? &level_from_base : nullptr;
  StageClock clock;

  // 2. Hole fill.
  classification::fillIsolatedHoles(elevation, p.thesis.fill_max_iterations, filled, s.scratch.a);
  t.fill_ms = clock.lap();
  // 3. Short-range gradient against the bump and obstacle thresholds, the bump's following each cell's noise;
  // tiny bump blobs are noise.
  classification::shortRangeGradient(filled, gradient);
  predictCellNoise(g, p, view, s.height_map.sums(), filled, noise, spread);
  classifyShortRange(g, p.grid, p.thesis, p.ramps, p.regions, filled, gradient, noise.bump_threshold_m, spread, classes,
                     hazard);
  suppressSmallBumps(g, p.grid, p.thesis, classes, s.scratch);
  dismissOneCellNoise(g, p.grid, p.ramps, filled, noise.bump_threshold_m, noise.gradient_sigma_m, spread, hazard,
                      classes, s.scratch);
  t.gradient_ms = clock.lap();
  // 4. Floor-only mean; again without the cells it shows too high to be floor.
  // Against gravity, a second mean for the slopes: of the heights above a gravity-level plane through the
  // origin (level floor: constant), the plane then put back (classification::levelSlopes says why). The plane in
  // base_footprint: up . p = const, up = the level frame's z in base (R's third row).
  const Eigen::Vector3f up = level_from_base.row(2).transpose();
  const float per_x = up.x() / up.z(), per_y = up.y() / up.z();
  const float top_x = static_cast<float>(p.grid.cellCenter(0, 0).x());
  const float left_y = static_cast<float>(p.grid.cellCenter(0, 0).y());
  const float res = static_cast<float>(p.grid.resolution_m);
  auto plane_below = [&](int r, int c) { return per_x * (top_x - r * res) + per_y * (left_y - c * res); };
  if (level)
    for (int c = 0; c < g.cols; ++c)
      for (int r = 0; r < g.rows; ++r)
        s.level_heights_m(r, c) = filled(r, c) + plane_below(r, c);
  auto floor_means = [&]
  {
    classification::floorOnlyMean(filled, classes, s.half_window_cells, p.thesis.smoothing_cuts_at_bumps, smooth,
                                  s.scratch.smoothing);
    if (level)
    {
      classification::floorOnlyMean(s.level_heights_m, classes, s.half_window_cells, p.thesis.smoothing_cuts_at_bumps,
                                    s.level_smooth_m, s.scratch.smoothing);
      for (int c = 0; c < g.cols; ++c)
        for (int r = 0; r < g.rows; ++r)
          s.level_smooth_m(r, c) -= plane_below(r, c);
    }
  };
  floor_means();
  if (keepRaisedCellsOutOfMean(g, p, filled, smooth, sigma, classes, hazard) > 0)
    floor_means();
  t.smooth_ms = clock.lap();
  // 5. Long-range slope (against gravity: in the gravity-level frame): ramps. Cells of a surface too steep to drive
  // that only their noise kept from being bumps are obstacles, which the floor-only mean leaves out: again without
  // them.
  auto slopes = [&]
  {
    if (level)
      classification::levelSlopes(smooth, s.level_smooth_m, p.grid.resolution_m, level_from_base, slope,
                                  s.cross_slope_rad, s.uphill_rad, s.chosen_smooth_m);
    else
      classification::longRangeSlope(smooth, p.grid.resolution_m, slope, nullptr);
  };
  slopes();
  if (keepSteepCellsOutOfMean(g, p.grid, p.thesis, p.ramps, gradient, slope, classes, hazard, s.scratch) > 0)
  {
    floor_means();
    slopes();
  }
  classifyRamps(g, p.grid, p.ramps, slope, classes, s.scratch);
  if (level)  // the chosen mean above the level plane, beside the heights there: for the block steps below
    for (int c = 0; c < g.cols; ++c)
      for (int r = 0; r < g.rows; ++r)
        s.level_smooth_m(r, c) = s.chosen_smooth_m(r, c) + plane_below(r, c);
  t.classify_ms = clock.lap();

  // Beyond the thesis. Ramps too steep are obstacles.
  markSteepRamps(g, p.grid, p.thesis, p.ramps, slope, classes, hazard, s.scratch);
  t.steep_ramps_ms = clock.lap();
  // Floor and ramps sloping across the heading more than a chair can stand.
  markCrossSlopes(g, p.grid, p.thesis, p.ramps, smooth, slope, level ? &s.cross_slope_rad : nullptr, classes, hazard,
                  s.scratch);
  t.cross_slopes_ms = clock.lap();
  // Bumps and holes the gradient cannot see: residuals from the floor-only mean, steps between blocks.
  const Eigen::MatrixXf& floor_mean = level ? s.chosen_smooth_m : smooth;
  markResiduals(g, p, filled, floor_mean, slope, sigma, classes, hazard);
  // ... and at the pixels' own resolution: thin cords a cell's mean spreads below every threshold.
  StageClock pixel_clock;  // a part of the bump tests' lap
  if (pixels && view)
  {
    countRaisedPixels(g, p, *pixels, elevation, floor_mean, slope, points, classes, s.pixel_bumps);
    markRaisedPixelCells(g, p.bumps, s.pixel_bumps, classes);
  }
  t.pixel_bumps_ms = pixel_clock.lap();
  // Its blocks on either side of a floor cell may differ by level floor's slope only: against gravity floor is level
  // in the level frame, not in the grid (a robot on a ramp), so there the heights above the level plane.
  markBlockSteps(g, p, level ? s.level_heights_m : filled, level ? s.level_smooth_m : smooth, noise, classes,
                 s.scratch);
  suppressSmallBumps(g, p.grid, p.thesis, classes, s.scratch);  // the residual test's single cells are the same noise
  t.bump_tests_ms = clock.lap();
  // Floor that ends where the rays should have seen it: drop edges.
  if (view)
    markDropEdges(g, p, *view, filled, points, sigma, s.height_map.highestM(), pixels, classes, hazard, s.scratch);
  t.drop_edges_ms = clock.lap();
  // The shadows of low objects' far edges.
  markOcclusionShadows(g, p.grid, p.regions, view, filled, points, sigma, s.shadow_flags, s.scratch);
  t.shadows_ms = clock.lap();
  // The reachable floor; regions cut off from it judged by their height; rims join their regions.
  judgeRegions(g, p, view, filled, sigma, s.shadow_flags, classes, hazard, s.regions, s.scratch);
  joinRimsToRaisedRegions(g, p.regions, filled, classes, hazard, s.scratch);
  enclosedBumpsToObstacles(g, classes, hazard, s.scratch);
  // An obstacle's own pixels in the cells beside it that its mean hides (counted with the raised pixels).
  if (pixels && view)
    markObstaclePixelCells(g, s.pixel_bumps, classes, hazard);
  t.regions_ms = clock.lap();
  // Margins: around bumps, and obstacles going on beyond the view's border.
  dilateBumps(g, p.grid, p.bumps, classes, s.scratch);
  if (view)
    guardViewBorder(g, p.grid, p.drops, *view, classes, hazard, s.scratch);
  t.margins_ms = clock.lap();
  // Confidence: cells too noisy to judge are unknown.
  markUnjudgeable(g, p.thesis, p.noise, filled, gradient, sigma, noise.gradient_sigma_m, classes, hazard,
                  L[layers::kUnknownReason], L[layers::kHeightSigma]);
  t.confidence_ms = clock.lap();
  // Outputs.
  writeClassLayers(g, classes, slope, smooth, level ? &s.uphill_rad : nullptr, L[layers::kRampSlope],
                   L[layers::kRampDirection], L[layers::kClass]);
  countClasses(classes, grid_.class_counts);
  t.outputs_ms = clock.lap();
  t.hazards_ms = t.steep_ramps_ms + t.cross_slopes_ms + t.bump_tests_ms + t.drop_edges_ms + t.shadows_ms +
                 t.regions_ms + t.margins_ms + t.confidence_ms + t.outputs_ms;
}

}  // namespace floor_features
