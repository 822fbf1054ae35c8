#include "floor_features/ros/conversions.h"

#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace floor_features
{
namespace
{
// No depth camera is wider or taller than this; a header that says otherwise is corrupt, and the sizes must
// fit the core's int indices and a sane allocation (the classifier's cloud is 12 B a pixel) [px].
constexpr std::uint32_t kMaxImageSide = 16384;
// Clouds may be unorganized (one row of any length), so they are bounded by their point count: it keeps the
// sizes within the core's int indices [points].
constexpr std::uint64_t kMaxCloudPoints = std::uint64_t(1) << 28;
}  // namespace

bool depthViewFromImage(const sensor_msgs::Image& msg, DepthImageView& view, std::string* why)
{
  namespace enc = sensor_msgs::image_encodings;
  std::ostringstream error;
  DepthImageView out;
  if (msg.encoding == enc::TYPE_16UC1 || msg.encoding == enc::MONO16)
    out.encoding = DepthEncoding::kUnsigned16;
  else if (msg.encoding == enc::TYPE_32FC1)
    out.encoding = DepthEncoding::kFloat32;
  else
    error << "depth encoding '" << msg.encoding << "' is not 16UC1 (mm) or 32FC1 (m)";
  if (error.tellp() == 0 && msg.is_bigendian)
    error << "big-endian depth images are not supported";
  const std::size_t bytes_per_pixel = out.encoding == DepthEncoding::kUnsigned16 ? 2u : 4u;
  if (error.tellp() == 0)
  {
    if (msg.width == 0 || msg.height == 0)
      error << "empty depth image (" << msg.width << "x" << msg.height << ")";
    else if (msg.width > kMaxImageSide || msg.height > kMaxImageSide)
      error << "depth image of " << msg.width << "x" << msg.height << " px is larger than any depth camera's ("
            << kMaxImageSide << " px a side)";
    else if (msg.step < static_cast<std::size_t>(msg.width) * bytes_per_pixel)
      error << "row step " << msg.step << " B is shorter than " << msg.width << " pixels of " << bytes_per_pixel
            << " B";
    else if (msg.data.size() < static_cast<std::size_t>(msg.step) * msg.height)
      error << "depth data has " << msg.data.size() << " B, " << msg.height << " rows of " << msg.step << " B need "
            << static_cast<std::size_t>(msg.step) * msg.height;
  }
  if (error.tellp() != 0)
  {
    if (why)
      *why = error.str();
    return false;
  }
  out.data = msg.data.data();
  out.width = static_cast<int>(msg.width);
  out.height = static_cast<int>(msg.height);
  out.step_bytes = msg.step;
  view = out;
  return true;
}

bool intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info, CameraIntrinsics& intrinsics, std::string* why)
{
  CameraIntrinsics out;
  out.fx = info.K[0];
  out.fy = info.K[4];
  out.cx = info.K[2];
  out.cy = info.K[5];
  out.width = static_cast<int>(std::min(info.width, kMaxImageSide + 1));
  out.height = static_cast<int>(std::min(info.height, kMaxImageSide + 1));
  std::ostringstream error;
  error << out.validate();
  if (error.tellp() == 0)
  {
    // K = [fx 0 cx; 0 fy cy; 0 0 1]. A finite but implausible K (a principal point off the image, a field of
    // view no depth camera has) would put real points in the wrong cells, which is worse than no points.
    const double fov_x_rad = 2.0 * std::atan(0.5 * out.width / out.fx);
    const double fov_y_rad = 2.0 * std::atan(0.5 * out.height / out.fy);
    const double min_fov_rad = 3.0 * M_PI / 180.0, max_fov_rad = 170.0 * M_PI / 180.0;
    if (info.width > kMaxImageSide || info.height > kMaxImageSide)
      error << "image size " << info.width << "x" << info.height << " is larger than any depth camera's";
    else if (info.K[6] != 0.0 || info.K[7] != 0.0 || info.K[8] != 1.0)
      error << "K's last row is [" << info.K[6] << " " << info.K[7] << " " << info.K[8] << "], not [0 0 1]";
    else if (out.cx < 0.0 || out.cx > out.width || out.cy < 0.0 || out.cy > out.height)
      error << "principal point (" << out.cx << ", " << out.cy << ") px is outside the " << out.width << "x"
            << out.height << " image";
    else if (fov_x_rad < min_fov_rad || fov_x_rad > max_fov_rad || fov_y_rad < min_fov_rad || fov_y_rad > max_fov_rad)
      error << "focal lengths fx=" << out.fx << ", fy=" << out.fy << " px give a field of view of "
            << fov_x_rad * 180.0 / M_PI << " x " << fov_y_rad * 180.0 / M_PI << " deg, outside 3..170 deg";
  }
  if (error.tellp() != 0)
  {
    if (why)
      *why = "camera_info: " + error.str();
    return false;
  }
  intrinsics = out;
  return true;
}

bool cloudFromPointCloud2(const sensor_msgs::PointCloud2& msg, OrganizedCloud& cloud, std::string* why)
{
  // Offsets as the message has them (uint32): an offset that does not fit a point is refused below, never
  // wrapped into a negative int.
  std::int64_t offsets[3] = { -1, -1, -1 };
  const char* names[3] = { "x", "y", "z" };
  for (const auto& field : msg.fields)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      if (field.name == names[axis] && field.datatype == sensor_msgs::PointField::FLOAT32 && field.count >= 1)
        offsets[axis] = static_cast<std::int64_t>(field.offset);
    }
  }
  std::ostringstream error;
  if (offsets[0] < 0 || offsets[1] < 0 || offsets[2] < 0)
    error << "the cloud has no float32 x, y and z fields";
  else if (msg.is_bigendian)
    error << "big-endian clouds are not supported";
  else if (msg.width == 0 || msg.height == 0)
    error << "empty cloud (" << msg.width << "x" << msg.height << ")";
  else if (static_cast<std::uint64_t>(msg.width) * msg.height > kMaxCloudPoints)
    error << "cloud of " << msg.width << "x" << msg.height << " points is larger than any depth camera's ("
          << kMaxCloudPoints << " points)";
  else if (static_cast<std::size_t>(msg.row_step) < static_cast<std::size_t>(msg.width) * msg.point_step ||
           msg.point_step < 12u || std::max(offsets[0], std::max(offsets[1], offsets[2])) + 4 > msg.point_step)
    error << "point step " << msg.point_step << " B / row step " << msg.row_step << " B do not fit " << msg.width
          << " points with x, y, z";
  else if (msg.data.size() < static_cast<std::size_t>(msg.row_step) * msg.height)
    error << "cloud data has " << msg.data.size() << " B, " << msg.height << " rows of " << msg.row_step << " B need "
          << static_cast<std::size_t>(msg.row_step) * msg.height;
  if (error.tellp() != 0)
  {
    if (why)
      *why = error.str();
    return false;
  }
  cloud.width = static_cast<int>(msg.width);
  cloud.height = static_cast<int>(msg.height);
  cloud.points.resize(static_cast<std::size_t>(msg.width) * msg.height);
  for (std::size_t row = 0; row < msg.height; ++row)
  {
    const std::uint8_t* row_ptr = msg.data.data() + row * msg.row_step;
    for (std::size_t col = 0; col < msg.width; ++col)
    {
      const std::uint8_t* point = row_ptr + col * msg.point_step;
      float xyz[3];
      for (int axis = 0; axis < 3; ++axis)
        std::memcpy(&xyz[axis], point + offsets[axis], 4);
      Eigen::Vector3f p(xyz[0], xyz[1], xyz[2]);
      if (!p.allFinite())
        p.setConstant(std::numeric_limits<float>::quiet_NaN());
      cloud.points[row * msg.width + col] = p;
    }
  }
  return true;
}

sensor_msgs::ImagePtr depthImageFromBuffer(const std::uint16_t* data, int width, int height, std::size_t stride_bytes,
                                           const ros::Time& stamp, const std::string& frame_id)
{
  sensor_msgs::ImagePtr image(new sensor_msgs::Image);
  image->header.stamp = stamp;
  image->header.frame_id = frame_id;
  image->width = static_cast<std::uint32_t>(width);
  image->height = static_cast<std::uint32_t>(height);
  image->encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  image->is_bigendian = 0;
  image->step = static_cast<std::uint32_t>(width) * 2u;
  image->data.resize(static_cast<std::size_t>(image->step) * static_cast<std::size_t>(height));
  const std::uint8_t* source = reinterpret_cast<const std::uint8_t*>(data);
  for (int row = 0; row < height; ++row)
    std::memcpy(&image->data[static_cast<std::size_t>(row) * image->step],
                source + static_cast<std::size_t>(row) * stride_bytes, image->step);
  return image;
}

sensor_msgs::CameraInfoPtr cameraInfoFromIntrinsics(const CameraIntrinsics& intrinsics, const ros::Time& stamp,
                                                    const std::string& frame_id)
{
  sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo);
  info->header.stamp = stamp;
  info->header.frame_id = frame_id;
  info->width = static_cast<std::uint32_t>(intrinsics.width);
  info->height = static_cast<std::uint32_t>(intrinsics.height);
  const double fx = intrinsics.fx, fy = intrinsics.fy, cx = intrinsics.cx, cy = intrinsics.cy;
  info->distortion_model = "plumb_bob";
  info->D.assign(5, 0.0);
  info->K = { fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0 };
  info->R = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  info->P = { fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0 };
  return info;
}

sensor_msgs::CameraInfoPtr cameraInfoFromFieldOfView(int width, int height, double horizontal_fov_rad,
                                                     double vertical_fov_rad, const ros::Time& stamp,
                                                     const std::string& frame_id)
{
  // A pinhole with these fields of view: f = (size / 2) / tan(fov / 2), principal point at the centre.
  CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = 0.5 * width / std::tan(0.5 * horizontal_fov_rad);
  intrinsics.fy = 0.5 * height / std::tan(0.5 * vertical_fov_rad);
  intrinsics.cx = 0.5 * (width - 1);
  intrinsics.cy = 0.5 * (height - 1);
  return cameraInfoFromIntrinsics(intrinsics, stamp, frame_id);
}

}  // namespace floor_features
