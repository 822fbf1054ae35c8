// Grid geometry (grid_map's index convention), depth views and depth -> cloud back-projection.
#include "floor_features/common/grid.h"
#include "floor_features/common/types.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace floor_features
{
TEST(GridGeometry, CellZeroIsThePlusXPlusYCorner)
{
  GridGeometry grid;  // x in [0, 3.5], y in [-1.5, 1.5], 2 cm
  ASSERT_EQ(grid.validate(), "");
  EXPECT_EQ(grid.rows(), 175);
  EXPECT_EQ(grid.cols(), 150);
  int row = -1, col = -1;
  ASSERT_TRUE(grid.cellOf(3.49, 1.49, row, col));
  EXPECT_EQ(row, 0);
  EXPECT_EQ(col, 0);
  ASSERT_TRUE(grid.cellOf(0.001, -1.499, row, col));
  EXPECT_EQ(row, grid.rows() - 1);
  EXPECT_EQ(col, grid.cols() - 1);
  const Eigen::Vector2d centre = grid.cellCenter(0, 0);
  EXPECT_NEAR(centre.x(), 3.49, 1e-12);
  EXPECT_NEAR(centre.y(), 1.49, 1e-12);
}

TEST(GridGeometry, CellOfInvertsCellCenterAndRejectsOutside)
{
  GridGeometry grid;
  grid.resolution_m = 0.01;
  for (int row : { 0, 17, 349 })
  {
    for (int col : { 0, 123, 299 })
    {
      const Eigen::Vector2d c = grid.cellCenter(row, col);
      int r = -1, k = -1;
      ASSERT_TRUE(grid.cellOf(c.x(), c.y(), r, k));
      EXPECT_EQ(r, row);
      EXPECT_EQ(k, col);
    }
  }
  int r, k;
  EXPECT_FALSE(grid.cellOf(-0.001, 0.0, r, k));
  EXPECT_FALSE(grid.cellOf(3.501, 0.0, r, k));
  EXPECT_FALSE(grid.cellOf(1.0, 1.501, r, k));
  EXPECT_FALSE(grid.cellOf(1.0, -1.501, r, k));
  EXPECT_FALSE(grid.cellOf(std::nan(""), 0.0, r, k));
}

TEST(GridGeometry, ValidateExplainsBadValues)
{
  GridGeometry grid;
  grid.resolution_m = 0.0;
  EXPECT_NE(grid.validate().find("resolution"), std::string::npos);
  grid = GridGeometry();
  grid.length_x_m = -1.0;
  EXPECT_NE(grid.validate().find("lengths"), std::string::npos);
  grid = GridGeometry();
  grid.center_m.x() = std::nan("");
  EXPECT_NE(grid.validate().find("centre"), std::string::npos);
}

TEST(DepthImageView, ReadsBothEncodingsAndMarksNoReturn)
{
  const std::uint16_t mm[4] = { 0, 1000, 2500, 65535 };
  DepthImageView view;
  view.data = reinterpret_cast<const std::uint8_t*>(mm);
  view.width = 4;
  view.height = 1;
  view.step_bytes = 8;
  ASSERT_EQ(view.validate(), "");
  EXPECT_TRUE(std::isnan(view.depthMetres(0, 0)));
  EXPECT_FLOAT_EQ(view.depthMetres(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(view.depthMetres(0, 2), 2.5f);

  const float metres[4] = { std::nanf(""), INFINITY, -1.0f, 1.25f };
  view.data = reinterpret_cast<const std::uint8_t*>(metres);
  view.encoding = DepthEncoding::kFloat32;
  view.step_bytes = 16;
  ASSERT_EQ(view.validate(), "");
  EXPECT_TRUE(std::isnan(view.depthMetres(0, 0)));
  EXPECT_TRUE(std::isnan(view.depthMetres(0, 1)));
  EXPECT_TRUE(std::isnan(view.depthMetres(0, 2)));
  EXPECT_FLOAT_EQ(view.depthMetres(0, 3), 1.25f);

  view.step_bytes = 15;  // shorter than 4 floats
  EXPECT_NE(view.validate().find("step"), std::string::npos);
}

TEST(DepthToCloud, BackProjectsThroughThePinhole)
{
  DepthImage16 depth;
  depth.width = 4;
  depth.height = 3;
  depth.data.assign(12, 2000);
  depth.data[5] = 0;  // row 1, col 1: no return
  CameraIntrinsics k;
  k.fx = 500.0;
  k.fy = 400.0;
  k.cx = 1.5;
  k.cy = 1.0;
  k.width = 4;
  k.height = 3;
  ASSERT_EQ(k.validate(), "");
  OrganizedCloud cloud;
  depthToCloud(depth.view(), k, cloud);
  ASSERT_TRUE(cloud.isOrganized());
  const Eigen::Vector3f p = cloud.at(2, 3);
  EXPECT_NEAR(p.z(), 2.0f, 1e-6);
  EXPECT_NEAR(p.x(), (3 - 1.5) / 500.0 * 2.0, 1e-6);
  EXPECT_NEAR(p.y(), (2 - 1.0) / 400.0 * 2.0, 1e-6);
  EXPECT_FALSE(cloud.at(1, 1).allFinite());
}

TEST(CameraIntrinsics, ValidateRefusesZerosAndNaN)
{
  CameraIntrinsics k;
  EXPECT_NE(k.validate(), "");
  k.fx = k.fy = 525.0;
  k.cx = std::nan("");
  k.width = 640;
  k.height = 480;
  EXPECT_NE(k.validate().find("principal"), std::string::npos);
}

TEST(FloorClass, NamesAndThesisColours)
{
  EXPECT_STREQ(floorClassName(FloorClass::kObstacle), "obstacle");
  EXPECT_STREQ(floorClassName(FloorClass::kUnknown), "unknown");
  const Rgb unknown = floorClassColour(FloorClass::kUnknown);
  EXPECT_GT(unknown.b, unknown.r);  // dark blue
  const Rgb obstacle = floorClassColour(FloorClass::kObstacle);
  EXPECT_GT(obstacle.r, obstacle.b);  // dark red
}

}  // namespace floor_features
