// The calibration nodelet's state (calibration_state.h): collecting, solving, accepted or refused and what follows,
// the calibration in use, ~calibrate's answer, the drift and knock checks. No master needed: floors are rendered here.
#include "floor_features/ros/calibration_state.h"

#include "floor_features/common/plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace floor_features
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
constexpr int kFrames = 3;

// A level floor seen by a Kinect-v1-like camera `height_m` above it, pitched down `pitch_deg`: noise of
// 1.6e-3 z^2 [m], no return nearer than 0.5 m or beyond 5 m.
OrganizedCloud floorCloud(double pitch_deg, double height_m = 1.0, std::uint32_t seed = 1)
{
  const CameraIntrinsics k = CameraIntrinsics::kinectV1Vga();
  const Plane floor = planeFromPose(height_m, pitch_deg * kDeg, 0.0);
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  OrganizedCloud cloud;
  cloud.width = k.width;
  cloud.height = k.height;
  cloud.points.assign(static_cast<std::size_t>(k.width) * k.height, Eigen::Vector3f(nan, nan, nan));
  for (int row = 0; row < k.height; ++row)
    for (int col = 0; col < k.width; ++col)
    {
      const Eigen::Vector3d ray((col - k.cx) / k.fx, (row - k.cy) / k.fy, 1.0);  // unit z: t is the depth
      const double along = floor.normal.dot(ray);
      if (along >= 0.0)
        continue;
      double z = -floor.d / along;
      if (z < 0.5 || z > 5.0)
        continue;
      z += 1.6e-3 * z * z * gauss(random);
      cloud.points[static_cast<std::size_t>(row) * k.width + col] = (ray * z).cast<float>();
    }
  return cloud;
}

OrganizedCloud emptyCloud()
{
  OrganizedCloud cloud = floorCloud(50.0);
  for (Eigen::Vector3f& p : cloud.points)
    p.setConstant(std::numeric_limits<float>::quiet_NaN());
  return cloud;
}

GravityCollector::Frame noImu()
{
  return GravityCollector::Frame();
}

CalibrationState makeState(bool auto_calibrate = true, bool auto_recalibrate = false,
                           const CalibrationParams& params = CalibrationParams())
{
  CalibrationState state;
  CalibrationState::Policy policy;
  policy.auto_calibrate = auto_calibrate;
  policy.auto_recalibrate = auto_recalibrate;
  state.setPolicy(policy);
  state.setParams(params, kFrames, 0.035, 0.02);
  return state;
}

// Collects kFrames frames of `cloud`: true when the last made it ready.
bool collectAll(CalibrationState& state, const OrganizedCloud& cloud)
{
  bool ready = false;
  for (int i = 0; i < kFrames; ++i)
  {
    const CalibrationState::Collected collected = state.collect(cloud, noImu());
    EXPECT_FALSE(collected.unusable) << collected.why;
    EXPECT_EQ(collected.ready, i == kFrames - 1);
    ready = collected.ready;
  }
  return ready;
}

CalibrationSnapshot snapshotOf(const CalibrationState& state)
{
  CalibrationSnapshot snapshot;
  state.fill(snapshot);
  return snapshot;
}

// A state calibrated live on a floor at pitch 50 deg, its transform published.
CalibrationState calibrated(bool auto_recalibrate = false)
{
  CalibrationState state = makeState(true, auto_recalibrate);
  state.startCollecting();
  collectAll(state, floorCloud(50.0));
  EXPECT_TRUE(state.finish(100.0).ok);
  state.transformPublished();
  return state;
}

ImuInput::State freshImu(const Eigen::Vector3d& up)
{
  ImuInput::State imu;
  imu.received = imu.fresh = true;
  imu.up = up;
  return imu;
}

TEST(CalibrationState, CalibratesAtStartOnlyWithoutOneAndWhenAsked)
{
  EXPECT_TRUE(makeState(true).calibrateAtStart(false));
  EXPECT_FALSE(makeState(false).calibrateAtStart(false));
  EXPECT_TRUE(makeState(false).calibrateAtStart(true));  // ignore_saved
  CalibrationState loaded = makeState(true);
  loaded.use(CalibrationResult(), "/tmp/calibration.yaml");
  EXPECT_FALSE(loaded.calibrateAtStart(true));
  EXPECT_TRUE(loaded.needsTransform());
  EXPECT_EQ(loaded.source(), "/tmp/calibration.yaml");
}

TEST(CalibrationState, AFileRefusedIsTheLastRefusal)
{
  CalibrationState state = makeState();
  state.fileRefused("version 2");
  EXPECT_EQ(snapshotOf(state).last_refusal, "calibration file: version 2");
}

TEST(CalibrationState, CollectsTheFramesThenSolvesAndUsesTheResult)
{
  CalibrationState state = makeState();
  EXPECT_FALSE(state.collecting());
  state.startCollecting();
  EXPECT_TRUE(state.collecting());
  EXPECT_TRUE(snapshotOf(state).collecting);
  EXPECT_EQ(snapshotOf(state).frames_collected, 0);
  EXPECT_EQ(snapshotOf(state).frames_wanted, kFrames);
  ASSERT_TRUE(collectAll(state, floorCloud(50.0)));
  EXPECT_EQ(snapshotOf(state).frames_collected, kFrames) << "all in: the solve is next";
  const CalibrationResult& result = state.finish(123.5);
  ASSERT_TRUE(result.ok) << result.reason;
  EXPECT_DOUBLE_EQ(result.stamp_s, 123.5);
  EXPECT_EQ(result.frames, kFrames);
  EXPECT_NEAR(result.pitch_rad, 50.0 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(result.height_m, 1.0, 0.01);
  EXPECT_FALSE(state.collecting());
  EXPECT_TRUE(state.calibrated());
  EXPECT_EQ(state.source(), "live");
  EXPECT_TRUE(state.needsTransform());
  state.transformPublished();
  EXPECT_FALSE(state.needsTransform());

  const CalibrationSnapshot snapshot = snapshotOf(state);
  EXPECT_TRUE(snapshot.calibrated);
  EXPECT_EQ(snapshot.frames_collected, 0) << "not collecting";
  EXPECT_TRUE(snapshot.transform_published);
  EXPECT_TRUE(snapshot.last_refusal.empty());
  // No IMU: gravity is compared with the floor's normal.
  EXPECT_TRUE(state.gravityUp().isZero());
  EXPECT_TRUE(snapshot.gravity_reference.isApprox(state.current().plane.normal));
}

TEST(CalibrationState, AnUnusableFrameIsCountedAndSaid)
{
  CalibrationState state = makeState();
  state.startCollecting();
  const CalibrationState::Collected collected = state.collect(emptyCloud(), noImu());
  EXPECT_TRUE(collected.unusable);
  EXPECT_FALSE(collected.why.empty());
  EXPECT_FALSE(collected.ready);
  state.inputRefused("bad depth frame: 0x0");
  EXPECT_EQ(snapshotOf(state).frames_rejected, 2u);
  EXPECT_EQ(snapshotOf(state).last_input_error, "bad depth frame: 0x0");
  state.inputGood();
  EXPECT_EQ(snapshotOf(state).last_input_error, "");
}

TEST(CalibrationState, RefusedWithoutACalibrationTriesAgainWithAutoCalibrate)
{
  CalibrationParams low;
  low.max_height_m = 0.8;  // the floor 1 m below is beyond it: refused
  for (const bool auto_calibrate : { true, false })
  {
    SCOPED_TRACE(auto_calibrate);
    CalibrationState state = makeState(auto_calibrate, false, low);
    state.startCollecting();
    ASSERT_TRUE(collectAll(state, floorCloud(50.0)));
    const CalibrationResult& result = state.finish(1.0);
    EXPECT_FALSE(result.ok);
    EXPECT_FALSE(state.calibrated());
    EXPECT_EQ(snapshotOf(state).last_refusal, result.reason);
    EXPECT_EQ(state.collecting(), auto_calibrate);
  }
}

TEST(CalibrationState, ARefusalKeepsThePreviousCalibration)
{
  CalibrationState state = calibrated();
  const double height_m = state.current().height_m;
  // A floor 0.5 m lower than the calibration in use is refused (max_height_change 0.15 m): the camera moved.
  state.startCollecting();
  ASSERT_TRUE(collectAll(state, floorCloud(50.0, 1.5)));
  EXPECT_FALSE(state.finish(200.0).ok);
  EXPECT_TRUE(state.calibrated());
  EXPECT_DOUBLE_EQ(state.current().height_m, height_m);
  EXPECT_FALSE(state.collecting());  // calibrated and no fault: no new attempt
  EXPECT_FALSE(state.needsTransform());
}

TEST(CalibrationState, CalibrateRequestTimesOutSayingWhy)
{
  CalibrationState state = makeState(false);
  const CalibrationState::Request request = state.beginRequest();
  EXPECT_TRUE(state.collecting());
  EXPECT_FALSE(state.answered(request));
  state.inputRefused("no camera_info on depth/camera_info yet");
  const CalibrationState::Answer answer = state.answer(request, false, 15.0);
  EXPECT_FALSE(answer.success);
  EXPECT_EQ(answer.message,
            "no calibration: 0 of 3 frames arrived within 15.000000 s (no camera_info on depth/camera_info yet)");
  EXPECT_FALSE(state.collecting());
}

TEST(CalibrationState, CalibrateRequestAnswersWithTheResult)
{
  CalibrationState state = makeState();
  const CalibrationState::Request request = state.beginRequest();
  ASSERT_TRUE(collectAll(state, floorCloud(50.0)));
  const CalibrationResult& result = state.finish(1.0);
  EXPECT_TRUE(state.answered(request));
  const CalibrationState::Answer answer = state.answer(request, true, 15.0);
  EXPECT_TRUE(answer.success);
  EXPECT_EQ(answer.message, describeCalibration(result));
  EXPECT_EQ(answer.message.find("pitch "), 0u) << answer.message;
  EXPECT_NE(answer.message.find(" frames"), std::string::npos) << answer.message;
}

TEST(CalibrationState, ARefusalWhileCalibrateWaitsDoesNotStartAgain)
{
  CalibrationParams low;
  low.max_height_m = 0.8;
  CalibrationState state = makeState(true, false, low);
  const CalibrationState::Request request = state.beginRequest();
  ASSERT_TRUE(collectAll(state, floorCloud(50.0)));
  EXPECT_FALSE(state.finish(1.0).ok);
  EXPECT_FALSE(state.collecting());  // ~calibrate answers; it does not retry
  const CalibrationState::Answer answer = state.answer(request, true, 15.0);
  EXPECT_FALSE(answer.success);
  EXPECT_EQ(answer.message.find("refused: "), 0u) << answer.message;
}

TEST(CalibrationState, DriftIsCheckedEveryPeriodWithoutAFreshImu)
{
  CalibrationState state = calibrated();
  const ImuInput::State no_imu;
  EXPECT_FALSE(state.checkLiveFloor(floorCloud(50.0, 1.0, 2), ros::Time(100.0), no_imu));
  EXPECT_TRUE(snapshotOf(state).drift.ok);
  EXPECT_LT(snapshotOf(state).drift.angle_rad, 0.5 * kDeg);
  // Not due yet (drift_check_period 5 s): a moved floor is not looked at.
  state.checkLiveFloor(floorCloud(55.0), ros::Time(101.0), no_imu);
  EXPECT_LT(snapshotOf(state).drift.angle_rad, 0.5 * kDeg);
  state.checkLiveFloor(floorCloud(55.0), ros::Time(105.0), no_imu);
  EXPECT_NEAR(snapshotOf(state).drift.angle_rad, 5.0 * kDeg, 0.5 * kDeg);
  EXPECT_TRUE(state.fault().empty());  // drift without an IMU is no knock
}

TEST(CalibrationState, AKnockedCameraIsAFaultAndWithAutoRecalibrateARestart)
{
  for (const bool auto_recalibrate : { false, true })
  {
    SCOPED_TRACE(auto_recalibrate);
    CalibrationState state = calibrated(auto_recalibrate);
    const ImuInput::State imu = freshImu(state.current().plane.normal);  // gravity did not move
    const OrganizedCloud knocked = floorCloud(55.0);
    EXPECT_FALSE(state.checkLiveFloor(knocked, ros::Time(100.0), imu));   // one check is no knock
    EXPECT_FALSE(state.checkLiveFloor(knocked, ros::Time(100.05), imu));  // the next is not due (0.1 s)
    EXPECT_TRUE(state.checkLiveFloor(knocked, ros::Time(100.15), imu));
    EXPECT_NE(state.fault().find("; recalibrate (~calibrate)"), std::string::npos) << state.fault();
    EXPECT_EQ(snapshotOf(state).fault, state.fault());
    EXPECT_EQ(state.collecting(), auto_recalibrate);
    if (auto_recalibrate)
      continue;
    EXPECT_FALSE(state.checkLiveFloor(knocked, ros::Time(100.3), imu));  // said once
    // A new calibration clears the fault.
    state.startCollecting();
    collectAll(state, knocked);
    EXPECT_TRUE(state.finish(101.0).ok);
    EXPECT_TRUE(state.fault().empty());
  }
}

TEST(CalibrationState, ARefusalAfterAKnockTriesAgainWithAutoRecalibrate)
{
  CalibrationState state = calibrated(true);
  const ImuInput::State imu = freshImu(state.current().plane.normal);
  const OrganizedCloud knocked = floorCloud(55.0);
  state.checkLiveFloor(knocked, ros::Time(100.0), imu);
  ASSERT_TRUE(state.checkLiveFloor(knocked, ros::Time(100.15), imu));
  ASSERT_TRUE(state.collecting());
  ASSERT_TRUE(collectAll(state, floorCloud(50.0, 1.5)));  // too far from the calibration in use: refused
  EXPECT_FALSE(state.finish(101.0).ok);
  EXPECT_TRUE(state.collecting());  // until the view is clean floor again
  EXPECT_FALSE(state.fault().empty());
}

// The nodelet runs the check off the frame's thread: due, begun when the worker took it, its result applied later.
TEST(CalibrationState, ADriftCheckInTwoHalvesIsDueUntilBegunAndItsResultApplied)
{
  CalibrationState state = calibrated();
  const ImuInput::State no_imu;
  const CalibrationState::DriftCheck check = state.driftCheckDue(ros::Time(100.0), no_imu);
  ASSERT_TRUE(check.due);
  EXPECT_TRUE(check.plane.normal.isApprox(state.current().plane.normal));
  EXPECT_TRUE(state.driftCheckDue(ros::Time(100.05), no_imu).due);  // not taken yet: due at the next frame too
  state.driftCheckBegun(ros::Time(100.0));
  EXPECT_FALSE(state.driftCheckDue(ros::Time(101.0), no_imu).due);  // drift_check_period 5 s
  EXPECT_TRUE(state.driftCheckDue(ros::Time(105.0), no_imu).due);
  EXPECT_FALSE(state.driftChecked(check, checkDrift(check.plane, floorCloud(55.0), check.params)));
  EXPECT_NEAR(snapshotOf(state).drift.angle_rad, 5.0 * kDeg, 0.5 * kDeg);
  EXPECT_TRUE(state.fault().empty());  // drift without an IMU is no knock
}

TEST(CalibrationState, ADriftCheckOfACalibrationNoLongerInUseIsDropped)
{
  CalibrationState state = calibrated();
  const ImuInput::State imu = freshImu(state.current().plane.normal);
  const CalibrationState::DriftCheck check = state.driftCheckDue(ros::Time(100.0), imu);
  ASSERT_TRUE(check.due);
  EXPECT_TRUE(check.imu_fresh);
  state.driftCheckBegun(ros::Time(100.0));
  const DriftReport knocked = checkDrift(check.plane, floorCloud(55.0), check.params);
  state.use(state.current(), "/tmp/calibration.yaml");  // loaded meanwhile
  EXPECT_FALSE(state.driftChecked(check, knocked));
  EXPECT_FALSE(snapshotOf(state).drift.ok);  // the new calibration's drift is not yet known
  // Two checks of the calibration in use, each taken at its time: the knock.
  const CalibrationState::DriftCheck first = state.driftCheckDue(ros::Time(100.2), imu);
  ASSERT_TRUE(first.due);
  state.driftCheckBegun(ros::Time(100.2));
  EXPECT_FALSE(state.driftChecked(first, knocked));
  const CalibrationState::DriftCheck second = state.driftCheckDue(ros::Time(100.35), imu);
  ASSERT_TRUE(second.due);
  state.driftCheckBegun(ros::Time(100.35));
  EXPECT_TRUE(state.driftChecked(second, knocked));
  EXPECT_NE(state.fault().find("; recalibrate (~calibrate)"), std::string::npos) << state.fault();
}
}  // namespace
}  // namespace floor_features
