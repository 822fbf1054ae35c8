// One VGA frame to classes (the target: <= 5 ms at 2 cm cells, <= 10 ms at 1 cm, one core), with the time of
// every stage as counters. Run with --benchmark_repetitions=N to get medians of the frame and of each stage.
#include "floor_features/classifier/classifier.h"
#include "floor_features/classifier/stages/height_map.h"
#include "floor_features/common/plane.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/sim/simulator.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
SimulatedFrame renderLibraryFrame(const std::string& name)
{
  Scene scene;
  std::string error;
  if (!loadSceneFile(std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/" + name + ".yaml", scene, &error))
    throw std::runtime_error(error);
  SimulatedFrame frame;
  renderFrame(scene, frame);
  return frame;
}

/// A 16-bit depth frame of a library scene (full Kinect model) through FloorClassifier::classify(depth).
void BM_ClassifyDepthVga(benchmark::State& state, const std::string& scene_name, double resolution_m, bool cloud)
{
  const SimulatedFrame frame = renderLibraryFrame(scene_name);
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  FloorClassifier classifier(params);
  // The thesis's steps and the stages beyond it (doc/architecture.md), averaged over the iterations.
  struct Counter
  {
    const char* name;
    double StageTimes::*field;
  };
  static const Counter kCounters[] = { { "1_height_map_ms", &StageTimes::height_map_ms },
                                       { "1a_speckle_ms", &StageTimes::speckle_ms },
                                       { "2_fill_ms", &StageTimes::fill_ms },
                                       { "3_gradient_ms", &StageTimes::gradient_ms },
                                       { "4_smooth_ms", &StageTimes::smooth_ms },
                                       { "5_classify_ms", &StageTimes::classify_ms },
                                       { "6_hazards_ms", &StageTimes::hazards_ms },
                                       { "6a_steep_ramps_ms", &StageTimes::steep_ramps_ms },
                                       { "6a_cross_slopes_ms", &StageTimes::cross_slopes_ms },
                                       { "6b_bump_tests_ms", &StageTimes::bump_tests_ms },
                                       { "6b_pixel_bumps_ms", &StageTimes::pixel_bumps_ms },
                                       { "6c_drop_edges_ms", &StageTimes::drop_edges_ms },
                                       { "6d_shadows_ms", &StageTimes::shadows_ms },
                                       { "6e_regions_ms", &StageTimes::regions_ms },
                                       { "6f_margins_ms", &StageTimes::margins_ms },
                                       { "6g_confidence_ms", &StageTimes::confidence_ms },
                                       { "6h_outputs_ms", &StageTimes::outputs_ms },
                                       { "total_ms", &StageTimes::total_ms } };
  StageTimes sum;
  int n = 0;
  for (auto _ : state)
  {
    const ClassifiedGrid& grid =
        cloud ? classifier.classify(frame.cloud, frame.base_from_camera)
              : classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
    benchmark::DoNotOptimize(grid.classes.data());
    for (const Counter& counter : kCounters)
      sum.*counter.field += grid.times.*counter.field;
    ++n;
  }
  if (n == 0)
    return;
  for (const Counter& counter : kCounters)
    state.counters[counter.name] = sum.*counter.field / n;
  state.counters["cells"] = params.grid.rows() * params.grid.cols();
}
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, fig55_2cm, std::string("fig55_four_objects"), 0.02, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, fig55_1cm, std::string("fig55_four_objects"), 0.01, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, fig56_stairs_2cm, std::string("fig56_stairs_top"), 0.02, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, fig56_stairs_1cm, std::string("fig56_stairs_top"), 0.01, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, fig59_ramp_2cm, std::string("fig59_ramp_up"), 0.02, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, fig59_ramp_1cm, std::string("fig59_ramp_up"), 0.01, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, fig55_cloud_2cm, std::string("fig55_four_objects"), 0.02, true)
    ->Unit(benchmark::kMillisecond);
// A glossy floor's speckle (3 % of the far floor's returns): found and left out of the height map.
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, glossy_kinect_2cm, std::string("glossy/corridor_kinect"), 0.02, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthVga, glossy_kinect_cloud_2cm, std::string("glossy/corridor_kinect"), 0.02, true)
    ->Unit(benchmark::kMillisecond);

/// The real RealSense D415 frame (1280 x 720, test/data/real/MANIFEST.md: gmrpd sample 2) with its reference
/// calibration.
struct D415Frame
{
  DepthImage16 depth;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
  std::string error;  ///< not empty: the file did not load
};
D415Frame loadD415Frame()
{
  D415Frame frame;
  if (!readDepthImage(std::string(FLOOR_FEATURES_TEST_DATA_DIR) + "/real/gmrpd_sample2_depth_u16.png", frame.depth,
                      &frame.error))
    return frame;
  for (auto& d : frame.depth.data)
    d = d == 65535 ? 0 : d;  // MANIFEST: 0 and 65535 = no return
  CameraIntrinsics& k = frame.intrinsics;
  k.fx = k.fy = 920.0;  // nominal (MANIFEST.md)
  k.cx = 640.0;
  k.cy = 360.0;
  k.width = frame.depth.width;
  k.height = frame.depth.height;
  frame.base_from_camera = baseFromCamera(Plane::fromCoefficients(0.0030, -0.9947, -0.1024, 0.517));
  return frame;
}

/// The D415 frame with the realsense_d4xx profile: the README's 1280 x 720 figure.
void BM_ClassifyDepthD415(benchmark::State& state, double resolution_m)
{
  const D415Frame frame = loadD415Frame();
  if (!frame.error.empty())
  {
    state.SkipWithError(frame.error.c_str());
    return;
  }
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  params.noise.sensor_profile = kSensorRealSenseD4xx;
  FloorClassifier classifier(params);
  double pixel_ms = 0.0, speckle_ms = 0.0, height_map_ms = 0.0;
  int n = 0;
  for (auto _ : state)
  {
    const ClassifiedGrid& grid = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
    benchmark::DoNotOptimize(grid.classes.data());
    pixel_ms += grid.times.pixel_bumps_ms;
    speckle_ms += grid.times.speckle_ms;
    height_map_ms += grid.times.height_map_ms;
    ++n;
  }
  if (n > 0)
  {
    state.counters["6b_pixel_bumps_ms"] = pixel_ms / n;
    state.counters["1_height_map_ms"] = height_map_ms / n;
    state.counters["1a_speckle_ms"] = speckle_ms / n;
  }
}
BENCHMARK_CAPTURE(BM_ClassifyDepthD415, 2cm, 0.02)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthD415, 1cm, 0.01)->Unit(benchmark::kMillisecond);

/// The bare pass, what a height map cannot do without: every pixel with a return into base_footprint with the
/// calibration and its height averaged into its cell (no range or height limits, no per-pixel record, no point
/// sums beyond the mean). The classifier's cost is read against it: classify / bare from one run.
class BarePass
{
public:
  BarePass(const GridGeometry& grid, const CameraIntrinsics& k, const Eigen::Isometry3d& base_from_camera)
    : rows_(grid.rows()),
      cols_(grid.cols()),
      top_x_(static_cast<float>(grid.center_m.x() + 0.5 * grid.length_x_m)),
      left_y_(static_cast<float>(grid.center_m.y() + 0.5 * grid.length_y_m)),
      inv_resolution_(static_cast<float>(1.0 / grid.resolution_m)),
      translation_(base_from_camera.translation().cast<float>()),
      sums_(static_cast<std::size_t>(rows_) * cols_),
      counts_(sums_.size()),
      mean_(sums_.size())
  {
    // A pixel's point: z (ray_u + ray_v) + t, the rotated ray split into its column and row parts.
    const Eigen::Matrix3f rotation = base_from_camera.linear().cast<float>();
    for (int u = 0; u < k.width; ++u)
      column_rays_.push_back(rotation.col(0) * static_cast<float>((u - k.cx) / k.fx));
    for (int v = 0; v < k.height; ++v)
      row_rays_.push_back(rotation.col(1) * static_cast<float>((v - k.cy) / k.fy) + rotation.col(2));
  }

  /// The mean height of every cell [m] (NaN: no points), column-major like the layers.
  const std::vector<float>& run(const DepthImageView& depth)
  {
    std::fill(sums_.begin(), sums_.end(), 0.0f);
    std::fill(counts_.begin(), counts_.end(), 0);
    // The members in locals: an int store into the counts could alias them, which would reload them every pixel
    // (what the compiler cannot rule out when run() is not inlined).
    const int rows = rows_, cols = cols_;
    const float top_x = top_x_, left_y = left_y_, inv_resolution = inv_resolution_;
    const Eigen::Vector3f translation = translation_;
    const Eigen::Vector3f* column_rays = column_rays_.data();
    float* sums = sums_.data();
    int* counts = counts_.data();
    const auto scale = static_cast<float>(depth.depth_scale_m);
    for (int v = 0; v < depth.height; ++v)
    {
      const auto* row =
          reinterpret_cast<const std::uint16_t*>(depth.data + static_cast<std::size_t>(v) * depth.step_bytes);
      const Eigen::Vector3f ray_v = row_rays_[static_cast<std::size_t>(v)];
      const int width = depth.width;
      for (int u = 0; u < width; ++u)
      {
        if (row[u] == 0)
          continue;
        const Eigen::Vector3f p = (static_cast<float>(row[u]) * scale) * (column_rays[u] + ray_v) + translation;
        const float fr = (top_x - p.x()) * inv_resolution;
        const float fc = (left_y - p.y()) * inv_resolution;
        if (!(fr >= 0.0f) || !(fc >= 0.0f))
          continue;
        const int r = static_cast<int>(fr), c = static_cast<int>(fc);
        if (r >= rows || c >= cols)
          continue;
        const std::size_t i = static_cast<std::size_t>(r) + static_cast<std::size_t>(c) * rows;
        sums[i] += p.z();
        ++counts[i];
      }
    }
    for (std::size_t i = 0; i < mean_.size(); ++i)
      mean_[i] = counts_[i] > 0 ? sums_[i] / static_cast<float>(counts_[i]) : std::numeric_limits<float>::quiet_NaN();
    return mean_;
  }

private:
  int rows_, cols_;
  float top_x_, left_y_, inv_resolution_;
  Eigen::Vector3f translation_;
  std::vector<Eigen::Vector3f> column_rays_, row_rays_;
  std::vector<float> sums_;
  std::vector<int> counts_;
  std::vector<float> mean_;
};

void runBarePass(benchmark::State& state, const DepthImageView& depth, const CameraIntrinsics& k,
                 const Eigen::Isometry3d& base_from_camera, double resolution_m)
{
  GridGeometry grid;
  grid.resolution_m = resolution_m;
  BarePass bare(grid, k, base_from_camera);
  for (auto _ : state)
    benchmark::DoNotOptimize(bare.run(depth).data());
  state.counters["cells"] = grid.rows() * grid.cols();
}

/// The bare pass on the VGA frame of BM_ClassifyDepthVga (a library scene).
void BM_BarePassVga(benchmark::State& state, const std::string& scene_name, double resolution_m)
{
  const SimulatedFrame frame = renderLibraryFrame(scene_name);
  runBarePass(state, frame.depth.view(), frame.intrinsics, frame.base_from_camera, resolution_m);
}
BENCHMARK_CAPTURE(BM_BarePassVga, fig55_2cm, std::string("fig55_four_objects"), 0.02)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BarePassVga, fig55_1cm, std::string("fig55_four_objects"), 0.01)->Unit(benchmark::kMillisecond);

/// The classifier's height map stage alone on the same VGA frame: what it costs beyond the bare pass.
void BM_HeightMapVga(benchmark::State& state, const std::string& scene_name, double resolution_m)
{
  const SimulatedFrame frame = renderLibraryFrame(scene_name);
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  const classifier::GridShape shape { params.grid.rows(), params.grid.cols() };
  classifier::HeightMap height_map;
  height_map.allocate(shape);
  Eigen::MatrixXf elevation(shape.rows, shape.cols), point_count(shape.rows, shape.cols);
  ViewModel view;
  for (auto _ : state)
  {
    height_map.fromDepth(params.grid, params.height_map, frame.depth.view(), frame.intrinsics, frame.base_from_camera,
                         elevation, point_count, view);
    benchmark::DoNotOptimize(elevation.data());
  }
}
BENCHMARK_CAPTURE(BM_HeightMapVga, fig55_2cm, std::string("fig55_four_objects"), 0.02)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeightMapVga, fig55_1cm, std::string("fig55_four_objects"), 0.01)->Unit(benchmark::kMillisecond);

/// This thread's CPU time [ms]: what a shared machine's other work does not add to.
double threadCpuMs()
{
  timespec now {};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

/// The classifier against the bare pass, interleaved: each iteration one frame through each, on the same frame, so
/// both see the same machine. Counters: their CPU times and classify_over_bare, the median of the iterations'
/// ratios (the target: at most 2).
void BM_ClassifyOverBare(benchmark::State& state, const std::string& scene_name, double resolution_m)
{
  const SimulatedFrame frame = renderLibraryFrame(scene_name);
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  FloorClassifier classifier(params);
  BarePass bare(params.grid, frame.intrinsics, frame.base_from_camera);
  std::vector<double> classify_ms, bare_ms, ratios;
  for (auto _ : state)
  {
    const double t0 = threadCpuMs();
    benchmark::DoNotOptimize(
        classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera).classes.data());
    const double t1 = threadCpuMs();
    benchmark::DoNotOptimize(bare.run(frame.depth.view()).data());
    const double t2 = threadCpuMs();
    classify_ms.push_back(t1 - t0);
    bare_ms.push_back(t2 - t1);
    if (t2 > t1)
      ratios.push_back((t1 - t0) / (t2 - t1));
  }
  auto median = [](std::vector<double> values)
  {
    if (values.empty())
      return 0.0;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  state.counters["classify_ms"] = median(classify_ms);
  state.counters["bare_ms"] = median(bare_ms);
  state.counters["classify_over_bare"] = median(ratios);
}
BENCHMARK_CAPTURE(BM_ClassifyOverBare, fig55_2cm, std::string("fig55_four_objects"), 0.02)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyOverBare, fig55_1cm, std::string("fig55_four_objects"), 0.01)
    ->Unit(benchmark::kMillisecond);

/// The bare pass on the D415 frame of BM_ClassifyDepthD415.
void BM_BarePassD415(benchmark::State& state, double resolution_m)
{
  const D415Frame frame = loadD415Frame();
  if (!frame.error.empty())
  {
    state.SkipWithError(frame.error.c_str());
    return;
  }
  runBarePass(state, frame.depth.view(), frame.intrinsics, frame.base_from_camera, resolution_m);
}
/// The height map stage alone on the D415 frame.
void BM_HeightMapD415(benchmark::State& state, double resolution_m)
{
  const D415Frame frame = loadD415Frame();
  if (!frame.error.empty())
  {
    state.SkipWithError(frame.error.c_str());
    return;
  }
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  const classifier::GridShape shape { params.grid.rows(), params.grid.cols() };
  classifier::HeightMap height_map;
  height_map.allocate(shape);
  Eigen::MatrixXf elevation(shape.rows, shape.cols), point_count(shape.rows, shape.cols);
  ViewModel view;
  for (auto _ : state)
  {
    height_map.fromDepth(params.grid, params.height_map, frame.depth.view(), frame.intrinsics, frame.base_from_camera,
                         elevation, point_count, view);
    benchmark::DoNotOptimize(elevation.data());
  }
}
BENCHMARK_CAPTURE(BM_HeightMapD415, 2cm, 0.02)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_BarePassD415, 2cm, 0.02)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BarePassD415, 1cm, 0.01)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace floor_features
