// libFuzzer target: readPcdCloud on arbitrary bytes (ascii, binary and binary_compressed bodies).
// A refusal is fine; a crash, a sanitizer report or a cloud that contradicts itself is a finding.
#include "floor_features/io/frame_files.h"
#include "fuzz_file.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace floor_features;
  const std::string path = fuzz::writeFuzzFile(data, size, ".pcd");
  OrganizedCloud cloud;
  std::string error;
  if (readPcdCloud(path, cloud, &error))
  {
    // What the classifier relies on: the size matches; every point is finite (and not the camera's centre,
    // (0,0,0), which some recorders write for no return) or all-NaN, never part NaN or infinite.
    if (cloud.width < 0 || cloud.height < 0 ||
        cloud.points.size() != static_cast<std::size_t>(cloud.width) * static_cast<std::size_t>(cloud.height))
      __builtin_trap();
    for (const Eigen::Vector3f& p : cloud.points)
    {
      const bool measured = p.allFinite() && !(p.x() == 0.0f && p.y() == 0.0f && p.z() == 0.0f);
      const bool no_return = std::isnan(p.x()) && std::isnan(p.y()) && std::isnan(p.z());
      if (!measured && !no_return)
        __builtin_trap();
    }
  }
  else if (error.empty())
  {
    __builtin_trap();  // a refusal must say why
  }
  return 0;
}
