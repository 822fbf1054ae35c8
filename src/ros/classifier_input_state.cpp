// The classifier nodelet's input bookkeeping: see classifier_input_state.h.
#include "floor_features/ros/classifier_input_state.h"

#include <diagnostic_msgs/DiagnosticStatus.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace floor_features
{
std::string ClassifierInputState::countFrame(const std_msgs::Header& header, const ros::Time& now,
                                             const ros::WallTime& wall_now, double max_age_s)
{
  if (counts_.received > 0 && header.seq > last_seq_ + 1)
    counts_.dropped += header.seq - last_seq_ - 1;
  const bool backwards = counts_.received > 0 && header.stamp < last_stamp_;
  const ros::Time previous = last_stamp_;
  last_seq_ = header.seq;
  last_stamp_ = header.stamp;
  last_frame_wall_ = wall_now;
  ++counts_.received;
  stale_ = false;
  const double age_s = (now - header.stamp).toSec();
  std::ostringstream why;
  why << std::fixed << std::setprecision(3);
  if (header.stamp.isZero())
    why << "the frame has no time stamp";
  else if (backwards)
    why << "time went backwards on the input (stamp " << header.stamp.toSec() << " s after " << previous.toSec()
        << " s)";
  else if (age_s > max_age_s)
    why << "the frame is " << age_s << " s old, more than ~stale_timeout " << max_age_s << " s";
  else if (age_s < -max_age_s)
    why << "the frame is stamped " << -age_s << " s in the future (clock skew?)";
  return why.str();
}

ClassifierInputState::Wait ClassifierInputState::refuse(const std::string& why)
{
  const Wait wait = waiting_for_camera_info_                        ? Wait::kCameraInfo
                    : (waiting_for_calibration_ && !had_transform_) ? Wait::kCalibration
                                                                    : Wait::kNone;
  waiting_for_camera_info_ = false;
  waiting_for_calibration_ = false;
  last_error_ = why;
  ++counts_.refused;
  return wait;
}

void ClassifierInputState::classified(bool no_known_cell)
{
  no_known_cell_ = no_known_cell;
  last_error_.clear();
  ++counts_.classified;
}

bool ClassifierInputState::becameStale(const ros::WallTime& wall_now, double timeout_s, bool any_subscriber,
                                       double& since_s)
{
  if (counts_.received == 0 || stale_ || !any_subscriber)
    return false;
  since_s = (wall_now - last_frame_wall_).toSec();
  if (since_s < timeout_s)
    return false;
  stale_ = true;
  ++counts_.stale_events;
  return true;
}

ClassifierInputState::Summary ClassifierInputState::summary(const RobotTilt* tilt, double max_cross_slope_rad,
                                                            bool imu_lost, bool any_subscriber) const
{
  using diagnostic_msgs::DiagnosticStatus;
  const bool on_cross_slope = tilt && std::abs(tilt->roll_rad) > max_cross_slope_rad;
  Summary s;
  if (!last_error_.empty())
    s = { DiagnosticStatus::ERROR, last_error_ };
  else if (on_cross_slope)
    s = { DiagnosticStatus::ERROR,
          "the robot stands on a cross slope of " + std::to_string(std::abs(tilt->roll_rad) * 180.0 / M_PI) +
              " deg, beyond max_cross_slope " + std::to_string(max_cross_slope_rad * 180.0 / M_PI) + " deg" };
  else if (stale_)
    s = { DiagnosticStatus::ERROR, "stale input: all cells unknown" };
  else if (no_known_cell_)
    s = { DiagnosticStatus::WARN, "no cell of the last frame has data: all cells unknown" };
  else if (imu_lost)
    s = { DiagnosticStatus::WARN, "IMU lost: classifying relative to the robot, not to gravity" };
  else if (counts_.received == 0)
    s = { DiagnosticStatus::OK, any_subscriber ? "waiting for frames" : "idle (no subscribers)" };
  else
    s = { DiagnosticStatus::OK, "classifying" };
  return s;
}

unsigned long ClassifierInputState::classifiedSinceLastCall()
{
  const unsigned long since = counts_.classified - classified_at_last_call_;
  classified_at_last_call_ = counts_.classified;
  return since;
}

}  // namespace floor_features
