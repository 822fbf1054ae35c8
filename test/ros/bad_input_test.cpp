// Bad input at the message -> core boundary: every malformed message is refused with a reason,
// and frames that are well formed but carry no usable depth (no return, NaN, +-Inf, absurd ranges) give no
// drivable cell. No master needed; the nodelet's handling of the same messages is test/rostest/pipeline/bad_input.
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"
#include "floor_features/ros/conversions.h"
#include "floor_features/ros/grid_conversions.h"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace floor_features
{
namespace
{
namespace enc = sensor_msgs::image_encodings;

constexpr int kWidth = 160;
constexpr int kHeight = 120;

sensor_msgs::Image image32(float metres)
{
  sensor_msgs::Image image;
  image.width = kWidth;
  image.height = kHeight;
  image.encoding = enc::TYPE_32FC1;
  image.step = kWidth * 4;
  image.data.resize(image.step * kHeight);
  for (int i = 0; i < kWidth * kHeight; ++i)
    std::memcpy(&image.data[4 * i], &metres, 4);
  return image;
}

sensor_msgs::Image image16(std::uint16_t millimetres)
{
  sensor_msgs::Image image;
  image.width = kWidth;
  image.height = kHeight;
  image.encoding = enc::TYPE_16UC1;
  image.step = kWidth * 2;
  image.data.resize(image.step * kHeight);
  for (int i = 0; i < kWidth * kHeight; ++i)
    std::memcpy(&image.data[2 * i], &millimetres, 2);
  return image;
}

sensor_msgs::CameraInfo cameraInfo()
{
  sensor_msgs::CameraInfo info;
  info.width = kWidth;
  info.height = kHeight;
  // A Kinect's 58.5 x 45.6 deg field of view at this size.
  info.K = { 144.0, 0.0, 79.5, 0.0, 144.0, 59.5, 0.0, 0.0, 1.0 };
  return info;
}

// A camera 1 m above the floor, 40 deg down (the scene library's): the floor fills the image.
Eigen::Isometry3d baseFromCamera40()
{
  const double pitch = 40.0 * M_PI / 180.0;
  Plane floor;
  floor.normal = Eigen::Vector3d(0.0, -std::cos(pitch), -std::sin(pitch));
  floor.d = 1.0;
  return baseFromCamera(floor);
}

// Depth of the floor along each pixel's ray: a real, drivable level floor, in metres.
float floorDepth(int row, int col, const CameraIntrinsics& k)
{
  const double pitch = 40.0 * M_PI / 180.0;
  const Eigen::Vector3d ray((col - k.cx) / k.fx, (row - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d n(0.0, -std::cos(pitch), -std::sin(pitch));
  const double t = -1.0 / n.dot(ray);  // n.(t ray) + 1 = 0
  return t > 0.0 && t * ray.z() < 8.0 ? static_cast<float>(t) : 0.0f;
}

int drivableCells(const ClassifiedGrid& grid)
{
  const nav_msgs::OccupancyGridPtr costmap = toOccupancyGrid(grid, std_msgs::Header());
  int drivable = 0;
  for (const std::int8_t cost : costmap->data)
    drivable += cost >= 0 && cost < 100 ? 1 : 0;
  return drivable;
}

const ClassifiedGrid& classifyImage(FloorClassifier& classifier, const sensor_msgs::Image& image)
{
  DepthImageView view;
  CameraIntrinsics k;
  std::string why;
  EXPECT_TRUE(depthViewFromImage(image, view, &why)) << why;
  EXPECT_TRUE(intrinsicsFromCameraInfo(cameraInfo(), k, &why)) << why;
  return classifier.classify(view, k, baseFromCamera40());
}

void expectRefused(const sensor_msgs::Image& image, const std::string& reason_part)
{
  DepthImageView view;
  std::string why;
  EXPECT_FALSE(depthViewFromImage(image, view, &why))
      << "accepted: " << image.encoding << " " << image.width << "x" << image.height << " step " << image.step;
  EXPECT_NE(why.find(reason_part), std::string::npos) << "reason: '" << why << "'";
}
}  // namespace

TEST(BadDepthImage, TheReferenceFloorIsDrivable)
{
  // The oracle below must be able to fail: a real floor through the same path gives drivable cells.
  CameraIntrinsics k;
  ASSERT_TRUE(intrinsicsFromCameraInfo(cameraInfo(), k, nullptr));
  sensor_msgs::Image image = image32(0.0f);
  for (int row = 0; row < kHeight; ++row)
    for (int col = 0; col < kWidth; ++col)
    {
      const float depth = floorDepth(row, col, k);  // the ray has z = 1, so t is the depth
      std::memcpy(&image.data[(row * kWidth + col) * 4], &depth, 4);
    }
  FloorClassifier classifier;
  EXPECT_GT(drivableCells(classifyImage(classifier, image)), 1000);
}

TEST(BadDepthImage, OtherEncodingsAreRefusedByName)
{
  for (const std::string& encoding :
       { enc::RGB8, enc::BGR8, enc::MONO8, enc::TYPE_8UC1, enc::TYPE_16SC1, enc::TYPE_32SC1, enc::TYPE_64FC1,
         enc::TYPE_32FC3, enc::BAYER_RGGB16, std::string("16uc1"), std::string("") })
  {
    sensor_msgs::Image image = image16(1500);
    image.encoding = encoding;
    expectRefused(image, "encoding '" + encoding + "'");
  }
}

TEST(BadDepthImage, SizesThatDisagreeWithTheData)
{
  sensor_msgs::Image image = image16(1500);
  image.width = kWidth + 1;  // a row of step bytes no longer holds width pixels
  expectRefused(image, "row step");
  image = image16(1500);
  image.height = kHeight + 1;
  expectRefused(image, "rows of");
  image = image16(1500);
  image.step = kWidth * 2 + 2;  // rows longer than the data holds
  expectRefused(image, "rows of");
  image = image16(1500);
  image.step = 0;
  expectRefused(image, "row step");
  image = image32(1.5f);
  image.encoding = enc::TYPE_16UC1;  // a 32FC1 buffer relabelled: twice the bytes, accepted as 16UC1 only
  DepthImageView view;
  EXPECT_TRUE(depthViewFromImage(image, view, nullptr));  // step covers the row; nothing reads past the data
  image = image16(1500);
  image.encoding = enc::TYPE_32FC1;  // a 16UC1 buffer relabelled 32FC1: half the bytes a row needs
  expectRefused(image, "row step");
  // Sizes no camera has, with a buffer that would match them if uint32 arithmetic wrapped.
  image = image16(1500);
  image.width = 1u << 31;
  image.height = 2;
  image.step = 0;  // 2^31 * 2 B wraps to 0 in 32 bits
  expectRefused(image, "depth camera");
  image.width = 4;
  image.height = 0xffffffffu;
  image.step = 8;
  expectRefused(image, "depth camera");
}

TEST(BadDepthImage, TruncatedAndEmpty)
{
  sensor_msgs::Image image = image16(1500);
  image.data.resize(image.data.size() - 1);
  expectRefused(image, "need");
  image.data.clear();
  expectRefused(image, "need");
  sensor_msgs::Image empty;
  expectRefused(empty, "encoding ''");
  empty.encoding = enc::TYPE_16UC1;
  expectRefused(empty, "empty");
  empty.width = kWidth;
  expectRefused(empty, "empty");
}

TEST(BadDepthImage, NoReturnNanInfAndAbsurdDepthsGiveNothingDrivable)
{
  FloorClassifier classifier;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const float metres : { 0.0f, nan, inf, -inf, -1.5f, 60.0f, 1e30f, std::numeric_limits<float>::denorm_min() })
  {
    const ClassifiedGrid& grid = classifyImage(classifier, image32(metres));
    EXPECT_EQ(drivableCells(grid), 0) << "depth " << metres << " m";
    EXPECT_EQ(grid.class_counts[static_cast<int>(FloorClass::kUnknown)], grid.classes.size()) << metres << " m";
  }
  for (const std::uint16_t millimetres : { std::uint16_t(0), std::uint16_t(60000), std::uint16_t(65535) })
  {
    const ClassifiedGrid& grid = classifyImage(classifier, image16(millimetres));
    EXPECT_EQ(drivableCells(grid), 0) << "depth " << millimetres << " mm";
  }
  // 1 mm (a sensor glitch, nearer than any depth camera measures): the points sit at the camera, 1 m up:
  // never floor.
  EXPECT_EQ(drivableCells(classifyImage(classifier, image16(1))), 0);
  EXPECT_EQ(drivableCells(classifyImage(classifier, image32(0.001f))), 0);
}

TEST(BadDepthImage, AHoleOfNanInAFloorIsNotDrivable)
{
  // Half the image without a return: the cells it covers stay unknown, the floor in the other half is floor.
  CameraIntrinsics k;
  ASSERT_TRUE(intrinsicsFromCameraInfo(cameraInfo(), k, nullptr));
  sensor_msgs::Image image = image32(0.0f);
  for (int row = 0; row < kHeight; ++row)
    for (int col = 0; col < kWidth; ++col)
    {
      const float depth = col < kWidth / 2 ? std::numeric_limits<float>::quiet_NaN() : floorDepth(row, col, k);
      std::memcpy(&image.data[(row * kWidth + col) * 4], &depth, 4);
    }
  FloorClassifier classifier;
  const ClassifiedGrid& grid = classifyImage(classifier, image);
  // The image's left half looks at +y in base_footprint (x right in the optical frame is -y): the grid's
  // +y half (columns 0 .. cols/2, col 0 at max y) far from the centre line has no evidence.
  int drivable_left = 0;
  for (Eigen::Index row = 0; row < grid.classes.rows(); ++row)
    for (Eigen::Index col = 0; col < grid.classes.cols() / 4; ++col)
    {
      const auto id = static_cast<FloorClass>(grid.classes(row, col));
      drivable_left += id == FloorClass::kFloor || id == FloorClass::kRamp || id == FloorClass::kBump ? 1 : 0;
    }
  EXPECT_EQ(drivable_left, 0);
  EXPECT_GT(drivableCells(grid), 200);
}

TEST(BadCameraInfo, ZerosNanAndImplausibleIntrinsicsAreRefused)
{
  CameraIntrinsics k;
  std::string why;
  ASSERT_TRUE(intrinsicsFromCameraInfo(cameraInfo(), k, &why)) << why;
  sensor_msgs::CameraInfo info;  // all zero
  EXPECT_FALSE(intrinsicsFromCameraInfo(info, k, &why));
  struct Case
  {
    int index;
    double value;
    const char* reason;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Case& c : { Case { 0, 0.0, "focal" }, Case { 0, -144.0, "focal" }, Case { 4, nan, "focal" },
                         Case { 0, inf, "focal" }, Case { 2, nan, "principal" }, Case { 5, -inf, "principal" },
                         Case { 2, -5.0, "outside" }, Case { 5, 1e6, "outside" }, Case { 0, 1e-3, "field of view" },
                         Case { 4, 1e7, "field of view" }, Case { 8, 0.0, "last row" }, Case { 6, 1.0, "last row" } })
  {
    info = cameraInfo();
    info.K[c.index] = c.value;
    EXPECT_FALSE(intrinsicsFromCameraInfo(info, k, &why)) << "K[" << c.index << "] = " << c.value;
    EXPECT_NE(why.find(c.reason), std::string::npos) << "K[" << c.index << "] = " << c.value << ": " << why;
  }
  info = cameraInfo();
  info.width = 0;
  EXPECT_FALSE(intrinsicsFromCameraInfo(info, k, &why));
  info = cameraInfo();
  info.height = 0xffffffffu;  // would be -1 as an int
  EXPECT_FALSE(intrinsicsFromCameraInfo(info, k, &why));
}

namespace
{
sensor_msgs::PointCloud2 cloud(std::uint32_t width, std::uint32_t height, float z)
{
  sensor_msgs::PointCloud2 msg;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(width * height);
  msg.width = width;
  msg.height = height;
  msg.row_step = msg.width * msg.point_step;
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x");
  for (std::uint32_t i = 0; i < width * height; ++i, ++x)
  {
    x[0] = 0.01f * static_cast<float>(i % width);
    x[1] = 0.01f * static_cast<float>(i / width);
    x[2] = z;
  }
  return msg;
}

void expectCloudRefused(const sensor_msgs::PointCloud2& msg, const std::string& reason_part)
{
  OrganizedCloud out;
  std::string why;
  EXPECT_FALSE(cloudFromPointCloud2(msg, out, &why));
  EXPECT_NE(why.find(reason_part), std::string::npos) << "reason: '" << why << "'";
}
}  // namespace

TEST(BadCloud, MalformedCloudsAreRefused)
{
  OrganizedCloud out;
  std::string why;
  ASSERT_TRUE(cloudFromPointCloud2(cloud(8, 6, 1.5f), out, &why)) << why;
  EXPECT_TRUE(out.isOrganized());

  expectCloudRefused(sensor_msgs::PointCloud2(), "no float32 x, y and z");
  sensor_msgs::PointCloud2 msg = cloud(8, 6, 1.5f);
  msg.fields[2].datatype = sensor_msgs::PointField::FLOAT64;
  expectCloudRefused(msg, "no float32 x, y and z");
  msg = cloud(8, 6, 1.5f);
  msg.fields[1].offset = 0x80000000u;  // negative as an int
  expectCloudRefused(msg, "do not fit");
  msg = cloud(8, 6, 1.5f);
  msg.fields[1].offset = 0xfffffffeu;
  expectCloudRefused(msg, "do not fit");
  msg = cloud(8, 6, 1.5f);
  msg.point_step = 8;
  expectCloudRefused(msg, "do not fit");
  msg = cloud(8, 6, 1.5f);
  msg.row_step = 8;
  expectCloudRefused(msg, "do not fit");
  msg = cloud(8, 6, 1.5f);
  msg.data.resize(msg.data.size() / 2);
  expectCloudRefused(msg, "need");
  msg = cloud(8, 6, 1.5f);
  msg.is_bigendian = true;
  expectCloudRefused(msg, "big-endian");
  msg = cloud(8, 6, 1.5f);
  msg.width = 0;
  expectCloudRefused(msg, "empty");
  msg = cloud(8, 6, 1.5f);
  msg.width = 1u << 30;
  msg.row_step = 0;  // wraps in 32 bits
  expectCloudRefused(msg, "depth camera");
}

TEST(BadCloud, UnorganizedCloudsAreNotOrganized)
{
  // The conversion reads them; the nodelet refuses them because the classifier's ray stages need rows.
  OrganizedCloud out;
  // A VGA frame's worth in one row: longer than any image side, still a cloud.
  std::string why;
  ASSERT_TRUE(cloudFromPointCloud2(cloud(640 * 480, 1, 1.5f), out, &why)) << why;
  EXPECT_FALSE(out.isOrganized());
}

TEST(BadCloud, NonFinitePointsAreNoReturnAndGiveNothingDrivable)
{
  FloorClassifier classifier;
  for (const float z : { std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 60.0f })
  {
    sensor_msgs::PointCloud2 msg = cloud(kWidth, kHeight, z);
    OrganizedCloud out;
    ASSERT_TRUE(cloudFromPointCloud2(msg, out, nullptr));
    for (const Eigen::Vector3f& p : out.points)
      ASSERT_TRUE(p.allFinite() || p.array().isNaN().all()) << "half a point at z = " << z;
    const ClassifiedGrid& grid = classifier.classify(out, baseFromCamera40());
    EXPECT_EQ(drivableCells(grid), 0) << "z = " << z;
  }
}

}  // namespace floor_features
