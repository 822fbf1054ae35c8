// KnockDetector: a knocked camera told from a robot on a ramp.
#include "floor_features/imu/knock_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace floor_features
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

TEST(KnockDetector, AKnockSeenTwiceInARow)
{
  KnockDetector detector;
  // A robot IMU read through the calibration: a 3 deg knock moves the floor, not gravity.
  EXPECT_FALSE(detector.check(3.0 * kDeg, 0.1 * kDeg));
  EXPECT_TRUE(detector.check(3.0 * kDeg, 0.1 * kDeg));
  EXPECT_TRUE(detector.knocked());
  EXPECT_NE(detector.reason().find("camera knocked: the floor moved 3 deg"), std::string::npos) << detector.reason();
  // It stays knocked whatever the next checks say, until a new calibration.
  EXPECT_TRUE(detector.check(0.0, 0.0));
  detector.reset();
  EXPECT_FALSE(detector.knocked());
  EXPECT_TRUE(detector.reason().empty());
}

TEST(KnockDetector, AJoltIsNotAKnock)
{
  KnockDetector detector;
  EXPECT_FALSE(detector.check(3.0 * kDeg, 0.0));
  EXPECT_FALSE(detector.check(0.2 * kDeg, 0.0));  // the floor is back
  EXPECT_FALSE(detector.check(3.0 * kDeg, 0.0));
  EXPECT_FALSE(detector.knocked());
}

TEST(KnockDetector, ARobotOnARampIsNotAKnock)
{
  KnockDetector detector;
  // Standing on a 4 deg ramp: the floor under it has not moved in the camera's view, gravity has.
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(detector.check(0.3 * kDeg, 4.0 * kDeg));
  // Looking at a level landing from the ramp: both moved by the ramp's slope.
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(detector.check(4.0 * kDeg, 4.0 * kDeg));
  // The camera's own IMU turns with a knocked camera: a tilt, not a knock.
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(detector.check(3.0 * kDeg, 3.0 * kDeg));
}

TEST(KnockDetector, SmallDriftIsTheDriftCheckOnly)
{
  KnockDetector detector;
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(detector.check(1.5 * kDeg, 0.0));  // below the 2 deg drift warning
  EXPECT_FALSE(detector.check(std::nan(""), 0.0));
}

TEST(KnockDetector, ParametersSayWhatIsWrong)
{
  KnockDetectorParams params;
  EXPECT_EQ(params.validate(), "");
  params.confirmations = 0;
  params.max_gravity_share = 1.5;
  EXPECT_NE(params.validate().find("confirmations"), std::string::npos);
  EXPECT_NE(params.validate().find("max_gravity_share"), std::string::npos);
  EXPECT_THROW(KnockDetector { params }, std::invalid_argument);
  params = KnockDetectorParams();
  params.confirmations = 1;
  KnockDetector once(params);
  EXPECT_TRUE(once.check(3.0 * kDeg, 0.0));
}

}  // namespace
}  // namespace floor_features
