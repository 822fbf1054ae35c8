// The calibration reports a knocked camera on its latched ~plane: the remembered floor near the robot turns unknown
// though the grids go on, the diagnostics say why; a new calibration (~plane without the fault), OK.
#include "mapper/degraded_input_fixture.h"

#include "support/rostest_main.h"

namespace floor_features
{
namespace test
{
namespace
{
/// What floor_calibration publishes: its calibration, and with a knocked camera the KnockDetector's reason.
FloorPlanePtr plane(const std::string& fault)
{
  FloorPlanePtr p(new FloorPlane);
  p->header.stamp = ros::Time::now();
  p->header.frame_id = "camera_depth_optical_frame";
  p->plane = { 0.0, -0.766, -0.643, 1.0 };
  p->height = 1.0;
  p->source = "live";
  p->fault = fault;
  return p;
}

TEST_F(DegradedInputTest, AKnockedCameraMakesTheFloorNearTheRobotUnknown)
{
  plane_pub_.publish(plane(""));
  expectRememberedFloor();
  const ros::Time knocked = ros::Time::now();
  plane_pub_.publish(
      plane("camera knocked: the floor moved 4.2 deg from the calibration while gravity moved 0.1 deg; "
            "recalibrate (~calibrate)"));
  expectFloorNearTheRobotUnknown(knocked, kCheckPeriodS, true);
  EXPECT_TRUE(diagnosticsSay("calibration /floor_calibration/plane: camera knocked",
                             diagnostic_msgs::DiagnosticStatus::ERROR, 5.0))
      << diagnosticMessage();
  // The grids go on (the classifier's, here still floor): while the fault stands, the floor near the robot stays
  // unknown.
  ros::WallDuration(1.0).sleep();
  EXPECT_EQ(mapCounts().drivable_near, 0);
  EXPECT_EQ(costmapCounts().drivable_near, 0);

  plane_pub_.publish(plane(""));  // recalibrated
  expectRecovered();
}

}  // namespace
}  // namespace test
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_mapper_calibration_fault");
}
