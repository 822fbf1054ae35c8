// The classifier nodelet's input bookkeeping (classifier_input_state.h): which frames count or are refused and why,
// the start-up waits, staleness, the diagnostics' summary. No master needed: the clocks are passed in.
#include "floor_features/ros/classifier_input_state.h"

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace floor_features
{
namespace
{
using diagnostic_msgs::DiagnosticStatus;
constexpr double kTimeout = 0.5;  // ~stale_timeout [s]

std_msgs::Header header(std::uint32_t seq, double stamp_s)
{
  std_msgs::Header h;
  h.seq = seq;
  h.stamp = ros::Time(stamp_s);
  return h;
}

// A frame stamped `stamp_s`, arriving at ROS time `now_s` and wall time `wall_s`.
std::string frame(ClassifierInputState& state, std::uint32_t seq, double stamp_s, double now_s, double wall_s = 1.0)
{
  return state.countFrame(header(seq, stamp_s), ros::Time(now_s), ros::WallTime(wall_s), kTimeout);
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

TEST(ClassifierInputState, FreshFramesAreAdmittedAndCounted)
{
  ClassifierInputState state;
  EXPECT_EQ(frame(state, 1, 100.0, 100.1), "");
  EXPECT_EQ(frame(state, 2, 100.1, 100.2), "");
  EXPECT_EQ(state.counts().received, 2u);
  EXPECT_EQ(state.counts().dropped, 0u);
}

TEST(ClassifierInputState, SequenceGapsCountAsDropped)
{
  ClassifierInputState state;
  frame(state, 5, 100.0, 100.0);  // the first frame's sequence number is no gap
  frame(state, 9, 100.1, 100.1);
  EXPECT_EQ(state.counts().dropped, 3u);
  frame(state, 10, 100.2, 100.2);
  EXPECT_EQ(state.counts().dropped, 3u);
}

TEST(ClassifierInputState, StampsThatAreNotNowAreRefusedWithTheReason)
{
  ClassifierInputState state;
  EXPECT_EQ(frame(state, 1, 0.0, 100.0), "the frame has no time stamp");
  EXPECT_EQ(frame(state, 2, 98.0, 100.0), "the frame is 2.000 s old, more than ~stale_timeout 0.500 s");
  EXPECT_EQ(frame(state, 3, 102.0, 100.0), "the frame is stamped 2.000 s in the future (clock skew?)");
  EXPECT_EQ(state.counts().received, 3u);
}

TEST(ClassifierInputState, TimeGoingBackwardsCostsOneFrame)
{
  ClassifierInputState state;
  EXPECT_EQ(frame(state, 1, 100.0, 100.0), "");
  EXPECT_EQ(frame(state, 2, 99.9, 100.0), "time went backwards on the input (stamp 99.900 s after 100.000 s)");
  EXPECT_EQ(frame(state, 3, 100.0, 100.05), "");  // counts again after the jump
}

TEST(ClassifierInputState, NoCameraInfoYetIsTheStartUpWaitARefusedOneIsAFault)
{
  ClassifierInputState state;
  state.cameraInfoMissing(true);
  EXPECT_EQ(state.refuse("no camera_info on depth/camera_info yet"), ClassifierInputState::Wait::kCameraInfo);
  // The wait is said for the frame that shows it only.
  EXPECT_EQ(state.refuse("classification failed: x"), ClassifierInputState::Wait::kNone);
  state.cameraInfoMissing(false);
  EXPECT_EQ(state.refuse("camera_info refused"), ClassifierInputState::Wait::kNone);
  EXPECT_EQ(state.counts().refused, 3u);
  EXPECT_EQ(state.lastError(), "camera_info refused");
}

TEST(ClassifierInputState, NoTransformIsTheStartUpWaitUntilOneWasSeen)
{
  ClassifierInputState state;
  state.transformMissing();
  EXPECT_EQ(state.refuse("no transform"), ClassifierInputState::Wait::kCalibration);
  state.transformFound();
  state.transformMissing();  // lost after it was there: a fault
  EXPECT_EQ(state.refuse("no transform"), ClassifierInputState::Wait::kNone);
}

TEST(ClassifierInputState, AClassifiedFrameClearsTheLastError)
{
  ClassifierInputState state;
  frame(state, 1, 100.0, 100.0);
  state.refuse("bad depth frame: x");
  EXPECT_EQ(state.summary(nullptr, 0.1, false, true).level, DiagnosticStatus::ERROR);
  EXPECT_EQ(state.summary(nullptr, 0.1, false, true).message, "bad depth frame: x");
  state.classified(false);
  EXPECT_EQ(state.lastError(), "");
  EXPECT_EQ(state.counts().classified, 1u);
  EXPECT_EQ(state.summary(nullptr, 0.1, false, true).level, DiagnosticStatus::OK);
  EXPECT_EQ(state.summary(nullptr, 0.1, false, true).message, "classifying");
}

TEST(ClassifierInputState, StaleOnceAfterTheTimeoutWhileSubscribedUntilTheNextFrame)
{
  ClassifierInputState state;
  double since_s = -1.0;
  EXPECT_FALSE(state.becameStale(ros::WallTime(50.0), kTimeout, true, since_s));  // no frame yet
  frame(state, 1, 100.0, 100.0, 10.0);
  EXPECT_FALSE(state.becameStale(ros::WallTime(10.4), kTimeout, true, since_s));
  EXPECT_FALSE(state.becameStale(ros::WallTime(11.0), kTimeout, false, since_s));  // nobody listens
  EXPECT_TRUE(state.becameStale(ros::WallTime(11.0), kTimeout, true, since_s));
  EXPECT_DOUBLE_EQ(since_s, 1.0);
  EXPECT_TRUE(state.stale());
  EXPECT_FALSE(state.becameStale(ros::WallTime(12.0), kTimeout, true, since_s));  // said once
  EXPECT_EQ(state.counts().stale_events, 1u);
  EXPECT_EQ(state.summary(nullptr, 0.1, false, true).message, "stale input: all cells unknown");
  frame(state, 2, 100.1, 100.1, 12.5);
  EXPECT_FALSE(state.stale());
}

TEST(ClassifierInputState, SummaryInOrder)
{
  ClassifierInputState state;
  EXPECT_EQ(state.summary(nullptr, 0.1, false, false).message, "idle (no subscribers)");
  EXPECT_EQ(state.summary(nullptr, 0.1, false, true).message, "waiting for frames");
  EXPECT_EQ(state.summary(nullptr, 0.1, false, true).level, DiagnosticStatus::OK);
  frame(state, 1, 100.0, 100.0);
  state.classified(false);
  EXPECT_EQ(state.summary(nullptr, 0.1, true, true).level, DiagnosticStatus::WARN);
  EXPECT_EQ(state.summary(nullptr, 0.1, true, true).message,
            "IMU lost: classifying relative to the robot, not to gravity");
  state.classified(true);
  EXPECT_EQ(state.summary(nullptr, 0.1, true, true).message, "no cell of the last frame has data: all cells unknown");
  EXPECT_EQ(state.summary(nullptr, 0.1, true, true).level, DiagnosticStatus::WARN);

  RobotTilt tilt;
  tilt.roll_rad = -0.2;
  const ClassifierInputState::Summary slope = state.summary(&tilt, 0.1, false, true);
  EXPECT_EQ(slope.level, DiagnosticStatus::ERROR);
  EXPECT_TRUE(contains(slope.message, "the robot stands on a cross slope of 11.459")) << slope.message;
  EXPECT_TRUE(contains(slope.message, "beyond max_cross_slope 5.729")) << slope.message;
  tilt.roll_rad = 0.05;  // within the limit
  EXPECT_EQ(state.summary(&tilt, 0.1, false, true).level, DiagnosticStatus::WARN);

  tilt.roll_rad = 0.2;
  state.refuse("no transform");  // the last refusal comes first
  EXPECT_EQ(state.summary(&tilt, 0.1, false, true).message, "no transform");
}

TEST(ClassifierInputState, RateCountsTheFramesSinceTheLastCall)
{
  ClassifierInputState state;
  state.classified(false);
  state.classified(false);
  EXPECT_EQ(state.classifiedSinceLastCall(), 2u);
  EXPECT_EQ(state.classifiedSinceLastCall(), 0u);
  state.classified(false);
  EXPECT_EQ(state.classifiedSinceLastCall(), 1u);
}
}  // namespace
}  // namespace floor_features
