// libFuzzer target: readDepthImage (16-bit PNG and TIFF, chosen by content) on arbitrary bytes.
#include "floor_features/io/frame_files.h"
#include "fuzz_file.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace floor_features;
  const std::string path = fuzz::writeFuzzFile(data, size, ".img");
  DepthImage16 depth;
  std::string error;
  if (readDepthImage(path, depth, &error))
  {
    if (depth.width <= 0 || depth.height <= 0 ||
        depth.data.size() != static_cast<std::size_t>(depth.width) * static_cast<std::size_t>(depth.height))
      __builtin_trap();
    // Touch every pixel through the view the pipeline uses, so a short buffer shows up under ASan.
    const DepthImageView view = depth.view();
    volatile float sum = 0.0f;
    for (int row = 0; row < view.height; ++row)
      for (int col = 0; col < view.width; ++col)
        sum = sum + view.depthMetres(row, col);
  }
  else if (error.empty())
  {
    __builtin_trap();
  }
  return 0;
}
