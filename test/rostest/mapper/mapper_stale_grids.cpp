// The grids stop: the remembered floor near the robot turns unknown, the diagnostics say why; grids back, OK.
#include "mapper/degraded_input_fixture.h"

#include "support/rostest_main.h"

namespace floor_features
{
namespace test
{
namespace
{
TEST_F(DegradedInputTest, StaleGridsMakeTheFloorNearTheRobotUnknown)
{
  expectRememberedFloor();
  const ros::Time stopped = ros::Time::now();
  publish_grids_ = false;
  expectFloorNearTheRobotUnknown(stopped, kTimeoutS + kCheckPeriodS, true);
  EXPECT_TRUE(diagnosticsSay("no grid for", diagnostic_msgs::DiagnosticStatus::WARN, 5.0)) << diagnosticMessage();
  EXPECT_NE(diagnosticMessage().find("within 3.0 m unknown"), std::string::npos) << diagnosticMessage();

  publish_grids_ = true;
  expectRecovered();
}

}  // namespace
}  // namespace test
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_mapper_stale_grids");
}
