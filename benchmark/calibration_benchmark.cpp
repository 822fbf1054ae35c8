// One VGA frame through the whole calibration (target <= 30 ms on one core), on the real Kinect frames.
#include "floor_features/calibration/calibration.h"
#include "floor_features/io/frame_files.h"

#include <benchmark/benchmark.h>

#include <string>

namespace
{
const std::string kReal = std::string(FLOOR_FEATURES_TEST_DATA_DIR) + "/real/";

void calibrateFile(benchmark::State& state, const std::string& name)
{
  floor_features::OrganizedCloud cloud;
  std::string error;
  if (!floor_features::readPcdCloud(kReal + name, cloud, &error))
  {
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto _ : state)
  {
    const floor_features::CalibrationResult result = floor_features::calibrate(cloud);
    benchmark::DoNotOptimize(result.plane.d);
    if (!result.ok)
    {
      state.SkipWithError(result.reason.c_str());
      return;
    }
  }
  state.SetLabel(std::to_string(cloud.width) + "x" + std::to_string(cloud.height));
}

void BM_CalibrateGrabberVga(benchmark::State& state)
{
  calibrateFile(state, "pcl_grabber_frame_20121214T142255.814212.pcd");
}
BENCHMARK(BM_CalibrateGrabberVga)->Unit(benchmark::kMillisecond);

void BM_CalibrateMilkCartonVga(benchmark::State& state)
{
  calibrateFile(state, "pcl_milk_cartoon_all_small_clorox.pcd");
}
BENCHMARK(BM_CalibrateMilkCartonVga)->Unit(benchmark::kMillisecond);

}  // namespace
