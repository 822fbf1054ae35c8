// The simulator's accelerometer: "up" in the camera's optical frame from the camera's pose in the world,
// with a mount, a bias and noise.
#include "floor_features/sim/simulator.h"

#include "floor_features/common/validation.h"

#include "random.h"

#include <cmath>

namespace floor_features
{
namespace
{
constexpr double kStandardGravity = 9.80665;  // [m/s²]
constexpr double kMaxImuErrorRad = 0.5236;    // 30 deg: beyond it no IMU is read
}  // namespace

std::string ImuModel::validate() const
{
  Reasons why;
  if (!knock_rad.allFinite() || knock_rad.cwiseAbs().maxCoeff() > kMaxImuErrorRad)
    why.add() << "knock must be finite and within 30 deg";
  if (mount == Mount::kCamera && !knock_rad.isZero())
    why.add() << "a knock needs mount: base (the camera's own accelerometer is knocked with it)";
  if (!bias_rad.allFinite() || bias_rad.cwiseAbs().maxCoeff() > kMaxImuErrorRad)
    why.add() << "bias must be finite and within 30 deg";
  if (!(noise_rad >= 0.0 && noise_rad <= kMaxImuErrorRad))
    why.add() << "noise must be in 0..30 deg";
  return why.str();
}

Eigen::Vector3d imuUpOptical(const Scene& scene, std::uint64_t frame_index)
{
  const ImuModel& imu = scene.imu;
  const Eigen::Vector3d world_up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d up;
  if (imu.mount == ImuModel::Mount::kBase)
  {
    // The robot's reading, turned into the optical frame by the mount as measured: the true one less the knock.
    const Eigen::Vector3d base_up = scene.world_from_base.linear().transpose() * world_up;
    const Plane measured = planeFromPose(scene.camera.height_m, scene.camera.pitch_rad - imu.knock_rad.x(),
                                         scene.camera.roll_rad - imu.knock_rad.y());
    up = floor_features::baseFromCamera(measured).linear().transpose() * base_up;
  }
  else
  {
    up = scene.world_from_camera.linear().transpose() * world_up;
  }
  // A camera pitched and rolled by (p, r) more sees a world vector turned the other way: v' = R^T v. Pitching
  // down turns the optical axis (z) toward y (down): about x by -p; the roll about the optical axis.
  const Eigen::Matrix3d extra = (Eigen::AngleAxisd(-imu.bias_rad.x(), Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(-imu.bias_rad.y(), Eigen::Vector3d::UnitZ()))
                                    .toRotationMatrix();
  up = extra.transpose() * up;
  if (imu.noise_rad > 0.0)
  {
    // A tilt about two axes normal to the reading, each N(0, noise).
    Eigen::Vector3d a = up.cross(Eigen::Vector3d::UnitX());
    if (a.norm() < 1e-6)
      a = up.cross(Eigen::Vector3d::UnitZ());
    a.normalize();
    const Eigen::Vector3d b = up.normalized().cross(a);
    std::uint64_t key = sim_random::mix(imu.seed ^ sim_random::mix(frame_index + 0x1D0ull));
    double g[2];
    for (double& gi : g)
    {
      const std::uint64_t u1 = sim_random::mix(key);
      const std::uint64_t u2 = sim_random::mix(u1);
      gi = sim_random::gaussian(u1, u2);
      key = u2;
    }
    const Eigen::Vector3d tilt = imu.noise_rad * (g[0] * a + g[1] * b);
    if (tilt.norm() > 0.0)
      up = Eigen::AngleAxisd(tilt.norm(), tilt.normalized()) * up;
  }
  return kStandardGravity * up.normalized();
}

}  // namespace floor_features
