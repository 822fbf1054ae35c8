// Shared by the message conversion targets: the camera pose the classifier gets (a calibrated camera 1 m
// above the floor, pitched 40 deg down, as in the scene library), and the safety property every frame
// must keep: with no valid point in the input, no cell may be anything but unknown.
#pragma once

#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace floor_features
{
namespace fuzz
{
inline Eigen::Isometry3d fuzzBaseFromCamera()
{
  const double pitch_rad = 40.0 * M_PI / 180.0;
  Plane floor;
  floor.normal = Eigen::Vector3d(0.0, -std::cos(pitch_rad), -std::sin(pitch_rad));  // toward the camera
  floor.d = 1.0;                                                                    // camera height [m]
  return baseFromCamera(floor);
}

// 5 cm cells instead of 2: the same stages on a sixth of the cells, so the fuzzer runs six times as many inputs.
inline ClassifierParams fuzzParams()
{
  ClassifierParams params;
  params.grid.resolution_m = 0.05;
  return params;
}

/// Mostly plausible sizes (so the classifier is reached), sometimes anything (so the checks are tried).
inline std::uint32_t consumeSize(FuzzedDataProvider& in, std::uint32_t plausible_max)
{
  return in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint32_t>(0, plausible_max)
                          : in.ConsumeIntegral<std::uint32_t>();
}

/// The message's data: the fuzzer's bytes, repeated up to the length its header claims when that is at most 1 MiB
/// and at least `min_bytes` came (the header's claim is then often met, so the values get fuzzed too).
inline std::vector<std::uint8_t> claimedData(const std::vector<std::uint8_t>& bytes, std::size_t claimed,
                                             std::size_t min_bytes)
{
  std::vector<std::uint8_t> data = bytes;
  if (claimed <= (1u << 20) && bytes.size() >= min_bytes && bytes.size() < claimed)
  {
    data.resize(claimed);
    for (std::size_t i = bytes.size(); i < claimed; ++i)
      data[i] = bytes[i % bytes.size()];
  }
  return data;
}

inline void checkGrid(const ClassifiedGrid& grid, bool any_valid_point)
{
  int counted = 0;
  for (int c = 0; c < kNumFloorClasses; ++c)
    counted += grid.class_counts[c];
  if (counted != grid.classes.size())
    __builtin_trap();
  for (Eigen::Index i = 0; i < grid.classes.size(); ++i)
  {
    if (grid.classes(i) >= kNumFloorClasses)
      __builtin_trap();
    // Nothing drivable (or any class at all) without evidence.
    if (!any_valid_point && grid.classes(i) != static_cast<std::uint8_t>(FloorClass::kUnknown))
      __builtin_trap();
  }
}

}  // namespace fuzz
}  // namespace floor_features
