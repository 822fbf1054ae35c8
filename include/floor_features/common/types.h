// Plain data types shared by the ROS-free core. No ROS, no PCL in this header.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace floor_features
{
/// Pinhole intrinsics of the depth camera [px].
struct CameraIntrinsics
{
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]

  /// Empty when usable, else what is wrong.
  std::string validate() const;

  /// Kinect v1 depth at VGA, with the intrinsics of the real frames in test/data/real (525 px, image centre).
  static CameraIntrinsics kinectV1Vga();
};

/// An organized point cloud in the camera optical frame [m] (x right, y down, z forward).
/// Points without a return are NaN. Row-major: points[row * width + col].
struct OrganizedCloud
{
  int width = 0;
  int height = 0;  ///< 1 for an unorganized cloud
  std::vector<Eigen::Vector3f> points;

  bool isOrganized() const
  {
    return width > 1 && height > 1 &&
           points.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  const Eigen::Vector3f& at(int row, int col) const
  {
    return points[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)];
  }
};

/// REP 118 depth encodings.
enum class DepthEncoding
{
  kUnsigned16,  ///< 16UC1, units of depth_scale metres (1 mm by default), 0 = no return
  kFloat32      ///< 32FC1, metres, NaN/Inf/0 = no return
};

/// A non-owning view of a depth image (a sensor_msgs/Image buffer, a file, the simulator).
struct DepthImageView
{
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::size_t step_bytes = 0;  ///< bytes per row
  DepthEncoding encoding = DepthEncoding::kUnsigned16;
  double depth_scale_m = 0.001;  ///< metres per unit, kUnsigned16 only

  /// Empty when the view is consistent, else what is wrong.
  std::string validate() const;

  /// Depth [m] at a pixel, NaN when there is no return.
  float depthMetres(int row, int col) const
  {
    const std::uint8_t* row_ptr = data + static_cast<std::size_t>(row) * step_bytes;
    if (encoding == DepthEncoding::kUnsigned16)
    {
      std::uint16_t raw;
      __builtin_memcpy(&raw, row_ptr + static_cast<std::size_t>(col) * 2u, 2u);
      // 0 is REP 118's "no return"; 65535, the largest value, is the no-return marker RealSense depth files use
      // (65.5 m at mm scale: no depth camera measures that).
      return (raw == 0 || raw == 0xFFFFu) ? std::numeric_limits<float>::quiet_NaN()
                                          : static_cast<float>(raw * depth_scale_m);
    }
    float metres;
    __builtin_memcpy(&metres, row_ptr + static_cast<std::size_t>(col) * 4u, 4u);
    return (std::isfinite(metres) && metres > 0.0f) ? metres : std::numeric_limits<float>::quiet_NaN();
  }
};

/// An owning 16-bit depth image (files, the simulator).
struct DepthImage16
{
  int width = 0;
  int height = 0;
  double depth_scale_m = 0.001;     ///< metres per unit
  std::vector<std::uint16_t> data;  ///< row-major, 0 = no return

  DepthImageView view() const
  {
    DepthImageView v;
    v.data = reinterpret_cast<const std::uint8_t*>(data.data());
    v.width = width;
    v.height = height;
    v.step_bytes = static_cast<std::size_t>(width) * 2u;
    v.encoding = DepthEncoding::kUnsigned16;
    v.depth_scale_m = depth_scale_m;
    return v;
  }
};

/// Back-projects a depth image into an organized cloud in the optical frame.
/// Pixels without a return become NaN points. Reuses `cloud`'s storage.
void depthToCloud(const DepthImageView& depth, const CameraIntrinsics& intrinsics, OrganizedCloud& cloud);

/// Class ids, everywhere a class is a number (README, Outputs).
enum class FloorClass : std::uint8_t
{
  kUnknown = 0,
  kFloor = 1,
  kRamp = 2,
  kBump = 3,
  kObstacle = 4
};
constexpr int kNumFloorClasses = 5;

/// Human-readable class name ("unknown", "floor", "ramp", "bump", "obstacle").
const char* floorClassName(FloorClass c);

/// The thesis's colours (rgb): dark blue unknown, light blue floor, yellow ramp, orange bump, dark red obstacle.
struct Rgb
{
  std::uint8_t r, g, b;
};
Rgb floorClassColour(FloorClass c);

}  // namespace floor_features
