// MapperInputHealth: when the mapper's input degrades (no grid, no odometry, a faulted calibration), what it says and
// what it forgets, without a master.
#include "floor_features/mapper/input_health.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace floor_features
{
namespace
{
using Forget = MapperInputHealth::Forget;
using Level = MapperInputHealth::Level;

bool says(const MapperInputHealth::Verdict& v, const std::string& text)
{
  return v.reason.find(text) != std::string::npos;
}

/// Grids and transforms at 10 Hz up to `until_s`.
void feed(MapperInputHealth& health, double from_s, double until_s)
{
  for (double t = from_s; t <= until_s + 1e-9; t += 0.1)
  {
    health.transformFound(t);
    health.gridFused(t);
  }
}

TEST(MapperInputHealthParams, DefaultsAreValidAndBadOnesSayWhy)
{
  EXPECT_EQ(MapperInputHealthParams().validate(), "");
  MapperInputHealthParams p;
  p.stale_s = 0.0;
  p.tf_lost_s = -1.0;
  p.forget_radius_m = -2.0;
  const std::string why = p.validate();
  EXPECT_NE(why.find("stale_s"), std::string::npos) << why;
  EXPECT_NE(why.find("tf_lost_s"), std::string::npos) << why;
  EXPECT_NE(why.find("forget_radius_m"), std::string::npos) << why;
  EXPECT_THROW(MapperInputHealth { p }, std::invalid_argument);
}

TEST(MapperInputHealth, WaitingForTheFirstInputIsNotDegraded)
{
  MapperInputHealth health;
  const MapperInputHealth::Verdict v = health.check(100.0);
  EXPECT_FALSE(v.degraded);
  EXPECT_EQ(v.level, Level::kOk);
  EXPECT_EQ(v.forget, Forget::kNothing);
  EXPECT_EQ(v.reason, "");
}

TEST(MapperInputHealth, FreshInputIsOk)
{
  MapperInputHealth health;
  feed(health, 0.0, 2.0);
  const MapperInputHealth::Verdict v = health.check(2.4);
  EXPECT_FALSE(v.degraded) << v.reason;
  EXPECT_EQ(v.forget, Forget::kNothing);
}

TEST(MapperInputHealth, NoGridForStaleSecondsForgetsNearTheRobotThenRecovers)
{
  MapperInputHealth health;  // stale after 0.5 s, forget within 3 m
  feed(health, 0.0, 2.0);
  for (double t = 2.1; t <= 3.0; t += 0.1)
    health.transformFound(t);  // odometry goes on, the grids stopped
  EXPECT_FALSE(health.check(2.45).degraded) << "within 0.5 s";
  const MapperInputHealth::Verdict v = health.check(2.8);
  EXPECT_TRUE(v.degraded);
  EXPECT_EQ(v.level, Level::kWarn);
  EXPECT_EQ(v.forget, Forget::kNearRobot);
  EXPECT_DOUBLE_EQ(v.forget_radius_m, 3.0);
  EXPECT_TRUE(says(v, "no grid for 0.8 s")) << v.reason;
  EXPECT_TRUE(says(v, "within 3.0 m unknown")) << v.reason;
  health.gridFused(3.0);
  EXPECT_FALSE(health.check(3.05).degraded) << "input back: fresh";
}

TEST(MapperInputHealth, LostTransformForgetsEverythingAndNamesIt)
{
  MapperInputHealth health;
  health.setTransformName("tf odom -> base_footprint");
  feed(health, 0.0, 2.0);
  // Grids keep coming but are not fused without the transform: the transform is the cause, said first.
  const MapperInputHealth::Verdict v = health.check(2.7);
  EXPECT_TRUE(v.degraded);
  EXPECT_EQ(v.level, Level::kError);
  EXPECT_EQ(v.forget, Forget::kAll);
  EXPECT_TRUE(says(v, "tf odom -> base_footprint lost for 0.7 s")) << v.reason;
  health.transformFound(2.8);
  const MapperInputHealth::Verdict stale = health.check(2.8);
  EXPECT_TRUE(stale.degraded) << "the transform is back, the next grid is not fused yet";
  EXPECT_EQ(stale.level, Level::kWarn);
  health.gridFused(2.8);
  EXPECT_FALSE(health.check(2.85).degraded);
}

TEST(MapperInputHealth, OlderTransformsDoNotMoveTheLastGoodOneBack)
{
  MapperInputHealth health;
  feed(health, 0.0, 2.0);
  health.transformFound(1.0);  // a second camera's older grid
  EXPECT_FALSE(health.check(2.4).degraded);
}

TEST(MapperInputHealth, ACalibrationFaultForgetsAtOnceUntilItIsCleared)
{
  MapperInputHealthParams p;
  p.forget_radius_m = 2.0;
  MapperInputHealth health(p);
  feed(health, 0.0, 2.0);
  health.calibrationFault("/camera/floor_calibration/plane",
                          "camera knocked: the floor moved 5 deg from the calibration while gravity moved 0.1 deg");
  const MapperInputHealth::Verdict v = health.check(2.0);
  EXPECT_TRUE(v.degraded);
  EXPECT_EQ(v.level, Level::kError);
  EXPECT_EQ(v.forget, Forget::kNearRobot);
  EXPECT_DOUBLE_EQ(v.forget_radius_m, 2.0);
  EXPECT_TRUE(says(v, "calibration /camera/floor_calibration/plane: camera knocked")) << v.reason;
  EXPECT_TRUE(says(v, "within 2.0 m unknown")) << v.reason;
  // A fault outranks stale input: it is the cause.
  EXPECT_TRUE(says(health.check(5.0), "camera knocked")) << health.check(5.0).reason;

  // Another camera's calibration that holds does not clear this one's fault; its own new calibration does.
  health.calibrationFault("/camera2/floor_calibration/plane", "");
  EXPECT_TRUE(health.check(2.0).degraded);
  health.calibrationFault("/camera/floor_calibration/plane", "");
  EXPECT_FALSE(health.check(2.0).degraded) << health.check(2.0).reason;
}

TEST(MapperInputHealth, ForgetRadiusZeroMeansTheWholeMap)
{
  MapperInputHealthParams p;
  p.forget_radius_m = 0.0;
  MapperInputHealth health(p);
  feed(health, 0.0, 1.0);
  health.transformFound(5.0);
  const MapperInputHealth::Verdict v = health.check(5.0);
  EXPECT_EQ(v.forget, Forget::kNearRobot);
  EXPECT_DOUBLE_EQ(v.forget_radius_m, 0.0);
  EXPECT_TRUE(says(v, "remembered floor unknown")) << v.reason;
  EXPECT_STREQ(levelName(v.level), "WARN");
}

}  // namespace
}  // namespace floor_features
