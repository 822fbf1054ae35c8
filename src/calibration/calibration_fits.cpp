// The plane fits of the calibration (least squares with PCL, weighted) and the depth noise measured about a
// plane: its range model sigma_z(z), its quantisation and its correlation between neighbouring pixels.
#include "calibration_internal.h"

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace floor_features
{
namespace calibration_detail
{
// Orients a plane through `centroid` with normal `normal` to the convention (n toward the camera at the origin).
PlaneFit planeThrough(const Eigen::Vector3d& normal, const Eigen::Vector3d& centroid)
{
  PlaneFit fit;
  std::string error;
  fit.plane = Plane::fromCoefficients(normal.x(), normal.y(), normal.z(), -normal.dot(centroid), &error);
  fit.ok = error.empty() && fit.plane.d > 0.0;
  return fit;
}

// Step 5 as the thesis does it: ordinary least squares (smallest eigenvector of the covariance), with PCL.
PlaneFit fitPlaneLeastSquares(const std::vector<Eigen::Vector3f>& points)
{
  if (points.size() < 3)
    return PlaneFit();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    cloud[i].getVector3fMap() = points[i];
  Eigen::Matrix3d covariance;
  Eigen::Vector4d centroid;
  if (pcl::computeMeanAndCovarianceMatrix(cloud, covariance, centroid) < 3)
    return PlaneFit();
  double eigenvalue = 0.0;
  Eigen::Vector3d normal;
  pcl::eigen33(covariance, eigenvalue, normal);
  return planeThrough(normal, centroid.head<3>());
}

// Weighted least squares from its sums: the covariance's smallest eigenvector, with PCL.
PlaneFit planeFromSums(double w_sum, const Eigen::Vector3d& s1, const Eigen::Matrix3d& s2, const Eigen::Vector3d& shift)
{
  if (!(w_sum > 0.0))
    return PlaneFit();
  const Eigen::Vector3d mean = s1 / w_sum;
  const Eigen::Matrix3d covariance = s2 / w_sum - mean * mean.transpose();
  double eigenvalue = 0.0;
  Eigen::Vector3d normal;
  pcl::eigen33(covariance, eigenvalue, normal);
  return planeThrough(normal, mean + shift);
}

namespace
{
// Structured light reports depth in disparity steps: within a range band the depths take few distinct values,
// step q·z² apart. The median gap between a band's distinct depths is that step where the band holds several
// points per level and the step is beyond the 1 mm of a depth image; q = sum(z² g) / sum(z⁴). 0: not seen.
double quantisationStep(const std::vector<Eigen::Vector3f>& points, std::size_t bands)
{
  const std::size_t step = std::max<std::size_t>(1, points.size() / 6000);
  std::vector<float> z;
  z.reserve(points.size() / step + 1);
  for (std::size_t i = 0; i < points.size(); i += step)
    if (points[i].z() > 0.0f)
      z.push_back(points[i].z());
  std::sort(z.begin(), z.end());
  constexpr double kDepthResolutionM = 0.0025;  // beyond a mm depth image's steps and a fine stereo subpixel
  double num = 0.0, den = 0.0;
  int seen = 0;
  for (std::size_t b = 0; b < bands && !z.empty(); ++b)
  {
    const std::size_t begin = z.size() * b / bands, end = z.size() * (b + 1) / bands;
    std::vector<double> gaps;
    std::size_t levels = 1;
    for (std::size_t i = begin + 1; i < end; ++i)
      if (z[i] - z[i - 1] > 1e-4f)
      {
        gaps.push_back(z[i] - z[i - 1]);
        ++levels;
      }
    if (gaps.size() < 3 || levels * 3 > end - begin)
      continue;  // nearly every point its own depth: not quantised (or too few points)
    const double g = median(gaps);
    if (g <= kDepthResolutionM)
      continue;
    const double zm = z[(begin + end) / 2];
    num += zm * zm * g;
    den += zm * zm * zm * zm;
    ++seen;
  }
  return seen >= 2 && den > 0.0 ? num / den : 0.0;
}
}  // namespace

bool measureNoise(const std::vector<Eigen::Vector3f>& points, const Plane& plane, DepthNoiseModel& model,
                  bool with_quantisation)
{
  // A point's depth error is its distance to the plane along its ray: e_z = r · z / |n·p|.
  struct Error
  {
    float z;
    float e;
  };
  // At most ~6000 points (evenly picked): 12 bands of 500 give each band's spread to 3 %, and the refinement calls
  // this often.
  const std::size_t step = std::max<std::size_t>(1, points.size() / 6000);
  std::vector<Error> errors;
  errors.reserve(points.size() / step + 1);
  for (std::size_t i = 0; i < points.size(); i += step)
  {
    const Eigen::Vector3f& p = points[i];
    const double np = std::fabs(plane.normal.dot(p.cast<double>()));
    if (!(np > 1e-3) || !(p.z() > 0.0f))
      continue;
    const double r = plane.signedDistance(p.cast<double>());
    errors.push_back({ p.z(), static_cast<float>(std::fabs(r) * p.z() / np) });
  }
  constexpr std::size_t kMinBand = 200;  // points for one band's robust spread
  if (errors.size() < kMinBand)
    return false;
  std::sort(errors.begin(), errors.end(), [](const Error& l, const Error& r) { return l.z < r.z; });
  // Bands of equal count (at most 12), each its median depth and 1.4826·MAD (the errors' median is ~0).
  const std::size_t bands = std::min<std::size_t>(12, errors.size() / kMinBand);
  std::vector<double> z2, sigma, count;
  for (std::size_t b = 0; b < bands; ++b)
  {
    const std::size_t begin = errors.size() * b / bands, end = errors.size() * (b + 1) / bands;
    std::vector<double> e;
    e.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i)
      e.push_back(errors[i].e);
    const double z = errors[(begin + end) / 2].z;
    z2.push_back(z * z);
    sigma.push_back(1.4826 * median(std::move(e)));
    count.push_back(static_cast<double>(end - begin));
  }
  // sigma = a + b z², weighted by the band counts, a and b >= 0.
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < z2.size(); ++i)
  {
    sw += count[i];
    sx += count[i] * z2[i];
    sy += count[i] * sigma[i];
    sxx += count[i] * z2[i] * z2[i];
    sxy += count[i] * z2[i] * sigma[i];
  }
  const double det = sw * sxx - sx * sx;
  const double spread_z2 = z2.back() - z2.front();
  double a = 0.0, b = sxy / std::max(sxx, 1e-12);  // through the origin: b only
  bool both = false;
  if (bands >= 3 && spread_z2 > 0.25 * z2.back() && det > 1e-12)
  {
    const double b2 = (sw * sxy - sx * sy) / det;
    const double a2 = (sy - b2 * sx) / sw;
    if (a2 >= 0.0 && b2 >= 0.0)
    {
      a = a2;
      b = b2;
      both = true;
    }
    else if (b2 < 0.0)  // flat in range (time of flight): a only
    {
      a = sy / sw;
      b = 0.0;
      both = true;
    }
  }
  model.a_m = a;
  model.b_per_m = b;
  model.quantisation_per_m = with_quantisation ? quantisationStep(points, bands) : 0.0;
  model.measured = true;
  model.min_range_m = errors.front().z;
  model.max_range_m = errors.back().z;
  model.samples = points.size();
  return both;
}

double measureCorrelationPx(const std::vector<std::array<Eigen::Vector3f, 3>>& triples, const Plane& plane,
                            const DepthNoiseModel& noise, double min_sigma_m)
{
  // Each point's depth error along its ray (as measureNoise), in units of its predicted sigma so near and far
  // floor weigh alike; then the correlation of a pixel's error with its neighbours', about the errors' mean.
  double s00 = 0.0, s11 = 0.0, s22 = 0.0, s01 = 0.0, s02 = 0.0, m0 = 0.0, m1 = 0.0, m2 = 0.0;
  std::size_t used = 0;
  for (const auto& t : triples)
  {
    double e[3];
    bool floor = true;
    for (int k = 0; k < 3 && floor; ++k)
    {
      const Eigen::Vector3d p = t[k].cast<double>();
      const double np = std::fabs(plane.normal.dot(p));
      const double r = plane.signedDistance(p);
      floor = np > 1e-3 && p.z() > 0.0 && std::fabs(r) <= 3.0 * perpendicularSigma(noise, p.z(), plane.d, min_sigma_m);
      if (floor)
        e[k] = r * p.z() / np / std::max(noise.sigmaM(p.z()), 1e-6);
    }
    if (!floor)
      continue;
    s00 += e[0] * e[0];
    s11 += e[1] * e[1];
    s22 += e[2] * e[2];
    s01 += e[0] * e[1];
    s02 += e[0] * e[2];
    m0 += e[0];
    m1 += e[1];
    m2 += e[2];
    ++used;
  }
  constexpr std::size_t kMinTriples = 500;
  if (used < kMinTriples)
    return 0.0;
  const double n = static_cast<double>(used);
  m0 /= n;
  m1 /= n;
  m2 /= n;
  s00 -= n * m0 * m0;
  s11 -= n * m1 * m1;
  s22 -= n * m2 * m2;
  s01 -= n * m0 * m1;
  s02 -= n * m0 * m2;
  if (!(s00 > 0.0) || !(s11 > 0.0) || !(s22 > 0.0))
    return 0.0;
  // Patches of c pixels that share their noise: a neighbour 1 pixel away shares 1 - 1/c of it.
  const double rho = 0.5 * (s01 / std::sqrt(s00 * s11) + s02 / std::sqrt(s00 * s22));
  if (!(rho > 0.0))
    return 1.0;
  return std::min(DepthNoiseModel::kMaxCorrelationPx, 1.0 / std::max(1e-6, 1.0 - rho));
}

}  // namespace calibration_detail
}  // namespace floor_features
