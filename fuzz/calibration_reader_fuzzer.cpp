// libFuzzer target: loadCalibrationYaml and loadCalibrationFile (YAML or JSON) on arbitrary bytes.
// A calibration that loads must be one the classifier can use: a unit normal and a finite height.
#include "floor_features/io/calibration_file.h"
#include "fuzz_file.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace
{
void check(bool loaded, const floor_features::CalibrationResult& result, const std::string& error)
{
  if (!loaded)
  {
    if (error.empty())
      __builtin_trap();
    return;
  }
  const Eigen::Vector3d& n = result.plane.normal;
  if (!n.allFinite() || std::abs(n.norm() - 1.0) > 1e-3 || !std::isfinite(result.plane.d))
    __builtin_trap();
  if (!result.baseFromCamera().matrix().allFinite())
    __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace floor_features;
  const std::string path = fuzz::writeFuzzFile(data, size, ".yaml");
  CalibrationResult result;
  std::string error;
  check(loadCalibrationYaml(path, result, &error), result, error);
  CalibrationResult from_file;
  error.clear();
  check(loadCalibrationFile(path, from_file, &error), from_file, error);
  return 0;
}
