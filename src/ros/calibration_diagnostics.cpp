#include "floor_features/ros/calibration_diagnostics.h"

#include "floor_features/common/angles.h"

#include <diagnostic_msgs/DiagnosticStatus.h>

#include <cmath>

namespace floor_features
{
namespace
{

void summarize(const CalibrationSnapshot& s, diagnostic_updater::DiagnosticStatusWrapper& status)
{
  using diagnostic_msgs::DiagnosticStatus;
  if (!s.calibrated)
  {
    status.summary(DiagnosticStatus::ERROR,
                   s.collecting ? "calibrating" + (s.last_refusal.empty() ? std::string()
                                                                          : " (last refused: " + s.last_refusal + ")")
                                : "not calibrated" + (s.last_refusal.empty() ? std::string() : ": " + s.last_refusal));
  }
  else if (!s.fault.empty())
    status.summary(DiagnosticStatus::ERROR, s.fault);
  else if (!s.last_input_error.empty())
    status.summary(DiagnosticStatus::ERROR, s.last_input_error);
  else if (s.drift.ok && (std::abs(s.drift.angle_rad) > s.drift_warn_angle_rad ||
                          std::abs(s.drift.height_offset_m) > s.drift_warn_height_m))
    status.summary(DiagnosticStatus::WARN, "the live floor has drifted from the calibration");
  else if (!s.last_refusal.empty())
    status.summary(DiagnosticStatus::WARN,
                   "keeping the previous calibration; the last one was refused: " + s.last_refusal);
  else
    status.summary(DiagnosticStatus::OK, "calibrated");
}

void addImu(const CalibrationSnapshot& s, diagnostic_updater::DiagnosticStatusWrapper& status)
{
  const ImuInput::State& imu = s.imu;
  if (!imu.received)
  {
    status.add("imu", "none on " + s.imu_topic + (imu.last_error.empty() ? "" : " (" + imu.last_error + ")"));
    return;
  }
  status.add("imu", imu.fresh ? (imu.at_rest ? "at rest" : imu.not_at_rest) : imu.not_at_rest);
  status.add("imu frame", imu.frame_id);
  if (!imu.last_error.empty())
    status.add("imu last sample refused", imu.last_error);
  if (s.calibrated)
  {
    status.add("gravity in the calibration", s.gravity_note.empty() ? "not used (loaded)" : s.gravity_note);
    if (s.current.gravity_used)
      status.add("floor vs gravity [deg]", s.current.gravity_angle_rad * kRadToDeg);
    if (imu.fresh && !imu.up.isZero())
      status.add("gravity now vs calibration [deg]", angleBetweenVectors(imu.up, s.gravity_reference) * kRadToDeg);
  }
}
}  // namespace

void diagnoseCalibration(const CalibrationSnapshot& s, diagnostic_updater::DiagnosticStatusWrapper& status)
{
  summarize(s, status);
  if (s.calibrated)
  {
    const CalibrationResult& c = s.current;
    status.add("source", s.source);
    status.add("pitch [deg]", c.pitch_rad * kRadToDeg);
    status.add("roll [deg]", c.roll_rad * kRadToDeg);
    status.add("height [m]", c.height_m);
    status.add("rms [mm]", c.rms_m * 1000.0);
    status.add("inlier fraction", c.inlier_fraction);
    if (c.noise.measured)
      status.add("depth noise sigma_z [mm]", std::to_string(c.noise.a_m * 1000.0) + " + " +
                                                 std::to_string(c.noise.b_per_m * 1000.0) + " * z^2 [m]");
    if (c.noise.measured && c.noise.correlation_px > 0.0)
      status.add("depth noise correlation [px]", c.noise.correlation_px);
    status.add("age [s]", c.stamp_s > 0.0 ? s.now_s - c.stamp_s : -1.0);
    status.add("tf published", s.transform_published ? "yes" : "no (waiting for a frame and the camera's parent)");
  }
  if (s.drift.ok)
  {
    status.add("drift angle [deg]", s.drift.angle_rad * kRadToDeg);
    status.add("drift height [mm]", s.drift.height_offset_m * 1000.0);
    status.add("drift rms [mm]", s.drift.rms_m * 1000.0);
  }
  else if (!s.drift.reason.empty())
    status.add("drift", "not measured: " + s.drift.reason);
  // While collecting, how far: all in and still "calibrating" is the solve (or the IMU's rest window) under way.
  if (s.collecting)
    status.add("frames collected", std::to_string(s.frames_collected) + " of " + std::to_string(s.frames_wanted));
  status.add("frames rejected", s.frames_rejected);
  addImu(s, status);
}

}  // namespace floor_features
