// Angles, in one place: the unit conversions for human-facing text (degrees there, radians in code and messages),
// and the one formula for the angle between two directions, so every angle in the package is measured alike.
#pragma once

#include <Eigen/Core>

namespace floor_features
{
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kDegToRad = kPi / 180.0;

/// The same angle in (-pi, pi] [rad].
double wrapAngle(double angle_rad);

/// The angle between two nonzero vectors [rad], in [0, pi], whatever their lengths. atan2 of the cross and dot
/// products: accurate at small angles, where acos of the dot product is not (near 1, acos loses half the digits:
/// 1e-8 rad reads as 0 or 1.5e-8).
double angleBetweenVectors(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace floor_features
