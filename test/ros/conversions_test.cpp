// Message <-> core conversions: input checks a nodelet relies on, and the output layouts (grid_map,
// OccupancyGrid, class image) their consumers rely on. No master needed.
#include "floor_features/ros/conversions.h"
#include "floor_features/ros/grid_conversions.h"
#include "floor_features/ros/latest_intrinsics.h"
#include "floor_features/ros/log_throttle.h"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>

namespace floor_features
{
namespace
{
sensor_msgs::Image depthImage16(int width, int height, std::uint16_t value)
{
  sensor_msgs::Image image;
  image.width = width;
  image.height = height;
  image.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  image.step = width * 2;
  image.data.resize(image.step * height);
  for (int i = 0; i < width * height; ++i)
    std::memcpy(&image.data[2 * i], &value, 2);
  return image;
}

ClassifiedGrid smallGrid()
{
  ClassifiedGrid grid;
  grid.geometry.resolution_m = 0.5;
  grid.geometry.length_x_m = 2.0;  // 4 rows along x
  grid.geometry.length_y_m = 1.5;  // 3 cols along y
  grid.geometry.center_m = Eigen::Vector2d(1.0, 0.0);
  grid.classes.setConstant(4, 3, static_cast<std::uint8_t>(FloorClass::kFloor));
  grid.classes(0, 0) = static_cast<std::uint8_t>(FloorClass::kObstacle);  // the +x,+y corner
  grid.classes(3, 2) = static_cast<std::uint8_t>(FloorClass::kUnknown);   // the -x,-y corner
  Eigen::MatrixXf elevation(4, 3);
  for (int i = 0; i < 12; ++i)
    elevation(i) = static_cast<float>(i);  // column-major index
  grid.layer_names = { "elevation", "class" };
  grid.layers = { elevation, grid.classes.cast<float>() };
  return grid;
}
}  // namespace

TEST(DepthViewFromImage, AcceptsBothEncodings)
{
  sensor_msgs::Image image = depthImage16(4, 2, 1500);
  DepthImageView view;
  std::string why;
  ASSERT_TRUE(depthViewFromImage(image, view, &why)) << why;
  EXPECT_EQ(view.data, image.data.data());  // a view, not a copy
  EXPECT_FLOAT_EQ(view.depthMetres(1, 3), 1.5f);

  image.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  image.step = 16;
  image.data.assign(32, 0);
  const float metres = 2.25f;
  std::memcpy(&image.data[4], &metres, 4);
  ASSERT_TRUE(depthViewFromImage(image, view, &why)) << why;
  EXPECT_FLOAT_EQ(view.depthMetres(0, 1), 2.25f);
  EXPECT_TRUE(std::isnan(view.depthMetres(0, 0)));
}

TEST(DepthViewFromImage, RefusesBadImagesWithAReason)
{
  std::string why;
  DepthImageView view;
  sensor_msgs::Image image = depthImage16(4, 2, 1000);
  image.encoding = "rgb8";
  EXPECT_FALSE(depthViewFromImage(image, view, &why));
  EXPECT_NE(why.find("encoding"), std::string::npos);

  image = depthImage16(4, 2, 1000);
  image.step = 6;  // shorter than a row
  EXPECT_FALSE(depthViewFromImage(image, view, &why));
  EXPECT_NE(why.find("step"), std::string::npos);

  image = depthImage16(4, 2, 1000);
  image.data.resize(10);  // truncated
  EXPECT_FALSE(depthViewFromImage(image, view, &why));
  EXPECT_NE(why.find("B"), std::string::npos);

  image = depthImage16(4, 2, 1000);
  image.is_bigendian = 1;
  EXPECT_FALSE(depthViewFromImage(image, view, &why));

  sensor_msgs::Image empty;
  empty.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  EXPECT_FALSE(depthViewFromImage(empty, view, &why));
  EXPECT_NE(why.find("empty"), std::string::npos);
}

TEST(IntrinsicsFromCameraInfo, RefusesZerosAndNaN)
{
  sensor_msgs::CameraInfo info;
  CameraIntrinsics k;
  std::string why;
  info.width = 640;
  info.height = 480;
  EXPECT_FALSE(intrinsicsFromCameraInfo(info, k, &why));  // K all zero
  info.K = { 525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0 };
  ASSERT_TRUE(intrinsicsFromCameraInfo(info, k, &why)) << why;
  EXPECT_DOUBLE_EQ(k.fx, 525.0);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  info.K[4] = std::nan("");
  EXPECT_FALSE(intrinsicsFromCameraInfo(info, k, &why));
  EXPECT_NE(why.find("focal"), std::string::npos);
}

TEST(LatestIntrinsics, KeepsTheLatestAndSaysWhyNot)
{
  LatestIntrinsics latest("/camera/depth/camera_info");
  CameraIntrinsics k;
  std::string why;
  bool none_yet = false;
  EXPECT_FALSE(latest.get(k, &why, &none_yet));
  EXPECT_EQ(why, "no camera_info received on /camera/depth/camera_info");
  EXPECT_TRUE(none_yet);
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.K = { 525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0 };
  latest.update(info);
  ASSERT_TRUE(latest.get(k, &why)) << why;
  EXPECT_DOUBLE_EQ(k.fx, 525.0);
  EXPECT_EQ(k.width, 640);
  // A refused camera_info replaces the good one: its frames are no longer described by the old K.
  sensor_msgs::CameraInfo zeros;
  zeros.width = 640;
  zeros.height = 480;
  latest.update(zeros);
  EXPECT_FALSE(latest.get(k, &why, &none_yet));
  EXPECT_FALSE(none_yet);  // one arrived: a refusal, not the start-up
  EXPECT_EQ(why.rfind("camera_info: ", 0), 0u) << why;
  info.K[0] = info.K[4] = 570.0;
  latest.update(info);
  ASSERT_TRUE(latest.get(k, &why)) << why;
  EXPECT_DOUBLE_EQ(k.fx, 570.0);
}

TEST(LogThrottle, OneTimerPerKindAndInstance)
{
  LogThrottle front, rear;
  EXPECT_TRUE(front.pass("refused", 60.0));
  EXPECT_FALSE(front.pass("refused", 60.0));  // within the period
  EXPECT_TRUE(front.pass("stale", 60.0));     // another kind
  EXPECT_TRUE(rear.pass("refused", 60.0));    // another instance: not silenced by the first
  EXPECT_TRUE(front.pass("refused", 0.0));    // the period is over
}

TEST(CloudFromPointCloud2, ReadsXyzAndRefusesTruncatedData)
{
  sensor_msgs::PointCloud2 msg;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(6);
  msg.width = 3;
  msg.height = 2;
  msg.row_step = msg.width * msg.point_step;
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x");
  for (int i = 0; i < 6; ++i, ++x)
  {
    x[0] = static_cast<float>(i);
    x[1] = 0.5f;
    x[2] = i == 4 ? std::nanf("") : 2.0f;
  }
  OrganizedCloud cloud;
  std::string why;
  ASSERT_TRUE(cloudFromPointCloud2(msg, cloud, &why)) << why;
  ASSERT_TRUE(cloud.isOrganized());
  EXPECT_FLOAT_EQ(cloud.at(1, 2).x(), 5.0f);
  EXPECT_FALSE(cloud.at(1, 1).allFinite());
  msg.data.resize(msg.data.size() - 1);
  EXPECT_FALSE(cloudFromPointCloud2(msg, cloud, &why));
}

TEST(GridMapMessage, HasGridMapsLayout)
{
  const ClassifiedGrid grid = smallGrid();
  std_msgs::Header header;
  header.frame_id = "base_footprint";
  GridMapPtr msg = toGridMapMessage(grid, header);
  EXPECT_EQ(ros::message_traits::MD5Sum<GridMap>::value(), std::string("95681e052b1f73bf87b7eb984382b401"));
  EXPECT_DOUBLE_EQ(msg->info.resolution, 0.5);
  EXPECT_DOUBLE_EQ(msg->info.length_x, 2.0);
  EXPECT_DOUBLE_EQ(msg->info.length_y, 1.5);
  EXPECT_DOUBLE_EQ(msg->info.pose.position.x, 1.0);
  EXPECT_EQ(msg->info.header.frame_id, "base_footprint");
  ASSERT_EQ(msg->layers.size(), 2u);
  ASSERT_EQ(msg->data.size(), 2u);
  const std_msgs::Float32MultiArray& elevation = msg->data[0];
  ASSERT_EQ(elevation.layout.dim.size(), 2u);
  EXPECT_EQ(elevation.layout.dim[0].label, "column_index");
  EXPECT_EQ(elevation.layout.dim[0].size, 3u);
  EXPECT_EQ(elevation.layout.dim[1].label, "row_index");
  EXPECT_EQ(elevation.layout.dim[1].size, 4u);
  // Column-major: element (row r, col c) at c * rows + r.
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_FLOAT_EQ(elevation.data[c * 4 + r], grid.layers[0](r, c));
  EXPECT_FLOAT_EQ(msg->data[1].data[0], static_cast<float>(FloorClass::kObstacle));  // cell (0,0) = +x,+y corner
}

TEST(OccupancyGrid, XAlongBaseXOriginAtTheMinCorner)
{
  const ClassifiedGrid grid = smallGrid();
  nav_msgs::OccupancyGridPtr map = toOccupancyGrid(grid, std_msgs::Header());
  EXPECT_EQ(map->info.width, 4u);   // along x
  EXPECT_EQ(map->info.height, 3u);  // along y
  EXPECT_DOUBLE_EQ(map->info.origin.position.x, 0.0);
  EXPECT_DOUBLE_EQ(map->info.origin.position.y, -0.75);
  ASSERT_EQ(map->data.size(), 12u);
  // The +x,+y corner cell (grid (0,0)) is the last map cell; the -x,-y corner (grid (3,2)) the first.
  EXPECT_EQ(map->data[2 * 4 + 3], 100);
  EXPECT_EQ(map->data[0], -1);
  EXPECT_EQ(map->data[1], 0);
}

TEST(ClassImage, RobotAtTheBottomInThesisColours)
{
  const ClassifiedGrid grid = smallGrid();
  sensor_msgs::ImagePtr image = toClassImage(grid, std_msgs::Header());
  EXPECT_EQ(image->encoding, "rgb8");
  EXPECT_EQ(image->width, 3u);
  EXPECT_EQ(image->height, 4u);
  const Rgb obstacle = floorClassColour(FloorClass::kObstacle);
  EXPECT_EQ(image->data[0], obstacle.r);  // top-left = far left = +x,+y
  EXPECT_EQ(image->data[2], obstacle.b);
  const Rgb unknown = floorClassColour(FloorClass::kUnknown);
  const std::size_t last = image->data.size() - 3;  // bottom-right = near right = -x,-y
  EXPECT_EQ(image->data[last], unknown.r);
  EXPECT_EQ(image->data[last + 2], unknown.b);
}

TEST(CameraConversions, FieldOfViewGivesThePinhole)
{
  // PrimeSense depth field of view as OpenNI2 reports it: 58.5 x 45.6 deg.
  sensor_msgs::CameraInfoPtr info =
      cameraInfoFromFieldOfView(640, 480, 58.5 * M_PI / 180.0, 45.6 * M_PI / 180.0, ros::Time(1.0), "cam");
  EXPECT_NEAR(info->K[0], 0.5 * 640 / std::tan(0.5 * 58.5 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(info->K[2], 319.5);
  EXPECT_EQ(info->header.frame_id, "cam");
  const std::uint16_t pixels[6] = { 1, 2, 3, 4, 5, 6 };
  // A 2x2 image out of a buffer with a 3-pixel stride.
  sensor_msgs::ImagePtr image = depthImageFromBuffer(pixels, 2, 2, 6, ros::Time(2.0), "cam");
  ASSERT_EQ(image->data.size(), 8u);
  std::uint16_t second_row_first;
  std::memcpy(&second_row_first, &image->data[4], 2);
  EXPECT_EQ(second_row_first, 4);
}

}  // namespace floor_features
