// Bump evidence at the sensor's own resolution. A cord thinner than a cell lifts the cell's mean by
// the part of the cell it covers only (a 12 mm cord on a 2 cm cell border: ~3 mm each side), below every cell
// test; but its pixels stand above the floor by nearly its height. So a pixel is raised when it stands above the
// floor under it (the floor-only mean of its cell) by pixel_bump_min_height_m (a 5 mm sill's pixels reach 10 mm
// less than 1 % of the time at 1.6 m; a 12 mm cord's top does), and by pixel_bump_sigmas of its predicted noise
// sigma_h (the sensor's depth noise and quantisation at its depth, seen vertically along its ray) beyond what the
// mean may be off by there (a slope's kink), or beyond the surface of a low plateau under it (the cell means opened
// by 3 x 3 cells: a sill's pixels are its noise; a cord, thinner than a cell, is opened away). Counted twice: a cord
// smeared along the rays over a few rows of cells lifts their means into a plateau, so the second count opens the
// means without the pixels the first found raised, where they are many. Far away a cord leaves one or two raised
// pixels in a cell, as the noise may; but it leaves them in a line of cells. So a floor or ramp cell with a raised
// pixel becomes a bump when the cells around it (its 3 x 3 neighbourhood, or a line of cells through it at any of
// kLineAngles angles) hold more raised samples (noise patches of c x c pixels) than the noise explains: at least
// kMinRaisedSamples, and a count the noise's Poisson scatter reaches with a chance below pixel_bump_false_rate. The
// noise's rate is measured on the frame itself per band of range, never below the normal tail: a sensor noisier than
// its profile asks for more, and so does one whose raised pixels come in clumps (measured per band too). Cells whose
// neighbourhood is dense with raised pixels (an object) are left out of both measures. Only floor and ramp become
// bump, never an obstacle: the test can hide no hazard. The same pixels extend an obstacle into the cells beside it
// whose means hide its pixels (markObstaclePixelCells): that only adds obstacles.
#pragma once

#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace floor_features
{
namespace classifier
{
/// The frame's pixels, for the stages that go back to them after the height map: per pixel its cell and height
/// (HeightMap::pixelCells(), pixelHeights()), and the depth image or the organized cloud (optical frame) they came
/// from. No pixels: the stage has nothing to do.
struct FramePixels
{
  const int* cells = nullptr;      ///< per pixel, v * width + u: its cell, -1 none
  const float* heights = nullptr;  ///< per pixel: its height in base_footprint [m]
  int count = 0;                   ///< pixels
  const DepthImageView* depth = nullptr;
  const OrganizedCloud* cloud = nullptr;
  double fx_px = 0.0;  ///< the focal length the sensor profile may scale with [px]
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();

  /// Pixel k's depth along the optical axis, from the depth image or the cloud [m] (NaN or 0: none).
  float depthM(int k) const
  {
    return cloud ? cloud->points[static_cast<std::size_t>(k)].z()
                 : depth->depthMetres(k / depth->width, k % depth->width);
  }
};

/// The noise of a pixel's height in base_footprint: the sensor's depth noise (sigma_z = a + b z^2) and quantisation
/// (steps of q z^2) at its depth, seen vertically along its ray. Real: float where every pixel may be judged, double
/// where a few are.
template <class Real>
struct PixelHeightNoise
{
  Real a_m, b_per_m;  ///< sigma_z = a + b z^2 [m]
  Real step2_per_m4;  ///< q^2 / 12: the quantisation's variance per z^4 [1/m^2]
  Real camera_z_m;    ///< the camera's height [m]

  static PixelHeightNoise of(const DepthNoiseModel& noise, double camera_z_m)
  {
    return { static_cast<Real>(noise.a_m), static_cast<Real>(noise.b_per_m),
             static_cast<Real>(noise.quantisation_per_m * noise.quantisation_per_m / 12.0),
             static_cast<Real>(camera_z_m) };
  }

  /// The variance of the depth at depth_m, its steps included [m^2].
  Real depthVariance(Real depth_m) const
  {
    const Real depth2 = depth_m * depth_m;
    const Real sigma_z = a_m + b_per_m * depth2;
    return sigma_z * sigma_z + step2_per_m4 * depth2 * depth2;
  }

  /// How much a point at height z_base_m seen at optical depth depth_m rises per metre of depth error: a depth error
  /// moves it along its ray.
  Real upPerDepth(Real z_base_m, Real depth_m) const { return (z_base_m - camera_z_m) / depth_m; }

  /// The variance of that point's height [m^2].
  Real variance(Real z_base_m, Real depth_m) const
  {
    const Real ray_vertical = upPerDepth(z_base_m, depth_m);
    return ray_vertical * ray_vertical * depthVariance(depth_m);
  }
};

/// Per cell, the pixels held against the floor under them.
struct PixelBumpCounts
{
  std::vector<std::uint16_t> seen;    ///< pixels of floor and ramp cells (their height map points)
  std::vector<std::uint16_t> raised;  ///< ... of them standing above the floor beyond their noise
  /// The cell's floor + the least height a pixel must stand above it [m], at cell + 1: 0 is no cell's (NaN), so a
  /// pixel's cell (-1: none) indexes it without a test.
  std::vector<float> raise_above_m;
  Eigen::MatrixXf reference_m;        ///< where a pixel's noise is measured from: floor + kink, or a plateau [m]
  Eigen::MatrixXf floor_reference_m;  ///< the cell's floor + the most its mean may round a kink by [m]
  Eigen::MatrixXf trimmed_m;          ///< the cell means without the pixels the first count found raised [m]
  Eigen::MatrixXf plateau_m;          ///< the means (then trimmed_m) opened by 3 x 3 cells: plateaus wider than 2 [m]
  std::vector<float> raised_sum_m;    ///< per cell, the first count's raised pixels' heights summed [m]
  std::vector<int> candidates;        ///< this frame's pixels above their cell's raise_above_m (v * width + u)
  std::vector<float> candidate_limit2_m2;  ///< per candidate, (pixel_bump_sigmas its height noise)^2 [m^2]
  Eigen::MatrixXf opening_scratch_m;
  std::vector<std::uint8_t> band;  ///< the cell's band of horizontal range from the camera (kRangeBandM each)
  float band_camera_x_m = 0.0f, band_camera_y_m = 0.0f;  ///< the camera's place `band` was computed for [m]
  std::vector<std::uint8_t> noise_only;  ///< 1: a seen cell whose raised pixels may be noise (they set the rates)
  /// Per floor, ramp or bump cell: the lowest floor-only mean among its 3 x 3 + bump_max_height_m (NaN: none) [m] ...
  std::vector<float> obstacle_base_m;
  std::vector<std::uint16_t> tall_pixels;  ///< ... and its pixels standing above that beyond their noise
  std::vector<int> grown;                  ///< scratch of markObstaclePixelCells
  std::vector<float> clump_ratios;         ///< scratch of markRaisedPixelCells (per touched cell)
  float patch_area_px = 1.0f;              ///< pixels per independent sample (the noise's c x c patch)
  bool counted = false;                    ///< false: no pixels or no noise model this frame
  void allocate(GridShape shape);          ///< the only allocation
};

/// Raised independent samples a cell's neighbourhood needs at the least, however quiet the noise: fewer could be
/// one noisy patch.
constexpr int kMinRaisedSamples = 3;
/// Pixels above a bump's height a cell must hold to be part of an obstacle (markObstaclePixelCells): one could be an
/// outlier.
constexpr int kMinObstaclePixels = 2;
/// The noise's own raised rate is measured per band of this much horizontal range [m], over this many bands.
constexpr float kRangeBandM = 0.5f;
constexpr int kRangeBands = 16;
/// A band's clumping of raised pixels is measured where they touch at least this many cells (else 1).
constexpr int kMinClumpCells = 20;
/// The line windows: this many cells long, at this many angles over 180 deg. A cord's evidence grows with the line's
/// length faster than the noise's (its count by the length, the noise's scatter by its root): 7 cells, not 5, reach
/// the far ends of 12 mm cords lying at 30-45 deg to the grid, and still raise no false bumps on plain floor or a sill.
constexpr int kLineCells = 7;
constexpr int kLineAngles = 16;

/// Counts, for every floor and ramp cell with a floor height in `floor_m` (the floor-only mean) and the cells'
/// means in `elevation_m`, its pixels and the raised ones; `slope_rad` bounds how far the mean may round a slope's kink
/// there, `point_count` (the height map's) gives the pixels. Pixels are filtered as the height map filters them (range,
/// max_height_m). The noise model is the sensor profile's (resolvePixelNoise); without one (or pixel_bump_sigmas 0)
/// nothing is counted. Also counts, for markObstaclePixelCells, each floor, ramp and bump cell's pixels above a bump's
/// height over the floor around it.
void countRaisedPixels(GridShape g, const ClassifierParams& params, const FramePixels& pixels,
                       const Eigen::MatrixXf& elevation_m, const Eigen::MatrixXf& floor_m,
                       const Eigen::MatrixXf& slope_rad, const Eigen::MatrixXf& point_count, const ClassMatrix& classes,
                       PixelBumpCounts& counts);

/// Floor and ramp cells with a raised pixel whose 3 x 3 neighbourhood or line of cells holds more raised samples
/// than the noise explains (its rate and clumping measured on the frame per range band) become bump.
void markRaisedPixelCells(GridShape g, const BumpTestParams& params, PixelBumpCounts& counts, ClassMatrix& classes);
/// Obstacles taller than a bump that cell means hide: a floor, ramp or bump cell holding kMinObstaclePixels pixels
/// above the lowest floor-only mean among its 3 x 3 cells by bump_max_height_m and pixel_bump_sigmas of their noise
/// (countRaisedPixels counts them) is an obstacle when an obstacle is among its 3 x 3 cells or it is a thin object's
/// (HazardCode::kThinObject: its gradient an obstacle's, its step a bump's), and so, from it, are such cells around it.
/// Nothing when countRaisedPixels counted nothing.
void markObstaclePixelCells(GridShape g, PixelBumpCounts& counts, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes);

}  // namespace classifier
}  // namespace floor_features
