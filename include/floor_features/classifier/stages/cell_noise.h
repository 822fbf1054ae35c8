// The cells' noise, beyond the thesis: how far each cell's mean height can be trusted, from the sensor's depth
// noise (sensor_profile: sigma_z = a + b z^2 per pixel, steps of q z^2, correlated over c x c pixel patches) at
// the cell's range and height below the camera and its number of points. It decides the bump threshold of each
// cell (at least bump_noise_sigmas of that noise, so far sparse floor is not a bump) and which cells spread their
// points more than the sensor can (a cord covering part of a cell). Without a view or a noise model every cell
// keeps bump_gradient_m and a noise of 0. Every later noise test (residuals, block steps, regions, shadows, drop
// edges, confidence) reads `sigma_m`.
#pragma once

#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace floor_features
{
namespace classifier
{
struct CellNoise
{
  Eigen::MatrixXf bump_threshold_m;  ///< per-cell bump gradient threshold [m]
  Eigen::MatrixXf sigma_m;           ///< predicted noise of a cell's mean height [m] (0: no model)
  /// ... as it enters differences with the neighbouring cells (the gradient, the local step) [m]: sigma_m, less
  /// the part neighbours share where the sensor's noise is correlated over more pixels than lie between them
  /// (sigma_m sqrt(1 - rho), rho = 1 - d / c for neighbours d < c pixels apart in the image, the mean of the two
  /// axes). The confidence (whether a cell can be judged) and the one-cell-noise test read it; sigma_m where c is 1
  /// pixel. The bump threshold keeps sigma_m: a patch overrated (a calibration floor of more texture than the floor
  /// driven on) then hides small bumps, it never makes noise into bumps (which could cut a steep ramp into ramps).
  /// It does make the residual and raised-region obstacle tests, which read sigma_m, less sensitive (README,
  /// Limitations).
  Eigen::MatrixXf gradient_sigma_m;
  void allocate(GridShape shape, const ThesisParams& thesis);  ///< the only allocation
};

/// Writes `noise` for every cell and `spread_flags` (1: the cell's points spread beyond the sensor's noise by
/// more than bump_min_height_m / 2 at spread_noise_sigmas), from the height map's point sums and the filled
/// heights. `view` null: no noise model.
void predictCellNoise(GridShape g, const ClassifierParams& params, const ViewModel* view,
                      const std::vector<CellSums>& sums, const Eigen::MatrixXf& filled_m, CellNoise& noise,
                      std::vector<std::uint8_t>& spread_flags);

}  // namespace classifier
}  // namespace floor_features
