// One VGA frame to classes (the target: <= 5 ms at 2 cm cells, <= 10 ms at 1 cm, one core), with the time of
// every stage as counters. Run with --benchmark_repetitions=N to get medians of the frame and of each stage.
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/sim/simulator.h"

#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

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

/// The real RealSense D415 frame (1280 x 720, test/data/real/MANIFEST.md: gmrpd sample 2) with its reference
/// calibration and the realsense_d4xx profile: the README's 1280 x 720 figure.
void BM_ClassifyDepthD415(benchmark::State& state, double resolution_m)
{
  DepthImage16 depth;
  std::string error;
  if (!readDepthImage(std::string(FLOOR_FEATURES_TEST_DATA_DIR) + "/real/gmrpd_sample2_depth_u16.png", depth, &error))
  {
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto& d : depth.data)
    d = d == 65535 ? 0 : d;  // MANIFEST: 0 and 65535 = no return
  CameraIntrinsics k;
  k.fx = k.fy = 920.0;  // nominal (MANIFEST.md)
  k.cx = 640.0;
  k.cy = 360.0;
  k.width = depth.width;
  k.height = depth.height;
  const Eigen::Isometry3d base_from_camera = baseFromCamera(Plane::fromCoefficients(0.0030, -0.9947, -0.1024, 0.517));
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  params.noise.sensor_profile = kSensorRealSenseD4xx;
  FloorClassifier classifier(params);
  double pixel_ms = 0.0;
  int n = 0;
  for (auto _ : state)
  {
    const ClassifiedGrid& grid = classifier.classify(depth.view(), k, base_from_camera);
    benchmark::DoNotOptimize(grid.classes.data());
    pixel_ms += grid.times.pixel_bumps_ms;
    ++n;
  }
  if (n > 0)
    state.counters["6b_pixel_bumps_ms"] = pixel_ms / n;
}
BENCHMARK_CAPTURE(BM_ClassifyDepthD415, 2cm, 0.02)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClassifyDepthD415, 1cm, 0.01)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace floor_features
