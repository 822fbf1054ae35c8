// The calibration nodelet's state: see calibration_state.h.
#include "floor_features/ros/calibration_state.h"

#include "floor_features/common/angles.h"

#include <sstream>

namespace floor_features
{
namespace
{
// With an IMU, the live floor is compared with the calibration this often [s]: with KnockDetector's two checks in
// a row, a knocked camera is found within 0.2 s and two frames (1 s is asked for); the check costs a plane
// refinement near the calibrated floor, a few ms, ten times a second.
constexpr double kKnockCheckS = 0.1;
}  // namespace

std::string describeCalibration(const CalibrationResult& r)
{
  std::ostringstream text;
  text.precision(4);
  text << "pitch " << r.pitch_rad * kRadToDeg << " deg, roll " << r.roll_rad * kRadToDeg << " deg, height "
       << r.height_m << " m, rms " << r.rms_m * 1000.0 << " mm, inliers " << r.inlier_fraction * 100.0 << " %, "
       << r.frames << " frames";
  return text.str();
}

void CalibrationState::setParams(const CalibrationParams& params, int frames_wanted, double drift_warn_angle_rad,
                                 double drift_warn_height_m)
{
  params_ = params;
  frames_wanted_ = frames_wanted;
  drift_warn_angle_rad_ = drift_warn_angle_rad;
  KnockDetectorParams knock;
  knock.min_floor_drift_rad = drift_warn_angle_rad_;
  if (knock.validate().empty())
    knock_.setParams(knock);
  drift_warn_height_m_ = drift_warn_height_m;
}

void CalibrationState::startCollecting()
{
  CalibrationParams params = params_;
  if (calibrated_)
    params.expected_height_m = current_.height_m;
  calibrator_.reset(new FloorCalibrator(params));
  gravity_collector_.reset();
  collecting_ = true;
}

void CalibrationState::use(const CalibrationResult& result, const std::string& source)
{
  current_ = result;
  source_ = source;
  calibrated_ = true;
  ++calibration_in_use_;
  transform_published_ = false;
  drift_ = DriftReport();
  fault_.clear();
  knock_.reset();
  if (source != "live")
    gravity_up_cal_.setZero();  // a loaded calibration carries no IMU reading: the floor's normal stands in
}

void CalibrationState::inputRefused(const std::string& why)
{
  last_input_error_ = why;
  ++frames_rejected_;
}

CalibrationState::Collected CalibrationState::collect(const OrganizedCloud& cloud, const GravityCollector::Frame& imu)
{
  Collected collected;
  const bool waiting_for_imu = gravity_collector_.waiting();
  if (calibrator_->frames() < frames_wanted_ && !calibrator_->addFrame(cloud, &collected.why))
  {
    collected.unusable = true;
    ++frames_rejected_;
  }
  gravity_collector_.add(imu);
  collected.ready = calibrator_->frames() >= frames_wanted_ && !waiting_for_imu;
  return collected;
}

const CalibrationResult& CalibrationState::finish(double stamp_s)
{
  const Eigen::Vector3d collected_up = gravity_collector_.up();
  if (!collected_up.isZero())
    calibrator_->setGravity(collected_up);
  gravity_note_ = gravity_collector_.note();
  CalibrationResult result = calibrator_->solve();
  result.stamp_s = stamp_s;
  collecting_ = false;
  if (result.ok)
  {
    gravity_up_cal_ = collected_up;
    last_refusal_.clear();
    use(result, "live");
  }
  else
  {
    last_refusal_ = result.reason;
    // At start-up without any calibration, keep trying: the floor may come into view. So after a knock with
    // auto_recalibrate, until the view is clean floor again.
    if (((!calibrated_ && policy_.auto_calibrate) || (!fault_.empty() && policy_.auto_recalibrate)) &&
        !service_waiting_)
      startCollecting();
  }
  last_result_ = result;
  ++completed_;
  return last_result_;
}

bool CalibrationState::checkLiveFloor(const OrganizedCloud& cloud, const ros::Time& stamp, const ImuInput::State& imu)
{
  const DriftCheck check = driftCheckDue(stamp, imu);
  if (!check.due)
    return false;
  driftCheckBegun(stamp);
  return driftChecked(check, checkDrift(check.plane, cloud, check.params));
}

CalibrationState::DriftCheck CalibrationState::driftCheckDue(const ros::Time& stamp, const ImuInput::State& imu) const
{
  DriftCheck check;
  if (!calibrated_ || collecting_)
    return check;
  // With a fresh IMU the drift check is the knock check, and runs often; without one, every few seconds.
  const double period_s = imu.fresh ? kKnockCheckS : policy_.drift_check_period_s;
  if (!last_drift_check_.isZero() && (stamp - last_drift_check_).toSec() < period_s)
    return check;
  check.due = true;
  check.plane = current_.plane;
  check.params = params_;
  check.imu_fresh = imu.fresh;
  check.imu_up = imu.up;
  check.calibration = calibration_in_use_;
  return check;
}

bool CalibrationState::driftChecked(const DriftCheck& check, const DriftReport& report)
{
  if (!check.due || check.calibration != calibration_in_use_ || collecting_)
    return false;
  drift_ = report;
  return check.imu_fresh && checkKnock(check.imu_up);
}

// A knocked camera (KnockDetector): the floor against the calibration, gravity against its reading then (the
// calibration's plane normal when it had none).
bool CalibrationState::checkKnock(const Eigen::Vector3d& up)
{
  if (!drift_.ok || up.isZero() || knock_.knocked())
    return false;
  const double gravity_move_rad = angleBetweenVectors(up, gravityReference());
  if (!knock_.check(drift_.angle_rad, gravity_move_rad))
    return false;
  fault_ = knock_.reason() + "; recalibrate (~calibrate)";
  if (policy_.auto_recalibrate)
    startCollecting();
  return true;
}

Eigen::Vector3d CalibrationState::gravityReference() const
{
  return gravity_up_cal_.isZero() ? current_.plane.normal : gravity_up_cal_;
}

CalibrationState::Request CalibrationState::beginRequest()
{
  startCollecting();
  service_waiting_ = true;
  Request request;
  request.completed_before = completed_;
  request.frames_wanted = frames_wanted_;
  return request;
}

CalibrationState::Answer CalibrationState::answer(const Request& request, bool finished, double timeout_s)
{
  service_waiting_ = false;
  Answer answer;
  if (!finished || !answered(request))
  {
    collecting_ = false;
    answer.success = false;
    answer.message = "no calibration: " + std::to_string(calibrator_->frames()) + " of " +
                     std::to_string(request.frames_wanted) + " frames arrived within " + std::to_string(timeout_s) +
                     " s" + (last_input_error_.empty() ? std::string() : " (" + last_input_error_ + ")");
    return answer;
  }
  answer.success = last_result_.ok;
  answer.message = last_result_.ok ? describeCalibration(last_result_) : "refused: " + last_result_.reason;
  return answer;
}

void CalibrationState::fill(CalibrationSnapshot& snapshot) const
{
  snapshot.calibrated = calibrated_;
  snapshot.collecting = collecting_;
  snapshot.frames_collected = collecting_ && calibrator_ ? calibrator_->frames() : 0;
  snapshot.frames_wanted = frames_wanted_;
  snapshot.last_refusal = last_refusal_;
  snapshot.fault = fault_;
  snapshot.last_input_error = last_input_error_;
  snapshot.drift = drift_;
  snapshot.drift_warn_angle_rad = drift_warn_angle_rad_;
  snapshot.drift_warn_height_m = drift_warn_height_m_;
  snapshot.current = current_;
  snapshot.source = source_;
  snapshot.transform_published = transform_published_;
  snapshot.frames_rejected = frames_rejected_;
  snapshot.gravity_note = gravity_note_;
  snapshot.gravity_reference = gravityReference();
}

}  // namespace floor_features
