// The robot's tilt from gravity: an accelerometer's "up" now against "up" at calibration time gives the
// rotation from base_footprint to a gravity-level frame, so the classifier can measure slopes against gravity (a ramp
// under the robot is a ramp) and cross slopes across the robot's heading. ROS-free: the nodelets and floor_tool use
// it alike.
//
// Conventions (base_footprint, REP 103: x forward, y left, z up):
// - pitch_rad > 0: the robot's nose is up (base x points above the horizontal), so "up" leans toward +x in base;
// - roll_rad > 0: its left side is up (base y points above the horizontal), so "up" leans toward +y in base;
// - level_from_base = Ry(-pitch_rad) * Rx(roll_rad), i.e. REP 103's roll and minus its pitch, yaw 0: base x stays
//   in the level frame's x-z plane, so the heading is kept (the level frame's x is base x projected on the
//   horizontal), and its z is "up" now. No translation: the level frame shares base_footprint's origin.
// Classify against gravity with FloorClassifier::classify(..., base_from_camera, &tilt): the slopes, ramps and cross
// slopes are then measured in the level frame, while the grid and every height test stay in base_footprint (the
// robot's floor is what its reachability, steps and drops are relative to).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace floor_features
{
/// The robot's tilt against the calibration, from gravity. up_optical_now: "up" as an accelerometer reads it now
/// (reaction to gravity, optical frame, any scale, nonzero). up_optical_reference: "up" in the optical frame at
/// calibration time, or zero when the calibration had no gravity (then base z is taken as up at calibration).
struct RobotTilt
{
  double pitch_rad = 0.0;  ///< nose up positive (about base y)
  double roll_rad = 0.0;   ///< left side up positive (about base x)
  double angle_rad = 0.0;  ///< total
  Eigen::Isometry3d level_from_base =
      Eigen::Isometry3d::Identity();  ///< rotation about base_footprint's origin: base -> gravity-level frame (z = up
                                      ///< now), heading kept
};

/// The tilt as above. The reference, when given, is "up" as the same accelerometer read it with the robot on the
/// level floor it was calibrated on: the reading's fixed error (bias, a mount not quite in the optical frame) is then
/// taken off the reading now (to first order in the error). A calibration made with gravity has its plane normal to
/// that reading already, so its reference changes nothing. up_optical_now zero or not finite, or a reference that is
/// not finite: pitch, roll and angle are NaN and level_from_base the identity (no tilt known: classify as without).
RobotTilt robotTilt(const Eigen::Isometry3d& base_from_camera, const Eigen::Vector3d& up_optical_now,
                    const Eigen::Vector3d& up_optical_reference = Eigen::Vector3d::Zero());

}  // namespace floor_features
