// The floor plane and the camera pose it implies (README, Frames).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace floor_features
{
/// Plane n·p + d = 0 in the camera optical frame; |n| = 1, n points from the floor toward the camera,
/// so d is the camera height above the floor [m].
struct Plane
{
  Eigen::Vector3d normal { 0.0, -1.0, 0.0 };
  double d = 0.0;  ///< [m]

  /// Signed distance of a point above the plane [m] (positive on the camera's side).
  double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }

  /// Returns the plane flipped and normalized to the convention (n toward the camera, |n| = 1).
  /// Empty `error` when it could be done.
  static Plane fromCoefficients(double a, double b, double c, double d, std::string* error = nullptr);
};

/// Where the camera sits on the robot beyond what the floor tells (yaw is unobservable from the floor).
struct MountOffsets
{
  double camera_x_m = 0.0;      ///< optical centre ahead of base_footprint's origin [m]
  double camera_y_m = 0.0;      ///< optical centre left of base_footprint's origin [m]
  double camera_yaw_rad = 0.0;  ///< optical axis yaw relative to base_footprint's x axis [rad]
};

/// Pitch: angle of the optical axis below the horizontal [rad]. Roll: rotation about the optical axis [rad].
double pitchFromPlane(const Plane& plane);
double rollFromPlane(const Plane& plane);

/// The rigid transform that maps optical-frame points into base_footprint (z up, origin on the floor,
/// x = optical axis projected onto the floor, then the mount offsets). The rotation is the thesis's
/// chapter-4 matrix (yaw 0) expressed in these axes.
Eigen::Isometry3d baseFromCamera(const Plane& plane, const MountOffsets& offsets = MountOffsets());

/// The plane a camera would see at this height [m], pitch and roll [rad] (inverse of the above).
Plane planeFromPose(double height_m, double pitch_rad, double roll_rad);

}  // namespace floor_features
