// Rendering: one ray per pixel against the scene, then the Kinect v1 sensor model (disparity noise and
// quantisation, range, grazing incidence, projector shadow, dropouts).
#include "floor_features/core/simulator.h"

#include <cmath>
#include <limits>

namespace floor_features
{
namespace
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// splitmix64: a counter-based generator, so each pixel's noise depends only on (seed, frame, pixel) and not
/// on the order in which pixels are rendered.
std::uint64_t mix(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform in (0, 1) from 53 random bits.
double uniform(std::uint64_t bits)
{
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

}  // namespace

std::size_t SimulatedFrame::validCount() const
{
  std::size_t n = 0;
  for (std::uint8_t l : loss)
    n += l == static_cast<std::uint8_t>(PixelLoss::kNone);
  return n;
}

void renderFrame(const Scene& scene, SimulatedFrame& frame, std::uint64_t frame_index)
{
  renderFrame(scene, scene.sensor, frame, frame_index);
}

void renderFrame(const Scene& scene, const SensorModel& sensor, SimulatedFrame& frame, std::uint64_t frame_index)
{
  const CameraIntrinsics& k = scene.camera.intrinsics;
  const int w = k.width;
  const int h = k.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  frame.intrinsics = k;
  frame.frame_index = frame_index;
  frame.base_from_camera = scene.base_from_camera;
  frame.world_from_camera = scene.world_from_camera;
  frame.floor_plane = scene.floorPlane();
  frame.depth.width = w;
  frame.depth.height = h;
  frame.depth.depth_scale_m = 0.001;
  frame.depth.data.assign(n, 0);
  frame.depth_m.assign(n, kNaN);
  frame.true_depth_m.assign(n, kNaN);
  frame.pixel_class.assign(n, static_cast<std::uint8_t>(FloorClass::kUnknown));
  frame.loss.assign(n, static_cast<std::uint8_t>(PixelLoss::kNoSurface));
  frame.object.assign(n, -1);
  frame.cloud.width = w;
  frame.cloud.height = h;
  frame.cloud.points.assign(n, Eigen::Vector3f::Constant(kNaN));

  const Eigen::Matrix3d world_R_camera = scene.world_from_camera.linear();
  const Eigen::Vector3d origin = scene.world_from_camera.translation();
  const Eigen::Vector3d projector = scene.world_from_camera * sensor.projector_offset_m;
  const double fb = sensor.disparity_focal_px * sensor.baseline_m;  // [px·m]
  const double cos_max_incidence = std::cos(sensor.max_incidence_rad);
  const std::uint64_t stream = mix(sensor.seed ^ mix(frame_index + 0x5851F42D4C957F2Dull));

  for (int v = 0; v < h; ++v)
  {
    for (int u = 0; u < w; ++u)
    {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u);
      // With the ray's optical-frame z component 1, the ray parameter is the depth z [m].
      const Eigen::Vector3d ray_camera((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const Eigen::Vector3d ray = world_R_camera * ray_camera;
      const RayHit hit = castRay(scene, origin, ray, 1e-6, 1e6);
      if (!hit.hit)
        continue;
      const double z_true = hit.t;
      frame.true_depth_m[i] = static_cast<float>(z_true);
      frame.pixel_class[i] = static_cast<std::uint8_t>(hit.cls);
      frame.object[i] = static_cast<std::int16_t>(hit.object);

      const std::uint64_t r0 = mix(stream ^ (i * 0xD1B54A32D192ED03ull));
      const std::uint64_t r1 = mix(r0);
      const std::uint64_t r2 = mix(r1);

      // Depth from disparity: noise on the disparity, then quantisation to its 1/8 px steps.
      double z = z_true;
      if (sensor.noise || sensor.quantise)
      {
        double disparity = fb / z_true;
        if (sensor.noise)
        {
          // Box-Muller.
          const double g = std::sqrt(-2.0 * std::log(uniform(r0))) * std::cos(2.0 * M_PI * uniform(r1));
          disparity += sensor.disparity_sigma_px * g;
        }
        if (sensor.quantise)
          disparity = std::round(disparity / sensor.disparity_step_px) * sensor.disparity_step_px;
        if (!(disparity > 0.0))
        {
          frame.loss[i] = static_cast<std::uint8_t>(PixelLoss::kOutOfRange);
          continue;
        }
        z = fb / disparity;
      }
      PixelLoss loss = PixelLoss::kNone;
      if (sensor.limit_range && (z < sensor.min_range_m || z > sensor.max_range_m))
        loss = PixelLoss::kOutOfRange;
      else if (sensor.grazing_loss && std::abs(hit.normal.dot(ray)) < cos_max_incidence * ray.norm())
        loss = PixelLoss::kGrazing;
      else if (sensor.projector_shadow)
      {
        // Lit when nothing lies between the projector and the point (up to a relative 1e-6 short of it).
        const Eigen::Vector3d point = origin + z_true * ray;
        const RayHit blocker = castRay(scene, projector, point - projector, 1e-9, 1.0 - 1e-6);
        if (blocker.hit)
          loss = PixelLoss::kShadow;
      }
      if (loss == PixelLoss::kNone && sensor.dropouts && uniform(r2) < sensor.dropout_probability)
        loss = PixelLoss::kDropout;
      frame.loss[i] = static_cast<std::uint8_t>(loss);
      if (loss != PixelLoss::kNone)
        continue;

      frame.depth_m[i] = static_cast<float>(z);
      frame.cloud.points[i] = (ray_camera * z).cast<float>();
      const double mm = std::round(z / frame.depth.depth_scale_m);
      frame.depth.data[i] = static_cast<std::uint16_t>(std::min(mm, 65535.0));
    }
  }
}

}  // namespace floor_features
