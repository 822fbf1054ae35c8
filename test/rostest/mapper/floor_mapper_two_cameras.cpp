// Two cameras build one map: the box ahead (seen by the front camera only) and the box behind (the rear camera
// only) are both in the mapper's map, in odom, with floor around each.
#include "floor_features/GridMap.h"
#include "floor_features/common/types.h"

#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;

class TwoCamerasTest : public testing::Test
{
protected:
  void SetUp() override
  {
    sub_ = nh_.subscribe<GridMap>("/floor_mapper/grid_map", 2,
                                  [this](const GridMap::ConstPtr& m)
                                  {
                                    std::lock_guard<std::mutex> lock(mutex_);
                                    map_ = m;
                                  });
  }

  /// The fused class at a point of odom (unknown without a map or outside it).
  FloorClass classAt(double x_m, double y_m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!map_)
      return FloorClass::kUnknown;
    const auto it = std::find(map_->layers.begin(), map_->layers.end(), "class");
    if (it == map_->layers.end())
      return FloorClass::kUnknown;
    const std::vector<float>& data = map_->data[static_cast<std::size_t>(it - map_->layers.begin())].data;
    const double res = map_->info.resolution;
    const int rows = static_cast<int>(std::lround(map_->info.length_x / res));
    const int cols = static_cast<int>(std::lround(map_->info.length_y / res));
    // grid_map's index: (0,0) at the +x,+y corner, rows toward -x, columns toward -y, column-major.
    const int r = static_cast<int>(std::floor((map_->info.pose.position.x + 0.5 * map_->info.length_x - x_m) / res));
    const int c = static_cast<int>(std::floor((map_->info.pose.position.y + 0.5 * map_->info.length_y - y_m) / res));
    if (r < 0 || c < 0 || r >= rows || c >= cols)
      return FloorClass::kUnknown;
    return static_cast<FloorClass>(static_cast<int>(data[static_cast<std::size_t>(r + c * rows)]));
  }
  /// Whether any cell of a box of odom has the class.
  bool anyIn(double x0, double x1, double y0, double y1, FloorClass c)
  {
    for (double x = x0; x <= x1; x += 0.02)
      for (double y = y0; y <= y1; y += 0.02)
        if (classAt(x, y) == c)
          return true;
    return false;
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  GridMap::ConstPtr map_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber sub_;
};

TEST_F(TwoCamerasTest, FrontAndRearGridsBuildOneMap)
{
  // The box ahead: its near face at x 1.8 (front camera). The box behind: its near face at x -1.8 (rear camera).
  ASSERT_TRUE(waitFor([&] { return anyIn(1.76, 1.84, -0.15, 0.15, FloorClass::kObstacle); }, 60.0))
      << "the front camera's box is not in the map";
  ASSERT_TRUE(waitFor([&] { return anyIn(-1.84, -1.76, 0.15, 0.45, FloorClass::kObstacle); }, 30.0))
      << "the rear camera's box is not in the map";
  // Floor ahead of and behind the robot, each seen by one camera only.
  EXPECT_TRUE(waitFor([&] { return classAt(1.2, -0.5) == FloorClass::kFloor; }, 10.0))
      << "ahead: class " << static_cast<int>(classAt(1.2, -0.5));
  EXPECT_TRUE(waitFor([&] { return classAt(-1.2, -0.5) == FloorClass::kFloor; }, 10.0))
      << "behind: class " << static_cast<int>(classAt(-1.2, -0.5));
  // The box behind stands left of the robot's axis (y 0.1..0.5): nothing at its mirror image on the right.
  EXPECT_FALSE(anyIn(-1.84, -1.76, -0.45, -0.15, FloorClass::kObstacle)) << "the rear box mirrored?";
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(map_->info.header.frame_id, "odom");
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_floor_mapper_two_cameras");
}
