// Test support for the classifier: analytic height fields rendered into depth images by ray marching,
// so the classifier's tests do not depend on the scene simulator. Heights are in base_footprint [m].
#pragma once

#include "floor_features/classifier/classifier.h"
#include "floor_features/common/types.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>

namespace floor_features
{
namespace test
{
/// Surface height at (x, y) in base_footprint [m]; NaN = no surface (nothing returns).
using HeightField = std::function<double(double x_m, double y_m)>;

struct ClassifierCamera
{
  CameraIntrinsics intrinsics;  ///< default: Kinect v1 VGA
  double height_m = 1.0;
  double pitch_rad = 0.6981;  ///< 40 deg
  double roll_rad = 0.0;
  ClassifierCamera();
  Eigen::Isometry3d baseFromCamera() const;
};

/// Renders `surface` (whose heights stay below max_surface_m) as a 16-bit mm depth image. With
/// noise_per_m > 0 adds Gaussian depth noise sigma = noise_per_m * z^2 (seeded, reproducible).
DepthImage16 renderDepth(const ClassifierCamera& camera, const HeightField& surface, double max_surface_m,
                         double noise_per_m = 0.0, unsigned seed = 1);

/// A height map sampled at the grid's cell centres (NaN where the field is NaN).
Eigen::MatrixXf sampleHeightMap(const GridGeometry& grid, const HeightField& surface);

}  // namespace test
}  // namespace floor_features
