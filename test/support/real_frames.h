// The real frames of test/data/real as clouds, for the tests that read them.
#pragma once

#include "floor_features/common/types.h"

#include <string>

namespace floor_features
{
namespace test
{
/// A 16-bit depth image (mm) back-projected with pinhole intrinsics [px] at the image's own size; a file that
/// cannot be read fails the calling test (EXPECT) and gives an empty cloud.
OrganizedCloud depthFileCloud(const std::string& path, double fx_px, double fy_px, double cx_px, double cy_px);

}  // namespace test
}  // namespace floor_features
