// The classifier nodelet's input bookkeeping, apart from the nodelet: which frames count and which are refused (and
// why), whether a refusal is the normal start-up wait (no camera_info, no calibration yet) or a fault, when the input
// has gone stale, and what the diagnostics' summary says. The nodelet converts, classifies, logs and publishes; the
// decisions are here and tested without a master (test/ros/classifier_input_state_test.cpp). The rostests read the
// texts (test/rostest/bad_input.cpp).
#pragma once

#include "floor_features/common/robot_tilt.h"

#include <ros/time.h>
#include <std_msgs/Header.h>

#include <cstdint>
#include <string>

namespace floor_features
{
/// Not thread-safe: the nodelet holds it under its frame lock.
class ClassifierInputState
{
public:
  /// Which start-up wait a refused frame shows (kNone: a fault, said as an error).
  enum class Wait
  {
    kNone,
    kCameraInfo,   ///< the first camera_info is not in yet
    kCalibration,  ///< the calibration's first transform is not in yet
  };

  /// The diagnostics' summary: a diagnostic_msgs::DiagnosticStatus level and its message.
  struct Summary
  {
    std::uint8_t level = 0;
    std::string message;
  };

  /// The counters the diagnostics show.
  struct Counts
  {
    unsigned long received = 0, classified = 0, refused = 0;
    unsigned long dropped = 0;  ///< sequence gaps
    unsigned long stale_events = 0;
  };

  /// Counts the frame and checks its time stamp against `now` (ROS time) and `max_age_s` (~stale_timeout);
  /// `wall_now` is when it arrived, for becameStale(). Empty when the stamp is usable, else why the frame is refused.
  /// A frame is evidence of the floor *now* only if its stamp says so: an old frame (a stuck driver, a slow link),
  /// one from the future (clock skew) or one older than its predecessor (a reordered or replayed stream, a clock
  /// reset) is refused. After a backward jump the next frame counts again, so a looping bag or a reset clock costs
  /// one frame, not the stream.
  std::string countFrame(const std_msgs::Header& header, const ros::Time& now, const ros::WallTime& wall_now,
                         double max_age_s);

  /// The frame has no usable camera_info: `none_received` is the normal start-up, else the latest was refused.
  void cameraInfoMissing(bool none_received) { waiting_for_camera_info_ = none_received; }
  /// The calibration's transform was found for a frame.
  void transformFound() { had_transform_ = true; }
  /// Whether it was ever found: before, no calibration is in use and none is on its way for a frame to wait for.
  bool hadTransform() const { return had_transform_; }
  /// No transform for a frame: before any was seen, the start-up wait for the calibration; after, a fault.
  void transformMissing()
  {
    if (!had_transform_)
      waiting_for_calibration_ = true;
  }

  /// The frame is refused (`why`, for the diagnostics): counted, and which start-up wait it shows, if any.
  Wait refuse(const std::string& why);
  /// The frame was classified; `no_known_cell`: every cell of it came out unknown (the map is blind).
  void classified(bool no_known_cell);

  /// A camera that stops must not leave an old map looking fresh: true once, when no frame came for `timeout_s`
  /// of wall time (`since_s`: how long) while someone subscribes; the next frame ends it.
  bool becameStale(const ros::WallTime& wall_now, double timeout_s, bool any_subscriber, double& since_s);

  /// The summary: the last refusal, the robot on a cross slope beyond `max_cross_slope_rad` (`tilt`: the robot's tilt
  /// against gravity, null without one), stale input, a blind map, a lost IMU, idle or classifying.
  Summary summary(const RobotTilt* tilt, double max_cross_slope_rad, bool imu_lost, bool any_subscriber) const;

  const Counts& counts() const { return counts_; }
  /// Frames classified since the last call (the diagnostics' rate, called once a second).
  unsigned long classifiedSinceLastCall();
  const std::string& lastError() const { return last_error_; }
  bool stale() const { return stale_; }

private:
  Counts counts_;
  unsigned long classified_at_last_call_ = 0;
  std::uint32_t last_seq_ = 0;
  ros::Time last_stamp_;
  ros::WallTime last_frame_wall_;
  std::string last_error_;
  bool stale_ = false;
  bool no_known_cell_ = false;  // the last classified frame gave all cells unknown
  // Start-up: no camera_info yet, no calibration yet (once a transform was seen, losing it is a fault: ERROR).
  bool had_transform_ = false;
  bool waiting_for_calibration_ = false;
  bool waiting_for_camera_info_ = false;
};

}  // namespace floor_features
