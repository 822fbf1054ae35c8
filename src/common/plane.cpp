#include "floor_features/common/plane.h"

#include <cmath>
#include <sstream>

namespace floor_features
{
Plane Plane::fromCoefficients(double a, double b, double c, double d, std::string* error)
{
  Plane plane;
  const double norm = std::sqrt(a * a + b * b + c * c);
  if (!(std::isfinite(norm) && norm > 1e-12) || !std::isfinite(d))
  {
    if (error)
      *error = "plane coefficients must be finite with a non-zero normal";
    return plane;
  }
  // The camera (the origin) must be on the normal's side: n·0 + d = d > 0.
  const double sign = d < 0.0 ? -1.0 : 1.0;
  plane.normal = Eigen::Vector3d(a, b, c) * (sign / norm);
  plane.d = d * sign / norm;
  if (error)
    error->clear();
  return plane;
}

double pitchFromPlane(const Plane& plane)
{
  // The optical axis (0,0,1) has base-z component n.z; looking down means n.z < 0.
  return std::asin(std::max(-1.0, std::min(1.0, -plane.normal.z())));
}

double rollFromPlane(const Plane& plane)
{
  // With no roll the camera's x axis is horizontal (n.x = 0) and "up" is -y in the image.
  return std::atan2(plane.normal.x(), -plane.normal.y());
}

Eigen::Isometry3d baseFromCamera(const Plane& plane, const MountOffsets& offsets)
{
  const Eigen::Vector3d up = plane.normal.normalized();
  // Thesis ch. 4: rows of the rotation are the robot's axes in camera coordinates, yaw chosen 0.
  // Here yaw 0 means base x = the optical axis projected onto the floor.
  Eigen::Vector3d forward = Eigen::Vector3d::UnitZ() - up.z() * up;
  if (forward.norm() < 1e-9)  // camera looking straight down: fall back to image "up" (-y) as forward
    forward = -Eigen::Vector3d::UnitY() - (-up.y()) * up;
  forward.normalize();
  const Eigen::Vector3d left = up.cross(forward);

  Eigen::Matrix3d base_R_camera;
  base_R_camera.row(0) = forward.transpose();
  base_R_camera.row(1) = left.transpose();
  base_R_camera.row(2) = up.transpose();

  Eigen::Isometry3d camera_on_floor = Eigen::Isometry3d::Identity();
  camera_on_floor.linear() = base_R_camera;
  camera_on_floor.translation() = Eigen::Vector3d(0.0, 0.0, plane.d);

  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.linear() = Eigen::AngleAxisd(offsets.camera_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  mount.translation() = Eigen::Vector3d(offsets.camera_x_m, offsets.camera_y_m, 0.0);
  return mount * camera_on_floor;
}

Plane planeFromPose(double height_m, double pitch_rad, double roll_rad)
{
  // Start with a level camera looking along the floor: up = -y. Pitch down rotates about the camera x axis,
  // then roll about the optical axis.
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // up expressed in camera coordinates: for pitch p (looking down), up = (0, -cos p, -sin p);
  // roll r then turns it about the optical axis, so that rollFromPlane() returns r.
  const Eigen::Vector3d up = roll * pitch * Eigen::Vector3d(0.0, -1.0, 0.0);
  Plane plane;
  plane.normal = up.normalized();
  plane.d = height_m;
  return plane;
}

}  // namespace floor_features
