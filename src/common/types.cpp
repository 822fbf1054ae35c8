#include "floor_features/common/types.h"

#include "floor_features/common/validation.h"

#include <cmath>

namespace floor_features
{
std::string CameraIntrinsics::validate() const
{
  Reasons why;
  if (!(std::isfinite(fx) && fx > 0.0) || !(std::isfinite(fy) && fy > 0.0))
    why.add() << "focal lengths must be finite and positive (fx=" << fx << ", fy=" << fy << " px)";
  if (!std::isfinite(cx) || !std::isfinite(cy))
    why.add() << "principal point must be finite (cx=" << cx << ", cy=" << cy << " px)";
  if (width <= 0 || height <= 0)
    why.add() << "image size must be positive (" << width << "x" << height << ")";
  return why.str();
}

CameraIntrinsics CameraIntrinsics::kinectV1Vga()
{
  CameraIntrinsics k;
  k.fx = 525.0;
  k.fy = 525.0;
  k.cx = 319.5;
  k.cy = 239.5;
  k.width = 640;
  k.height = 480;
  return k;
}

std::string DepthImageView::validate() const
{
  Reasons why;
  const std::size_t bytes_per_pixel = encoding == DepthEncoding::kUnsigned16 ? 2u : 4u;
  if (data == nullptr)
    why.add() << "no data";
  if (width <= 0 || height <= 0)
    why.add() << "image size must be positive (" << width << "x" << height << ")";
  else if (step_bytes < static_cast<std::size_t>(width) * bytes_per_pixel)
    why.add() << "row step " << step_bytes << " B is shorter than " << width << " pixels of " << bytes_per_pixel
              << " B";
  if (encoding == DepthEncoding::kUnsigned16 && !(std::isfinite(depth_scale_m) && depth_scale_m > 0.0))
    why.add() << "depth scale must be positive (" << depth_scale_m << " m/unit)";
  return why.str();
}

void depthToCloud(const DepthImageView& depth, const CameraIntrinsics& intrinsics, OrganizedCloud& cloud)
{
  cloud.width = depth.width;
  cloud.height = depth.height;
  cloud.points.resize(static_cast<std::size_t>(depth.width) * static_cast<std::size_t>(depth.height));
  const float inv_fx = static_cast<float>(1.0 / intrinsics.fx);
  const float inv_fy = static_cast<float>(1.0 / intrinsics.fy);
  const float cx = static_cast<float>(intrinsics.cx);
  const float cy = static_cast<float>(intrinsics.cy);
  for (int row = 0; row < depth.height; ++row)
  {
    const float ray_y = (static_cast<float>(row) - cy) * inv_fy;
    Eigen::Vector3f* out = cloud.points.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(depth.width);
    for (int col = 0; col < depth.width; ++col)
    {
      const float z = depth.depthMetres(row, col);  // NaN propagates into x and y
      out[col] = Eigen::Vector3f((static_cast<float>(col) - cx) * inv_fx * z, ray_y * z, z);
    }
  }
}

const char* floorClassName(FloorClass c)
{
  switch (c)
  {
    case FloorClass::kFloor:
      return "floor";
    case FloorClass::kRamp:
      return "ramp";
    case FloorClass::kBump:
      return "bump";
    case FloorClass::kObstacle:
      return "obstacle";
    case FloorClass::kUnknown:
    default:
      return "unknown";
  }
}

Rgb floorClassColour(FloorClass c)
{
  switch (c)
  {
    case FloorClass::kFloor:
      return { 120, 190, 255 };  // light blue
    case FloorClass::kRamp:
      return { 255, 230, 0 };  // yellow
    case FloorClass::kBump:
      return { 255, 140, 0 };  // orange
    case FloorClass::kObstacle:
      return { 140, 0, 0 };  // dark red
    case FloorClass::kUnknown:
    default:
      return { 0, 0, 110 };  // dark blue
  }
}

}  // namespace floor_features
