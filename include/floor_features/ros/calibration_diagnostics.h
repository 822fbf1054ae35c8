// The calibration nodelet's diagnostic status, apart from the nodelet: what it knows, copied under its lock into a
// plain snapshot, in; the status (level, message, keys) out. So which state says ERROR, WARN or OK is tested
// without a master (test/ros/calibration_diagnostics_test.cpp). The rostests read these messages and keys.
#pragma once

#include "floor_features/calibration/calibration.h"
#include "floor_features/ros/imu_input.h"

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <Eigen/Core>

#include <string>

namespace floor_features
{
struct CalibrationSnapshot
{
  bool calibrated = false;   ///< a calibration is in use (`current`)
  bool collecting = false;   ///< frames are being gathered for a new one
  int frames_collected = 0;  ///< while collecting: the frames in so far, of `frames_wanted`
  int frames_wanted = 0;
  std::string last_refusal;
  std::string fault;             ///< a knocked camera (empty: none)
  std::string last_input_error;  ///< the last frame refused, while no good frame came since (empty: none)
  DriftReport drift;             ///< the last live floor against `current`
  double drift_warn_angle_rad = 0.035;
  double drift_warn_height_m = 0.02;
  CalibrationResult current;
  std::string source;  ///< "live" or the file it was loaded from
  double now_s = 0.0;  ///< ROS time, for the calibration's age
  bool transform_published = false;
  unsigned long frames_rejected = 0;
  // The IMU.
  ImuInput::State imu;
  std::string imu_topic;
  std::string gravity_note;  ///< what the calibration in use made of gravity (empty: loaded, none read)
  /// "up" at the calibration in use, or its floor normal when it read none: what gravity now is compared with.
  Eigen::Vector3d gravity_reference = Eigen::Vector3d::Zero();
};

/// Fills `status`: summary (ERROR: not calibrated, a fault, bad input; WARN: drift beyond the limits, the last
/// calibration refused; else OK) and the values the calibration, its drift and the IMU give.
void diagnoseCalibration(const CalibrationSnapshot& snapshot, diagnostic_updater::DiagnosticStatusWrapper& status);

}  // namespace floor_features
