#include "support/real_frames.h"

#include "floor_features/io/frame_files.h"

#include <gtest/gtest.h>

namespace floor_features
{
namespace test
{
OrganizedCloud depthFileCloud(const std::string& path, double fx_px, double fy_px, double cx_px, double cy_px)
{
  DepthImage16 depth;
  std::string error;
  OrganizedCloud cloud;
  const bool read = readDepthImage(path, depth, &error);
  EXPECT_TRUE(read) << error;
  if (!read)
    return cloud;
  CameraIntrinsics k;
  k.fx = fx_px;
  k.fy = fy_px;
  k.cx = cx_px;
  k.cy = cy_px;
  k.width = depth.width;
  k.height = depth.height;
  depthToCloud(depth.view(), k, cloud);
  return cloud;
}

}  // namespace test
}  // namespace floor_features
