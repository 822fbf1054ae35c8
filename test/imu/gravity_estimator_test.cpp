// GravityEstimator: "up" from IMU samples, rest, a lost IMU.
#include "floor_features/imu/gravity_estimator.h"
#include "floor_features/common/angles.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <stdexcept>

namespace floor_features
{
namespace
{
constexpr double kG = 9.80665;
// A level camera: "up" is -y in the optical frame.
const Eigen::Vector3d kLevelUp(0.0, -1.0, 0.0);

ImuSample sample(double t, const Eigen::Vector3d& accel, const Eigen::Vector3d& rate = Eigen::Vector3d::Zero())
{
  ImuSample s;
  s.stamp_s = t;
  s.accel_optical = accel;
  s.rate_optical = rate;
  return s;
}

/// Feeds `seconds` of samples at `rate_hz` reading `up` (scaled to g) with white noise of `noise_m_s2` per axis.
void feed(GravityEstimator& estimator, double& t, double seconds, const Eigen::Vector3d& up, double noise_m_s2 = 0.0,
          double rate_hz = 200.0, unsigned seed = 1)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, noise_m_s2 > 0.0 ? noise_m_s2 : 1e-12);
  for (double end = t + seconds; t < end; t += 1.0 / rate_hz)
  {
    const Eigen::Vector3d reading = up.normalized() * kG + Eigen::Vector3d(noise(random), noise(random), noise(random));
    ASSERT_TRUE(estimator.add(sample(t, reading, Eigen::Vector3d(noise(random), 0.0, 0.0) * 0.01)));
  }
}

TEST(GravityEstimator, AtRestGivesUpWithinTheNoise)
{
  GravityEstimator estimator;
  double t = 100.0;
  EXPECT_FALSE(estimator.atRest(t));
  EXPECT_EQ(estimator.notAtRestReason(t), "no IMU sample");
  // A camera pitched 40 deg down: up = (0, -cos 40, -sin 40)... seen from the optical frame, up tilts toward -z.
  const Eigen::Vector3d up(0.0, -std::cos(0.698), -std::sin(0.698));
  feed(estimator, t, 1.0, up, 0.02);  // a MEMS accelerometer's noise
  EXPECT_TRUE(estimator.atRest(t)) << estimator.notAtRestReason(t);
  EXPECT_LT(angleBetweenVectors(estimator.restUp(), up), 0.001);
  EXPECT_LT(angleBetweenVectors(estimator.up(), up), 0.005);
  EXPECT_NEAR(estimator.restUp().norm(), 1.0, 1e-9);
}

TEST(GravityEstimator, PerSampleNoiseIsStillRest)
{
  // 0.2 deg of direction noise per sample (the simulator's IMU), 0.05 m/s^2 per axis: still at rest.
  GravityEstimator estimator;
  double t = 0.0;
  feed(estimator, t, 1.0, kLevelUp, 0.0349 * kG / std::sqrt(2.0) * 0.1);
  EXPECT_TRUE(estimator.atRest(t)) << estimator.notAtRestReason(t);
}

TEST(GravityEstimator, NotAtRestUntilTheWindowIsFull)
{
  GravityEstimator estimator;
  double t = 0.0;
  feed(estimator, t, 0.2, kLevelUp);
  EXPECT_FALSE(estimator.atRest(t));
  EXPECT_NE(estimator.notAtRestReason(t).find("not enough"), std::string::npos);
  EXPECT_TRUE(estimator.settling(t));
  feed(estimator, t, 0.4, kLevelUp);
  EXPECT_TRUE(estimator.atRest(t)) << estimator.notAtRestReason(t);
  EXPECT_FALSE(estimator.settling(t));
  EXPECT_FALSE(estimator.settling(t + 1.0));  // lost, not settling
}

TEST(GravityEstimator, TurningAcceleratingOrRockingIsNotRest)
{
  {
    GravityEstimator estimator;
    double t = 0.0;
    feed(estimator, t, 1.0, kLevelUp);
    // Turning on the spot at 0.3 rad/s about "up".
    ASSERT_TRUE(estimator.add(sample(t, kLevelUp * kG, Eigen::Vector3d(0.0, -0.3, 0.0))));
    EXPECT_FALSE(estimator.atRest(t));
    EXPECT_NE(estimator.notAtRestReason(t).find("turning"), std::string::npos) << estimator.notAtRestReason(t);
    // Half a second later the turn has left the window.
    feed(estimator, t, 0.6, kLevelUp);
    EXPECT_TRUE(estimator.atRest(t)) << estimator.notAtRestReason(t);
  }
  {
    GravityEstimator estimator;
    double t = 0.0;
    feed(estimator, t, 1.0, kLevelUp);
    // Braking at 1 m/s^2 along the optical axis (forward).
    ASSERT_TRUE(estimator.add(sample(t, kLevelUp * kG + Eigen::Vector3d(0.0, 0.0, -1.0))));
    EXPECT_FALSE(estimator.atRest(t));
  }
  {
    GravityEstimator estimator;
    double t = 0.0;
    feed(estimator, t, 1.0, kLevelUp);
    // Rocking: the direction sways +-2 deg at 2 Hz with |a| = g and no rate reading (an accelerometer-only IMU).
    for (double end = t + 0.5; t < end; t += 0.005)
    {
      ImuSample rocked =
          sample(t, Eigen::AngleAxisd(0.035 * std::sin(4.0 * M_PI * t), Eigen::Vector3d::UnitX()) * kLevelUp * kG);
      rocked.rate_known = false;
      ASSERT_TRUE(estimator.add(rocked));
    }
    EXPECT_FALSE(estimator.atRest(t));
    EXPECT_NE(estimator.notAtRestReason(t).find("wanders"), std::string::npos) << estimator.notAtRestReason(t);
  }
}

TEST(GravityEstimator, ALostImuIsNotFresh)
{
  GravityEstimator estimator;
  double t = 0.0;
  feed(estimator, t, 1.0, kLevelUp);
  EXPECT_TRUE(estimator.fresh(t));
  EXPECT_TRUE(estimator.fresh(t + 0.4));
  EXPECT_FALSE(estimator.fresh(t + 0.8));
  EXPECT_FALSE(estimator.atRest(t + 0.8));
  EXPECT_NE(estimator.notAtRestReason(t + 0.8).find("IMU lost"), std::string::npos);
  EXPECT_TRUE(estimator.received());
}

TEST(GravityEstimator, SmoothingFollowsATiltWithItsTimeConstant)
{
  GravityEstimatorParams params;
  params.smoothing_s = 0.2;
  GravityEstimator estimator(params);
  double t = 0.0;
  feed(estimator, t, 1.0, kLevelUp);
  // The robot rolls onto a 6 deg ramp: after one time constant ~63 % of the step, after five all of it.
  const Eigen::Vector3d tilted = Eigen::AngleAxisd(0.105, Eigen::Vector3d::UnitX()) * kLevelUp;
  feed(estimator, t, 0.2, tilted);
  EXPECT_NEAR(angleBetweenVectors(estimator.up(), kLevelUp), 0.63 * 0.105, 0.01);
  feed(estimator, t, 0.8, tilted);
  EXPECT_LT(angleBetweenVectors(estimator.up(), tilted), 0.002);
}

TEST(GravityEstimator, RefusesWhatIsNotGravity)
{
  GravityEstimator estimator;
  std::string why;
  EXPECT_FALSE(estimator.add(sample(0.0, Eigen::Vector3d(0.0, -1.0, 0.0)), &why));  // in g, not m/s^2
  EXPECT_NE(why.find("far from gravity"), std::string::npos) << why;
  EXPECT_FALSE(estimator.add(sample(0.0, Eigen::Vector3d(0.0, std::nan(""), 0.0)), &why));
  EXPECT_FALSE(estimator.received());
}

TEST(GravityEstimator, TimeGoingBackwardsStartsAgain)
{
  GravityEstimator estimator;
  double t = 10.0;
  feed(estimator, t, 1.0, kLevelUp);
  ASSERT_TRUE(estimator.atRest(t));
  double looped = 5.0;  // the bag loops
  feed(estimator, looped, 0.1, kLevelUp);
  EXPECT_FALSE(estimator.atRest(looped));
  feed(estimator, looped, 0.5, kLevelUp);
  EXPECT_TRUE(estimator.atRest(looped)) << estimator.notAtRestReason(looped);
}

TEST(GravityEstimatorParams, ValidateSaysWhat)
{
  GravityEstimatorParams params;
  EXPECT_EQ(params.validate(), "");
  params.rest_window_s = 0.0;
  params.imu_timeout_s = -1.0;
  const std::string why = params.validate();
  EXPECT_NE(why.find("rest_window_s"), std::string::npos);
  EXPECT_NE(why.find("imu_timeout_s"), std::string::npos);
  EXPECT_THROW(GravityEstimator { params }, std::invalid_argument);
}

}  // namespace
}  // namespace floor_features

namespace floor_features
{
namespace
{
GravityCollector::Frame restFrame(const Eigen::Vector3d& up)
{
  GravityCollector::Frame frame;
  frame.received = true;
  frame.at_rest = true;
  frame.rest_up = up;
  return frame;
}

GravityCollector::Frame settlingFrame()
{
  GravityCollector::Frame frame;
  frame.received = true;
  frame.settling = true;
  frame.not_at_rest = "not enough IMU samples yet to tell rest";
  return frame;
}

TEST(GravityCollector, AtRestThroughTheFramesGivesTheMeanUp)
{
  GravityCollector collector;
  EXPECT_EQ(collector.note(), "no IMU");
  const Eigen::Vector3d a(0.0, -0.766, -0.643), b = Eigen::AngleAxisd(0.002, Eigen::Vector3d::UnitX()) * a;
  collector.add(settlingFrame());  // the IMU's first half second: no motion
  EXPECT_TRUE(collector.waiting());
  collector.add(restFrame(a));
  collector.add(restFrame(b));
  EXPECT_FALSE(collector.waiting());
  EXPECT_LT((collector.up() - (a + b).normalized()).norm(), 1e-12);
  EXPECT_EQ(collector.note(), "used: pitch and roll from gravity");
  collector.reset();
  EXPECT_TRUE(collector.up().isZero());
}

TEST(GravityCollector, MovingOnceOrOnTheRobotGivesNone)
{
  GravityCollector moved;
  moved.add(restFrame(kLevelUp));
  GravityCollector::Frame turning;
  turning.received = true;
  turning.not_at_rest = "moving: turning at 0.3 rad/s";
  moved.add(turning);
  moved.add(restFrame(kLevelUp));
  EXPECT_TRUE(moved.up().isZero());
  EXPECT_EQ(moved.note(), "not used: moving: turning at 0.3 rad/s");

  GravityCollector robot;
  GravityCollector::Frame frame = restFrame(kLevelUp);
  frame.on_camera = false;
  frame.frame_id = "imu_link";
  robot.add(frame);
  EXPECT_TRUE(robot.up().isZero());
  EXPECT_NE(robot.note().find("imu_link) is on the robot"), std::string::npos) << robot.note();
  EXPECT_FALSE(robot.waiting());

  GravityCollector still_settling;
  still_settling.add(restFrame(kLevelUp));
  still_settling.add(settlingFrame());  // e.g. the bag looped: not at rest at the last frame
  EXPECT_TRUE(still_settling.up().isZero());
  EXPECT_EQ(still_settling.note(), "not used: the IMU was not at rest at the last frame");
}

}  // namespace
}  // namespace floor_features
