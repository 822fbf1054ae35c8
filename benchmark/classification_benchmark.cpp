// One VGA frame to classes (issue 5: <= 5 ms at 2 cm cells, <= 10 ms at 1 cm, one core), with the time of
// every stage as counters. Run with --benchmark_repetitions=N to get medians of the frame and of each stage.
#include "floor_features/core/classification.h"
#include "floor_features/core/simulator.h"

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
  if (!loadSceneFile(std::string(FLOOR_FEATURES_SOURCE_DIR) + "/test/scenes/" + name + ".yaml", scene, &error))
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
  StageTimes sum;
  int n = 0;
  for (auto _ : state)
  {
    const ClassifiedGrid& grid =
        cloud ? classifier.classify(frame.cloud, frame.base_from_camera)
              : classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
    benchmark::DoNotOptimize(grid.classes.data());
    sum.height_map_ms += grid.times.height_map_ms;
    sum.fill_ms += grid.times.fill_ms;
    sum.gradient_ms += grid.times.gradient_ms;
    sum.smooth_ms += grid.times.smooth_ms;
    sum.classify_ms += grid.times.classify_ms;
    sum.hazards_ms += grid.times.hazards_ms;
    sum.total_ms += grid.times.total_ms;
    ++n;
  }
  if (n == 0)
    return;
  state.counters["1_height_map_ms"] = sum.height_map_ms / n;
  state.counters["2_fill_ms"] = sum.fill_ms / n;
  state.counters["3_gradient_ms"] = sum.gradient_ms / n;
  state.counters["4_smooth_ms"] = sum.smooth_ms / n;
  state.counters["5_classify_ms"] = sum.classify_ms / n;
  state.counters["6_hazards_ms"] = sum.hazards_ms / n;
  state.counters["total_ms"] = sum.total_ms / n;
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

}  // namespace
}  // namespace floor_features
