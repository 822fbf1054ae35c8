// A small ray-casting depth camera for calibration tests: a level floor, axis-aligned boxes standing on it
// (boxes, chair-like blocks, walls), Kinect-v1-like noise and disparity quantisation. Independent of src/sim/.
#pragma once

#include "floor_features/common/plane.h"
#include "floor_features/common/types.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace floor_features
{
namespace test
{
/// An axis-aligned box in base_footprint [m] (x forward, y left, z up).
struct Box
{
  Eigen::Vector3d min;
  Eigen::Vector3d max;
};

struct SyntheticScene
{
  bool floor = true;       ///< the plane z = 0
  std::vector<Box> boxes;  ///< everything else
};

struct SyntheticCamera
{
  CameraIntrinsics intrinsics;  ///< defaults to a Kinect v1 VGA depth camera
  double height_m = 1.0;
  double pitch_rad = 0.9;
  double roll_rad = 0.0;
  SyntheticCamera();
  Plane floorPlane() const { return planeFromPose(height_m, pitch_rad, roll_rad); }
};

/// Kinect v1: sigma_z = 1.6e-3 z^2 [m] (Khoshelham & Elberink 2012), depth from disparity in 1/8 px steps.
struct SyntheticNoise
{
  double sigma_coeff_per_m = 1.6e-3;  ///< sigma_z = coeff * z^2 [m]
  bool quantise = true;
  double focal_baseline_px_m = 580.0 * 0.075;  ///< f [px] * baseline [m]
  double disparity_step_px = 0.125;
  double min_range_m = 0.5;  ///< no return nearer or farther
  double max_range_m = 5.0;
  std::uint32_t seed = 1;
};

/// Labels of what each pixel hit: -1 nothing, 0 floor, 1 + i box i.
struct SyntheticFrame
{
  OrganizedCloud cloud;
  std::vector<int> labels;
};

SyntheticFrame renderScene(const SyntheticCamera& camera, const SyntheticScene& scene, const SyntheticNoise& noise);

/// Fraction of the calibration ROI's valid pixels (columns 1/4..3/4, rows 1/4..1) that hit a box.
double clutterFraction(const SyntheticFrame& frame);

/// Where the centre of the ROI looks at the floor, in base_footprint [m].
Eigen::Vector2d roiCentreOnFloor(const SyntheticCamera& camera);

/// Angle between two plane normals [rad].
double normalAngle(const Plane& a, const Plane& b);

}  // namespace test
}  // namespace floor_features
