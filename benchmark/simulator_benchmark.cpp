// Time to render a simulated VGA frame (the demo pre-renders, so < 1 s is enough) and its truth.
#include "floor_features/sim/simulator.h"

#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

namespace floor_features
{
namespace
{
Scene libraryScene(const std::string& name)
{
  Scene scene;
  std::string error;
  if (!loadSceneFile(std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/" + name + ".yaml", scene, &error))
    throw std::runtime_error(error);
  return scene;
}

/// Full Kinect model (noise, quantisation, range, grazing, projector shadow, dropouts); a new noise draw each
/// iteration, as the bag writer does per frame.
void BM_SimulatorRenderVga(benchmark::State& state, const std::string& scene_name, bool ideal)
{
  const Scene scene = libraryScene(scene_name);
  const SensorModel sensor = ideal ? SensorModel::ideal() : scene.sensor;
  SimulatedFrame frame;
  std::uint64_t frame_index = 0;
  for (auto _ : state)
  {
    renderFrame(scene, sensor, frame, frame_index++);
    benchmark::DoNotOptimize(frame.depth.data.data());
  }
  state.counters["pixels"] = static_cast<double>(frame.loss.size());
  state.counters["returns"] = static_cast<double>(frame.validCount());
}
BENCHMARK_CAPTURE(BM_SimulatorRenderVga, fig54_box_cord, std::string("fig54_box_cord"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulatorRenderVga, fig54_box_cord_ideal, std::string("fig54_box_cord"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulatorRenderVga, fig58_hallway_stairs_top, std::string("fig58_hallway_stairs_top"), false)
    ->Unit(benchmark::kMillisecond);

/// Ground truth of the default 3.5 x 3 m grid at 2 cm (175 x 150 cells, 4 x 4 samples each).
void BM_SimulatorGroundTruth(benchmark::State& state)
{
  const Scene scene = libraryScene("fig54_box_cord");
  SimulatedFrame frame;
  renderFrame(scene, frame);
  const GridGeometry grid;
  for (auto _ : state)
  {
    GroundTruthGrid truth = groundTruthGrid(scene, grid, frame);
    benchmark::DoNotOptimize(truth.classes.data());
  }
}
BENCHMARK(BM_SimulatorGroundTruth)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace floor_features
