// The calibration nodelet's diagnostic status (calibration_diagnostics.h): which state says ERROR, WARN or OK, and
// the keys the rostests and people read. No master needed.
#include "floor_features/ros/calibration_diagnostics.h"

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace floor_features
{
namespace
{
using diagnostic_msgs::DiagnosticStatus;
constexpr double kDeg = M_PI / 180.0;

diagnostic_updater::DiagnosticStatusWrapper diagnose(const CalibrationSnapshot& snapshot)
{
  diagnostic_updater::DiagnosticStatusWrapper status;
  diagnoseCalibration(snapshot, status);
  return status;
}

bool has(const DiagnosticStatus& status, const std::string& key)
{
  for (const diagnostic_msgs::KeyValue& kv : status.values)
    if (kv.key == key)
      return true;
  return false;
}

std::string value(const DiagnosticStatus& status, const std::string& key)
{
  for (const diagnostic_msgs::KeyValue& kv : status.values)
    if (kv.key == key)
      return kv.value;
  ADD_FAILURE() << "no key '" << key << "'";
  return std::string();
}

/// A calibration in use from a live calibration 10 s ago, tf published, nothing wrong.
CalibrationSnapshot calibrated()
{
  CalibrationSnapshot s;
  s.calibrated = true;
  s.source = "live";
  s.current.ok = true;
  s.current.pitch_rad = 40.0 * kDeg;
  s.current.height_m = 0.8;
  s.current.rms_m = 0.003;
  s.current.inlier_fraction = 0.9;
  s.current.stamp_s = 100.0;
  s.current.plane.normal = Eigen::Vector3d(0.0, -std::cos(40.0 * kDeg), -std::sin(40.0 * kDeg));
  s.current.plane.d = 0.8;
  s.now_s = 110.0;
  s.transform_published = true;
  s.imu_topic = "imu";
  return s;
}

TEST(CalibrationDiagnostics, NotCalibrated)
{
  CalibrationSnapshot s;
  s.imu_topic = "imu";
  auto status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(status.message, "not calibrated");
  EXPECT_FALSE(has(status, "source"));
  EXPECT_FALSE(has(status, "tf published"));
  EXPECT_EQ(value(status, "frames rejected"), "0");
  EXPECT_FALSE(has(status, "frames collected")) << "not collecting";
  s.last_refusal = "calibration file: no such file";
  status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(status.message, "not calibrated: calibration file: no such file");
}

TEST(CalibrationDiagnostics, CollectingAfterARefusal)
{
  CalibrationSnapshot s;
  s.collecting = true;
  s.frames_collected = 4;
  s.frames_wanted = 10;
  EXPECT_EQ(diagnose(s).message, "calibrating");
  EXPECT_EQ(value(diagnose(s), "frames collected"), "4 of 10");
  s.last_refusal = "rms 9 mm above 5 mm";
  const auto status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(status.message, "calibrating (last refused: rms 9 mm above 5 mm)");
  // A recalibration while one is in use: the one in use is still good.
  CalibrationSnapshot recalibrating = calibrated();
  recalibrating.collecting = true;
  EXPECT_EQ(diagnose(recalibrating).level, DiagnosticStatus::OK);
}

TEST(CalibrationDiagnostics, FaultBeforeInputErrorBeforeDrift)
{
  CalibrationSnapshot s = calibrated();
  s.fault = "camera knocked: the floor moved 3 deg; recalibrate (~calibrate)";
  s.last_input_error = "bad depth frame: encoding";
  s.drift.ok = true;
  s.drift.angle_rad = 3.0 * kDeg;
  auto status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(status.message, s.fault);
  s.fault.clear();
  status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(status.message, "bad depth frame: encoding");
}

TEST(CalibrationDiagnostics, DriftOverTheLimitWarns)
{
  CalibrationSnapshot s = calibrated();
  s.drift.ok = true;
  s.drift.angle_rad = 1.0 * kDeg;  // within the 2 deg default
  s.drift.height_offset_m = -0.005;
  s.drift.rms_m = 0.004;
  auto status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::OK);
  EXPECT_NEAR(std::stod(value(status, "drift angle [deg]")), 1.0, 1e-6);
  EXPECT_NEAR(std::stod(value(status, "drift height [mm]")), -5.0, 1e-6);
  EXPECT_NEAR(std::stod(value(status, "drift rms [mm]")), 4.0, 1e-6);
  s.drift.angle_rad = -3.0 * kDeg;  // beyond it, either way
  status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::WARN);
  EXPECT_EQ(status.message, "the live floor has drifted from the calibration");
  s.drift.angle_rad = 0.0;
  s.drift.height_offset_m = 0.03;  // beyond 2 cm
  EXPECT_EQ(diagnose(s).level, DiagnosticStatus::WARN);
  s.drift_warn_height_m = 0.05;
  EXPECT_EQ(diagnose(s).level, DiagnosticStatus::OK);
  // Not measured: no drift figures, the reason instead, and no warning.
  s.drift = DriftReport();
  s.drift.reason = "no trustworthy floor in the live frame";
  status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::OK);
  EXPECT_EQ(value(status, "drift"), "not measured: no trustworthy floor in the live frame");
  EXPECT_FALSE(has(status, "drift angle [deg]"));
}

TEST(CalibrationDiagnostics, KeepingThePreviousAfterARefusalWarns)
{
  CalibrationSnapshot s = calibrated();
  s.last_refusal = "too few floor points";
  const auto status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::WARN);
  EXPECT_EQ(status.message, "keeping the previous calibration; the last one was refused: too few floor points");
}

TEST(CalibrationDiagnostics, CalibratedIsOkWithItsFigures)
{
  CalibrationSnapshot s = calibrated();
  auto status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::OK);
  EXPECT_EQ(status.message, "calibrated");
  EXPECT_EQ(value(status, "source"), "live");
  EXPECT_NEAR(std::stod(value(status, "pitch [deg]")), 40.0, 1e-6);
  EXPECT_NEAR(std::stod(value(status, "height [m]")), 0.8, 1e-9);
  EXPECT_NEAR(std::stod(value(status, "rms [mm]")), 3.0, 1e-9);
  EXPECT_NEAR(std::stod(value(status, "age [s]")), 10.0, 1e-9);
  EXPECT_EQ(value(status, "tf published"), "yes");
  EXPECT_FALSE(has(status, "depth noise sigma_z [mm]"));
  EXPECT_FALSE(has(status, "drift"));
  s.current.stamp_s = 0.0;  // a file without a stamp
  s.current.noise.measured = true;
  s.transform_published = false;
  status = diagnose(s);
  EXPECT_EQ(value(status, "age [s]"), "-1");
  EXPECT_EQ(value(status, "tf published"), "no (waiting for a frame and the camera's parent)");
  EXPECT_TRUE(has(status, "depth noise sigma_z [mm]"));
}

TEST(CalibrationDiagnostics, NoImu)
{
  CalibrationSnapshot s = calibrated();
  auto status = diagnose(s);
  EXPECT_EQ(value(status, "imu"), "none on imu");
  EXPECT_FALSE(has(status, "imu frame"));
  EXPECT_FALSE(has(status, "gravity in the calibration"));
  s.imu.last_error = "no tf from imu_link to camera_depth_optical_frame";
  status = diagnose(s);
  EXPECT_EQ(value(status, "imu"), "none on imu (no tf from imu_link to camera_depth_optical_frame)");
}

TEST(CalibrationDiagnostics, ImuAtRest)
{
  CalibrationSnapshot s = calibrated();
  s.imu.received = true;
  s.imu.fresh = true;
  s.imu.at_rest = true;
  s.imu.frame_id = "base_imu";
  // Gravity now 1 deg off the calibration's reference.
  s.gravity_reference = Eigen::Vector3d::UnitZ();
  s.imu.up = Eigen::Vector3d(0.0, std::sin(1.0 * kDeg), std::cos(1.0 * kDeg));
  auto status = diagnose(s);
  EXPECT_EQ(status.level, DiagnosticStatus::OK);
  EXPECT_EQ(value(status, "imu"), "at rest");
  EXPECT_EQ(value(status, "imu frame"), "base_imu");
  EXPECT_FALSE(has(status, "imu last sample refused"));
  EXPECT_EQ(value(status, "gravity in the calibration"), "not used (loaded)");
  EXPECT_FALSE(has(status, "floor vs gravity [deg]"));
  EXPECT_NEAR(std::stod(value(status, "gravity now vs calibration [deg]")), 1.0, 1e-6);

  s.gravity_note = "used: at rest through the frames";
  s.current.gravity_used = true;
  s.current.gravity_angle_rad = 0.5 * kDeg;
  status = diagnose(s);
  EXPECT_EQ(value(status, "gravity in the calibration"), "used: at rest through the frames");
  EXPECT_NEAR(std::stod(value(status, "floor vs gravity [deg]")), 0.5, 1e-6);

  // Moving, then stale: why not at rest, and no comparison with a stale "up".
  s.imu.at_rest = false;
  s.imu.not_at_rest = "moving: turning at 0.3 rad/s (at rest below 0.05)";
  EXPECT_EQ(value(diagnose(s), "imu"), s.imu.not_at_rest);
  s.imu.fresh = false;
  s.imu.not_at_rest = "no IMU sample for 0.6 s";
  status = diagnose(s);
  EXPECT_EQ(value(status, "imu"), "no IMU sample for 0.6 s");
  EXPECT_FALSE(has(status, "gravity now vs calibration [deg]"));
  // Not calibrated: the IMU's own state only.
  s.calibrated = false;
  s.imu.last_error = "not gravity";
  status = diagnose(s);
  EXPECT_EQ(value(status, "imu last sample refused"), "not gravity");
  EXPECT_FALSE(has(status, "gravity in the calibration"));
}

}  // namespace
}  // namespace floor_features
