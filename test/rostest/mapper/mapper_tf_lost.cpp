// The odometry stops while the grids go on: all remembered floor turns unknown, the diagnostics say why; odometry
// back, OK.
#include "mapper/degraded_input_fixture.h"

#include "support/rostest_main.h"

namespace floor_features
{
namespace test
{
namespace
{
TEST_F(DegradedInputTest, LostOdometryMakesAllRememberedFloorUnknown)
{
  expectRememberedFloor();
  const ros::Time stopped = ros::Time::now();
  publish_odometry_ = false;
  expectFloorNearTheRobotUnknown(stopped, kTimeoutS + kCheckPeriodS, false);
  EXPECT_TRUE(diagnosticsSay("tf odom -> base_footprint lost", diagnostic_msgs::DiagnosticStatus::ERROR, 5.0))
      << diagnosticMessage();

  publish_odometry_ = true;
  expectRecovered();
}

}  // namespace
}  // namespace test
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_mapper_tf_lost");
}
