// The depth noise model every part shares: the calibration measures it, the classifier predicts with it, the
// ~plane message and the calibration file carry it, the simulator renders with one.
#pragma once

#include <cstddef>

namespace floor_features
{
/// A depth camera's noise along the optical axis, measured from the floor's residuals during calibration:
/// sigma_z(z) = a + b·z² [m] (structured light and active stereo: b dominates; time of flight: a dominates).
struct DepthNoiseModel
{
  double a_m = 0.0;                 ///< range-independent part [m]
  double b_per_m = 1.6e-3;          ///< range-squared part [1/m] (Kinect v1: 1.6e-3, the default for files without it)
  double quantisation_per_m = 0.0;  ///< depth step = q·z² where the disparity steps are visible, else 0 [1/m]
  bool measured = false;            ///< false: the Kinect v1 default above
  double min_range_m = 0.0;         ///< ranges of the floor points it was fitted on [m]
  double max_range_m = 0.0;
  std::size_t samples = 0;  ///< floor points it was fitted on
  /// Edge of the image patch over which the depth errors are correlated [px], measured on the floor from the errors
  /// of horizontally and vertically neighbouring pixels: c = 1 / (1 - rho(1 px)) (patches of c pixels sharing their
  /// noise correlate neighbours by 1 - 1 / c; independent pixels give 1; at most kMaxCorrelationPx). 0: not measured
  /// (files without it). The classifier's `measured` profile reads it as its noise patch.
  double correlation_px = 0.0;
  static constexpr double kMaxCorrelationPx = 32.0;
  /// correlation_px is 0 (not measured) or within 1 .. kMaxCorrelationPx (what the calibration gives).
  bool correlationValid() const
  {
    return correlation_px == 0.0 || (correlation_px >= 1.0 && correlation_px <= kMaxCorrelationPx);
  }

  double sigmaM(double z_m) const { return a_m + b_per_m * z_m * z_m; }
};

}  // namespace floor_features
