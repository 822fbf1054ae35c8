// The calibration nodelet's state, apart from the nodelet: collecting frames, solving, the result accepted or refused,
// the calibration in use (loaded from a file or made live), whether to try again, the live floor's drift and the
// knock check. The nodelet converts the messages, logs, publishes the tf and ~plane and saves the file; what happens
// next is decided here, and tested without a master (test/ros/calibration_state_test.cpp).
#pragma once

#include "floor_features/calibration/calibration.h"
#include "floor_features/imu/gravity_estimator.h"
#include "floor_features/imu/knock_detector.h"
#include "floor_features/ros/calibration_diagnostics.h"
#include "floor_features/ros/imu_input.h"

#include <ros/time.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace floor_features
{
/// "pitch .. deg, roll .. deg, height .. m, rms .. mm, inliers .. %, .. frames": the calibration for people.
std::string describeCalibration(const CalibrationResult& result);

/// Not thread-safe: the nodelet holds it under its lock.
class CalibrationState
{
public:
  /// The nodelet's parameters that decide when to calibrate and check.
  struct Policy
  {
    bool auto_calibrate = true;         ///< calibrate at start-up without a saved calibration, and keep trying
    bool auto_recalibrate = false;      ///< a knocked camera starts a new calibration
    double drift_check_period_s = 5.0;  ///< without a fresh IMU, the live floor is compared this often [s]
  };

  /// What one frame did to the calibration being collected.
  struct Collected
  {
    bool unusable = false;  ///< the calibrator refused the frame (`why`); counted as rejected
    std::string why;
    bool ready = false;  ///< the frames (and the IMU) are in: finish() next
  };

  /// A ~calibrate call: what it waits for.
  struct Request
  {
    int completed_before = 0;
    int frames_wanted = 0;
  };

  /// ~calibrate's answer.
  struct Answer
  {
    bool success = false;
    std::string message;
  };

  void setPolicy(const Policy& policy) { policy_ = policy; }
  const Policy& policy() const { return policy_; }
  /// Validated parameters (dynamic_reconfigure): for the next calibration, the frames it takes, the drift limits
  /// (the angle's is the knock check's too).
  void setParams(const CalibrationParams& params, int frames_wanted, double drift_warn_angle_rad,
                 double drift_warn_height_m);

  /// The saved calibration cannot be used (`error`): the diagnostics say so.
  void fileRefused(const std::string& error) { last_refusal_ = "calibration file: " + error; }
  /// Whether to calibrate from the first frames at start-up (none loaded, and auto_calibrate or ignore_saved).
  bool calibrateAtStart(bool ignore_saved) const { return !calibrated_ && (policy_.auto_calibrate || ignore_saved); }

  /// Begins a calibration. A floor far from the calibration in use (saved or live) is refused, saying so: the camera
  /// was moved (start with ignore_saved, or raise max_height_change), or what it sees is not the floor.
  void startCollecting();
  /// Uses `result` from `source` ("live", or the file it was loaded from): the drift, the fault and the knock check
  /// start over, and its transform is to be published (needsTransform()).
  void use(const CalibrationResult& result, const std::string& source);

  /// A frame the nodelet could not convert (`why`) / one it could: the diagnostics' bad input.
  void inputRefused(const std::string& why);
  void inputGood() { last_input_error_.clear(); }

  /// While collecting: adds the frame and the IMU's state at it. The frames are in but the IMU has only just begun
  /// (its rest window is not full): not ready, waiting for it to tell rest (half a second at most) rather than
  /// calibrate without gravity.
  Collected collect(const OrganizedCloud& cloud, const GravityCollector::Frame& imu);
  /// Solves with the frames collected (and gravity from the IMU when the robot stood still through them), `stamp_s`
  /// the last frame's. Accepted: in use as "live". Refused: the previous one stays, and without any calibration
  /// (auto_calibrate) or after a knock (auto_recalibrate) collecting starts again, unless ~calibrate waits for it.
  const CalibrationResult& finish(double stamp_s);

  /// Not collecting, calibrated: compares the live floor with the calibration when due (with a fresh IMU often, as
  /// the knock check, else every drift_check_period_s). True when the camera was found knocked with this frame:
  /// fault() says why, and with auto_recalibrate collecting has begun.
  bool checkLiveFloor(const OrganizedCloud& cloud, const ros::Time& stamp, const ImuInput::State& imu);

  /// checkLiveFloor in two halves, for a check off the frame's thread: what it compares the live floor with, copied
  /// (the worker needs no lock while it runs), and which calibration in use it checks.
  struct DriftCheck
  {
    bool due = false;
    Plane plane;
    CalibrationParams params;
    bool imu_fresh = false;
    Eigen::Vector3d imu_up = Eigen::Vector3d::Zero();
    unsigned long calibration = 0;  ///< the calibration in use when it began: a newer one makes its result stale
  };
  /// Whether a check is due at this frame (checkLiveFloor's timing), and what it needs. Nothing changes: only
  /// driftCheckBegun() counts it, so a check the worker could not take is due again at the next frame.
  DriftCheck driftCheckDue(const ros::Time& stamp, const ImuInput::State& imu) const;
  void driftCheckBegun(const ros::Time& stamp) { last_drift_check_ = stamp; }
  /// The check's result: true when the camera was found knocked (as checkLiveFloor). A result for a calibration no
  /// longer in use, or one that came while collecting, is dropped.
  bool driftChecked(const DriftCheck& check, const DriftReport& report);

  /// ~calibrate: starts collecting; the caller waits until answered() (or its timeout), then asks answer().
  Request beginRequest();
  bool answered(const Request& request) const { return completed_ != request.completed_before; }
  /// `finished`: the wait ended before the timeout (`timeout_s`).
  Answer answer(const Request& request, bool finished, double timeout_s);

  bool collecting() const { return collecting_; }
  bool calibrated() const { return calibrated_; }
  /// A calibration in use whose transform is not published yet (no camera frame yet, or its parent awaited).
  bool needsTransform() const { return calibrated_ && !transform_published_; }
  void transformPublished() { transform_published_ = true; }
  const CalibrationResult& current() const { return current_; }
  const std::string& source() const { return source_; }
  /// "Up" at the calibration in use (zero: none read).
  const Eigen::Vector3d& gravityUp() const { return gravity_up_cal_; }
  const std::string& fault() const { return fault_; }

  /// The diagnostics' part of the state (all but the time and the IMU).
  void fill(CalibrationSnapshot& snapshot) const;

private:
  /// What gravity now is compared with: "up" at the calibration, or its floor normal when it read none.
  Eigen::Vector3d gravityReference() const;
  bool checkKnock(const Eigen::Vector3d& up);

  Policy policy_;
  CalibrationParams params_;
  int frames_wanted_ = 10;
  double drift_warn_angle_rad_ = 0.035;
  double drift_warn_height_m_ = 0.02;

  bool collecting_ = false;  // else a calibration is in use (or none, and nobody asked)
  std::unique_ptr<FloorCalibrator> calibrator_;
  GravityCollector gravity_collector_;  // the calibration being collected
  bool calibrated_ = false;
  bool transform_published_ = false;
  bool service_waiting_ = false;  // ~calibrate waits for the calibration being collected
  int completed_ = 0;             // calibrations finished, accepted or refused
  CalibrationResult current_;
  CalibrationResult last_result_;
  std::string source_;
  std::string last_refusal_;
  std::string last_input_error_;
  unsigned long frames_rejected_ = 0;
  DriftReport drift_;
  ros::Time last_drift_check_;
  Eigen::Vector3d gravity_up_cal_ = Eigen::Vector3d::Zero();  // "up" at the calibration in use (zero: none)
  std::string gravity_note_;
  std::string fault_;  // a knocked camera; cleared by a new calibration
  KnockDetector knock_;
  unsigned long calibration_in_use_ = 0;  // counts use(): a drift check's result belongs to one calibration
};

}  // namespace floor_features
