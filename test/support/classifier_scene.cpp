#include "classifier_scene.h"

#include "floor_features/common/plane.h"

#include <cmath>
#include <limits>
#include <random>

namespace floor_features
{
namespace test
{
ClassifierCamera::ClassifierCamera()
{
  intrinsics = CameraIntrinsics::kinectV1Vga();
}

Eigen::Isometry3d ClassifierCamera::baseFromCamera() const
{
  return floor_features::baseFromCamera(planeFromPose(height_m, pitch_rad, roll_rad));
}

DepthImage16 renderDepth(const ClassifierCamera& camera, const HeightField& surface, double max_surface_m,
                         double noise_per_m, unsigned seed)
{
  const CameraIntrinsics& k = camera.intrinsics;
  const Eigen::Isometry3d base_from_camera = camera.baseFromCamera();
  const Eigen::Vector3d origin = base_from_camera.translation();
  DepthImage16 depth;
  depth.width = k.width;
  depth.height = k.height;
  depth.depth_scale_m = 0.001;
  depth.data.assign(static_cast<std::size_t>(k.width) * k.height, 0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double max_depth_m = 8.0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u)
    {
      const Eigen::Vector3d ray_camera((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);  // z = 1: t is the depth
      const Eigen::Vector3d ray = base_from_camera.linear() * ray_camera;
      // March from where the ray comes down to the tallest surface, 5 mm of depth a step, then bisect.
      double t = 0.0;
      if (origin.z() > max_surface_m && ray.z() < 0.0)
        t = (origin.z() - max_surface_m) / -ray.z();
      else if (ray.z() >= 0.0 && origin.z() > max_surface_m)
        continue;
      const double step = 0.005;
      double previous_t = t;
      bool hit = false;
      for (; t < max_depth_m; t += step)
      {
        const Eigen::Vector3d p = origin + t * ray;
        const double s = surface(p.x(), p.y());
        if (std::isfinite(s) && p.z() <= s)
        {
          hit = true;
          break;
        }
        previous_t = t;
      }
      if (!hit)
        continue;
      double lo = previous_t, hi = t;
      for (int it = 0; it < 20; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        const Eigen::Vector3d p = origin + mid * ray;
        const double s = surface(p.x(), p.y());
        if (std::isfinite(s) && p.z() <= s)
          hi = mid;
        else
          lo = mid;
      }
      double z = hi;
      if (noise_per_m > 0.0)
        z += noise_per_m * z * z * unit(rng);
      const long mm = std::lround(z / depth.depth_scale_m);
      if (mm > 0 && mm < 65535)
        depth.data[static_cast<std::size_t>(v) * k.width + u] = static_cast<std::uint16_t>(mm);
    }
  return depth;
}

Eigen::MatrixXf sampleHeightMap(const GridGeometry& grid, const HeightField& surface)
{
  Eigen::MatrixXf map(grid.rows(), grid.cols());
  for (int c = 0; c < grid.cols(); ++c)
    for (int r = 0; r < grid.rows(); ++r)
    {
      const Eigen::Vector2d p = grid.cellCenter(r, c);
      map(r, c) = static_cast<float>(surface(p.x(), p.y()));
    }
  return map;
}

}  // namespace test
}  // namespace floor_features
