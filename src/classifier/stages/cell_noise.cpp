// The cells' predicted noise: see cell_noise.h. The sensor profiles and their pixel noise live here too.
#include "floor_features/classifier/stages/cell_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace floor_features
{
namespace
{
const char* const kSensorProfileNames[kSensorProfileCount] = { "kinect_v1", "realsense_d4xx", "tof",
                                                               "measured",  "custom",         "auto" };
// The presets (README, Parameters: sensor profiles).
// D4xx: sigma_z = z^2 sigma_d / (f B) with Intel's subpixel RMS sigma_d = 0.08 px and the shorter common
// baseline B = 50 mm (D435; the D415's 55 mm is a little better): 3.8e-3 /m at 848x480 (fx 420 px),
// 1.7e-3 /m at 1280x720 (fx 920 px). a = 1 mm: depth in 1 mm units (1 mm / sqrt(12) = 0.3 mm) and the
// projector's speckle on near floor. Disparity steps of 1/32 px lie below the noise (q 0). The census matching
// window correlates the noise of neighbouring pixels: patches of ~3 px.
constexpr double kD4xxSubpixelPx = 0.08;
constexpr double kD4xxBaselineM = 0.050;
constexpr double kD4xxA = 0.001;
constexpr double kD4xxPatchPx = 3.0;
// Floor without texture for the matcher drops out in blobs a few to ~100 px across (the simulator's floor_holes);
// at 2 m, 1 m up and 420 px a pixel row spans ~1 cm of floor: gaps up to 0.6 m with level floor beyond are holes.
constexpr double kD4xxHoleMaxM = 0.6;
// Time of flight: the a + b z^2 envelope of 1.5 mm + 0.15 % of z (Kinect v2 / Azure Kinect amplitude noise, the
// simulator's timeOfFlight()) over 0.5-4.5 m: never below it by more than 1 % there.
constexpr double kTofA = 0.0032;
constexpr double kTofB = 0.33e-3;
}  // namespace

const char* sensorProfileName(int profile)
{
  return profile >= 0 && profile < kSensorProfileCount ? kSensorProfileNames[profile] : "";
}

bool parseSensorProfile(const std::string& name, int& profile)
{
  for (int i = 0; i < kSensorProfileCount; ++i)
    if (name == kSensorProfileNames[i] || name == std::to_string(i))
    {
      profile = i;
      return true;
    }
  return false;
}

int resolvedSensorProfile(const NoiseParams& params)
{
  if (params.sensor_profile != kSensorAuto)
    return params.sensor_profile;
  return params.measured_noise.measured ? kSensorMeasured : kSensorKinectV1;
}

std::string sensorProfileWhy(const NoiseParams& params, const std::string& calibration)
{
  const DepthNoiseModel& m = params.measured_noise;
  char model[96];
  std::snprintf(model, sizeof model, "a measured model (a %.2f mm, b %.2g /m)", m.a_m * 1000.0, m.b_per_m);
  switch (params.sensor_profile)
  {
    case kSensorAuto:
    {
      const std::string set = params.sensor_profile == NoiseParams().sensor_profile ? "auto (the default): " : "auto: ";
      return m.measured ? set + calibration + " carries " + model + "; b and q at least kinect_v1's"
                        : set + calibration + " carries no measured model: the kinect_v1 preset";
    }
    case kSensorMeasured:
      return m.measured ? "measured: set by sensor_profile; " + calibration + " carries " + model
                        : "measured: set by sensor_profile, but " + calibration +
                              " carries no measured model: the custom fields";
    default:
      return std::string(sensorProfileName(params.sensor_profile)) +
             (params.sensor_profile == NoiseParams().sensor_profile ? ": the default" : ": set by sensor_profile");
  }
}

DepthNoiseModel resolvePixelNoise(const NoiseParams& params, double fx_px)
{
  if (params.sensor_profile == kSensorAuto)
  {
    // The measured model, but never less noise than the Kinect v1's, the model the thresholds and the scene library
    // are tuned on: a camera measured below it (or an estimate a few % low) is not known to keep their targets.
    const DepthNoiseModel kinect = DepthNoiseModel::kinectV1();
    if (!params.measured_noise.measured)
      return kinect;
    NoiseParams measured = params;
    measured.sensor_profile = kSensorMeasured;
    DepthNoiseModel noise = resolvePixelNoise(measured, fx_px);
    noise.b_per_m = std::max(noise.b_per_m, kinect.b_per_m);
    noise.quantisation_per_m = std::max(noise.quantisation_per_m, kinect.quantisation_per_m);
    return noise;
  }
  // A profile's model: no noise but what it names, independent pixels.
  DepthNoiseModel noise;
  noise.b_per_m = 0.0;
  noise.correlation_px = 1.0;
  switch (resolvedSensorProfile(params))
  {
    case kSensorKinectV1:
      return DepthNoiseModel::kinectV1();
    case kSensorRealSenseD4xx:
      noise.a_m = kD4xxA;
      noise.b_per_m = kD4xxSubpixelPx / (std::max(1.0, std::isfinite(fx_px) ? fx_px : 1.0) * kD4xxBaselineM);
      noise.correlation_px = kD4xxPatchPx;
      noise.texture_hole_max_m = kD4xxHoleMaxM;
      return noise;
    case kSensorTimeOfFlight:
      noise.a_m = kTofA;
      noise.b_per_m = kTofB;
      return noise;
    case kSensorMeasured:
      if (!params.measured_noise.measured)
        return params.custom;
      noise = params.measured_noise;
      // The patch the calibration measured; a model without one (an older file) takes the custom one's. The
      // calibration does not measure texture holes: the custom model's.
      noise.correlation_px = params.measured_noise.correlation_px >= 1.0 ? params.measured_noise.correlation_px
                                                                         : params.custom.correlation_px;
      noise.texture_hole_max_m = params.custom.texture_hole_max_m;
      return noise;
    default:
      return params.custom;
  }
}

namespace classifier
{
void CellNoise::allocate(GridShape shape, const ThesisParams& thesis)
{
  bump_threshold_m.setConstant(shape.rows, shape.cols, static_cast<float>(thesis.bump_gradient_m));
  sigma_m.setConstant(shape.rows, shape.cols, 0.0f);
  gradient_sigma_m.setConstant(shape.rows, shape.cols, 0.0f);
}

void predictCellNoise(GridShape g, const ClassifierParams& params, const ViewModel* view,
                      const std::vector<CellSums>& sums, const Eigen::MatrixXf& filled_m, CellNoise& noise,
                      std::vector<std::uint8_t>& spread_flags)
{
  const int rows = g.rows, cols = g.cols;
  const float* h = filled_m.data();
  const float bump = static_cast<float>(params.thesis.bump_gradient_m);

  // Predicted noise of a cell's mean height: a point at range r seen from height H moves vertically by
  // sigma_z(r) H / r = (a / r^2 + b) r H; a cell of n points averages that down by sqrt(n / c^2) (c: the
  // sensor's noise correlation patch).
  float* threshold = noise.bump_threshold_m.data();
  const DepthNoiseModel pixel_noise = resolvePixelNoise(params.noise, view ? view->intrinsics.fx : 0.0);
  const bool noise_model = view != nullptr && pixel_noise.active() && params.bumps.bump_noise_sigmas > 0.0;
  const Eigen::Vector3d camera = view ? Eigen::Vector3d(view->base_from_camera.translation()) : Eigen::Vector3d::Zero();
  const float k_noise = static_cast<float>(pixel_noise.b_per_m);
  const float k_noise2 = static_cast<float>(pixel_noise.b_per_m * pixel_noise.b_per_m);
  const float a_noise = static_cast<float>(pixel_noise.a_m);
  const bool has_a = pixel_noise.a_m > 0.0;
  const float k_step2 = static_cast<float>(pixel_noise.quantisation_per_m * pixel_noise.quantisation_per_m / 12.0);
  const float inv_patch_area = static_cast<float>(1.0 / (pixel_noise.correlation_px * pixel_noise.correlation_px));
  const bool correlated = pixel_noise.correlation_px > 1.0;
  const float sigmas = static_cast<float>(params.bumps.bump_noise_sigmas);
  // Spread of the points inside a cell (second moment): a cord covering part of a cell hides in the cell's
  // mean (a 12 mm cord leaves at most 5.6 mm in a 2 cm cell) but spreads its points by ~5 mm around it. A
  // step of height h spreads them by at most h / 2, so an excess spread above bump_min_height_m / 2 is an
  // object no sill can be; it must also stand out of what the sensor's noise spreads a floor cell by.
  const bool spread_test = noise_model && params.bumps.spread_noise_sigmas > 0.0;
  const double min_excess_var = 0.25 * params.bumps.bump_min_height_m * params.bumps.bump_min_height_m;
  const double step_var_per_m4 = pixel_noise.quantisation_per_m * pixel_noise.quantisation_per_m / 12.0;
  const double b_var_per_m4 = pixel_noise.b_per_m * pixel_noise.b_per_m;
  std::uint8_t* spread = spread_flags.data();
  const float top_x = static_cast<float>(params.grid.center_m.x() + 0.5 * params.grid.length_x_m);
  const float left_y = static_cast<float>(params.grid.center_m.y() + 0.5 * params.grid.length_y_m);
  const float res = static_cast<float>(params.grid.resolution_m);
  const float cam_x = static_cast<float>(camera.x()), cam_y = static_cast<float>(camera.y());
  const float cam_z = static_cast<float>(camera.z());
  // Correlated noise (patches of c pixels): neighbouring cells d pixels apart share 1 - d / c of it, which their
  // difference cancels. d from the cell's centre and its neighbours' along x and y, projected into the image: to
  // first order d(f x / z) = f (dx z - x dz) / z^2 in the optical frame.
  const Eigen::Isometry3f camera_from_base =
      view ? Eigen::Isometry3f(view->base_from_camera.inverse().cast<float>()) : Eigen::Isometry3f::Identity();
  const float fx = view ? static_cast<float>(view->intrinsics.fx) : 0.0f;
  const float fy = view ? static_cast<float>(view->intrinsics.fy) : 0.0f;
  const float inv_patch = static_cast<float>(1.0 / pixel_noise.correlation_px);
  const Eigen::Vector3f step_x = camera_from_base.linear() * Eigen::Vector3f(res, 0.0f, 0.0f);
  const Eigen::Vector3f step_y = camera_from_base.linear() * Eigen::Vector3f(0.0f, res, 0.0f);
  const Eigen::Vector3f up = camera_from_base.linear() * Eigen::Vector3f::UnitZ();
  auto shared_part = [&](const Eigen::Vector3f& q, float inv_z2, const Eigen::Vector3f& step)
  {
    const float du = fx * (step.x() * q.z() - q.x() * step.z()) * inv_z2;
    const float dv = fy * (step.y() * q.z() - q.y() * step.z()) * inv_z2;
    const float d_px = std::max(1.0f, std::sqrt(du * du + dv * dv));  // distinct pixels are at least 1 apart
    return std::max(0.0f, 1.0f - d_px * inv_patch);
  };
  for (int c = 0; c < cols; ++c)
  {
    const float dy = left_y - (c + 0.5f) * res - cam_y;
    const Eigen::Vector3f column_q = camera_from_base * Eigen::Vector3f(top_x - 0.5f * res, dy + cam_y, 0.0f);
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      float t = bump;
      float sigma = 0.0f, gradient_sigma = 0.0f;
      if (noise_model && std::isfinite(h[i]))
      {
        const float dx = top_x - (r + 0.5f) * res - cam_x;
        const float height = std::max(0.05f, cam_z - h[i]);
        // (range x height)^2: every noise term scales with it, so one sqrt gives sigma.
        const float range2 = dx * dx + dy * dy + height * height;
        const float rh2 = range2 * (height * height);
        // Per pixel, vertically: (a / r^2 + b)^2 r^2 H^2 (a = 0, the Kinect: b^2 r^2 H^2).
        float pixel2 = k_noise2;
        if (has_a)
        {
          const float per_m = k_noise + a_noise / range2;
          pixel2 = per_m * per_m;
        }
        // Noise averages down over the cell's independent samples; the depth quantisation (steps of q z^2,
        // the same for neighbouring pixels) does not: step / sqrt(12) of it stays, seen vertically as H / r.
        const int points = sums[i].count;
        const float samples = correlated ? std::max(1.0f, static_cast<float>(points) * inv_patch_area)
                                         : static_cast<float>(std::max(1, points));
        sigma = std::sqrt(rh2 * (pixel2 / samples + k_step2));
        gradient_sigma = sigma;
        if (correlated)
        {
          // The cell's centre in the optical frame: its column's floor point, stepped down the rows, and its height.
          const Eigen::Vector3f q = column_q - static_cast<float>(r) * step_x + h[i] * up;
          if (q.z() > 0.0f)
          {
            const float inv_z2 = 1.0f / (q.z() * q.z());
            gradient_sigma =
                sigma * std::sqrt(1.0f - 0.5f * (shared_part(q, inv_z2, step_x) + shared_part(q, inv_z2, step_y)));
          }
        }
        t = std::max(t, sigmas * sigma);
        spread[i] = 0;
        if (spread_test && points >= params.bumps.spread_min_points)
        {
          // Per point: noise and quantisation (uniform within a step) both seen vertically as H / r of depth.
          const double per_m4 = has_a ? static_cast<double>(pixel2) : b_var_per_m4;
          const double floor_var = (per_m4 + step_var_per_m4) * rh2;
          const double mean = sums[i].z / points;
          const double var = std::max(0.0, (sums[i].z2 - sums[i].z * mean) / (points - 1));
          // The sample variance of n normal points scatters by var sqrt(2 / (n - 1)).
          const double excess = var - floor_var;
          spread[i] = (excess > min_excess_var &&
                       excess > params.bumps.spread_noise_sigmas * floor_var * std::sqrt(2.0 / (points - 1)))
                          ? 1
                          : 0;
        }
      }
      else
        spread[i] = 0;
      threshold[i] = t;
      noise.sigma_m.data()[i] = sigma;
      noise.gradient_sigma_m.data()[i] = gradient_sigma;
    }
  }
}

}  // namespace classifier
}  // namespace floor_features
