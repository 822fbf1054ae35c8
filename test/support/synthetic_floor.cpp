#include "support/synthetic_floor.h"

#include <cmath>
#include <limits>
#include <random>

namespace floor_features
{
namespace test
{
SyntheticCamera::SyntheticCamera()
{
  intrinsics = CameraIntrinsics::kinectV1Vga();
}

namespace
{
// Slab test: entry distance along the ray, or infinity.
double hitBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Box& box)
{
  double t_near = 0.0;
  double t_far = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (std::fabs(dir[a]) < 1e-12)
    {
      if (origin[a] < box.min[a] || origin[a] > box.max[a])
        return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (box.min[a] - origin[a]) / dir[a];
    double t1 = (box.max[a] - origin[a]) / dir[a];
    if (t0 > t1)
      std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far)
      return std::numeric_limits<double>::infinity();
  }
  return t_near > 0.0 ? t_near : std::numeric_limits<double>::infinity();
}
}  // namespace

SyntheticFrame renderScene(const SyntheticCamera& camera, const SyntheticScene& scene, const SyntheticNoise& noise)
{
  const CameraIntrinsics& k = camera.intrinsics;
  const Eigen::Isometry3d base_T_camera = baseFromCamera(camera.floorPlane());
  const Eigen::Matrix3d rotation = base_T_camera.linear();
  const Eigen::Vector3d origin = base_T_camera.translation();
  std::mt19937 random(noise.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();

  SyntheticFrame frame;
  frame.cloud.width = k.width;
  frame.cloud.height = k.height;
  frame.cloud.points.assign(static_cast<std::size_t>(k.width) * k.height, Eigen::Vector3f(nan, nan, nan));
  frame.labels.assign(frame.cloud.points.size(), -1);
  for (int row = 0; row < k.height; ++row)
    for (int col = 0; col < k.width; ++col)
    {
      // A camera ray with unit z: its parameter t is the depth z of the hit.
      const Eigen::Vector3d ray((col - k.cx) / k.fx, (row - k.cy) / k.fy, 1.0);
      const Eigen::Vector3d dir = rotation * ray;
      double best = std::numeric_limits<double>::infinity();
      int label = -1;
      if (scene.floor && dir.z() < 0.0)
      {
        best = -origin.z() / dir.z();
        label = 0;
      }
      for (std::size_t i = 0; i < scene.boxes.size(); ++i)
      {
        const double t = hitBox(origin, dir, scene.boxes[i]);
        if (t < best)
        {
          best = t;
          label = static_cast<int>(i) + 1;
        }
      }
      if (!(best >= noise.min_range_m && best <= noise.max_range_m))
        continue;
      double z = best + noise.sigma_coeff_per_m * best * best * gauss(random);
      if (noise.quantise)
      {
        const double disparity = noise.focal_baseline_px_m / z;
        z = noise.focal_baseline_px_m / (std::round(disparity / noise.disparity_step_px) * noise.disparity_step_px);
      }
      const std::size_t i = static_cast<std::size_t>(row) * k.width + col;
      frame.cloud.points[i] = (ray * z).cast<float>();
      frame.labels[i] = label;
    }
  return frame;
}

double clutterFraction(const SyntheticFrame& frame)
{
  const int w = frame.cloud.width, h = frame.cloud.height;
  std::size_t valid = 0, clutter = 0;
  for (int row = h / 4; row < h; ++row)
    for (int col = w / 4; col < 3 * w / 4; ++col)
    {
      const int label = frame.labels[static_cast<std::size_t>(row) * w + col];
      valid += label >= 0 ? 1 : 0;
      clutter += label >= 1 ? 1 : 0;
    }
  return valid == 0 ? 0.0 : static_cast<double>(clutter) / static_cast<double>(valid);
}

Eigen::Vector2d roiCentreOnFloor(const SyntheticCamera& camera)
{
  const CameraIntrinsics& k = camera.intrinsics;
  const Eigen::Isometry3d base_T_camera = baseFromCamera(camera.floorPlane());
  const Eigen::Vector3d ray((0.5 * k.width - k.cx) / k.fx, (0.625 * k.height - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d dir = base_T_camera.linear() * ray;
  const Eigen::Vector3d hit = base_T_camera.translation() + dir * (-base_T_camera.translation().z() / dir.z());
  return hit.head<2>();
}

double normalAngle(const Plane& a, const Plane& b)
{
  return std::acos(std::max(-1.0, std::min(1.0, a.normal.normalized().dot(b.normal.normalized()))));
}

}  // namespace test
}  // namespace floor_features
