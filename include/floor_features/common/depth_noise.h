// The one depth noise model: the calibration measures it on the floor, the calibration file and ~plane carry it,
// the classifier predicts every cell's noise with it (a sensor profile's, the measured one or the custom one).
#pragma once

#include <cstddef>

namespace floor_features
{
/// A depth camera's noise along the optical axis, per pixel: sigma_z(z) = a + b·z² [m] (structured light and
/// active stereo: b dominates; time of flight: a dominates), depth steps of q·z², errors shared over patches of
/// c x c pixels, and an active-stereo camera's texture holes. Measured from the floor's residuals during calibration
/// (`measured`), or a sensor profile's.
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
  /// Active stereo loses floor where it lacks texture, in blobs: an empty gap up to this long along a ray with
  /// level floor beyond it is such a hole (unknown), not a drop edge [m]; 0: every such gap may be a drop. A
  /// sensor's property the calibration does not measure.
  double texture_hole_max_m = 0.0;
  /// correlation_px is 0 (not measured) or within 1 .. kMaxCorrelationPx (what the calibration gives).
  bool correlationValid() const
  {
    return correlation_px == 0.0 || (correlation_px >= 1.0 && correlation_px <= kMaxCorrelationPx);
  }

  double sigmaM(double z_m) const { return a_m + b_per_m * z_m * z_m; }
  /// Whether it predicts any noise at all (a = b = 0 turns the classifier's noise tests off).
  bool active() const { return a_m > 0.0 || b_per_m > 0.0; }

  /// Kinect v1 (the thesis's sensor): a 0, b 1.6e-3 /m, q 2.9e-3 /m (1/8 px of disparity at f b = 580 px x
  /// 7.5 cm), independent pixels (c 1), no texture holes. Not `measured`.
  static DepthNoiseModel kinectV1()
  {
    DepthNoiseModel model;
    model.b_per_m = 1.6e-3;
    model.quantisation_per_m = 2.9e-3;
    model.correlation_px = 1.0;
    return model;
  }
};

}  // namespace floor_features
