// Drives: the robot along a scene's trajectory, moving objects, and the odometry it reports.
#include "floor_features/common/validation.h"
#include "floor_features/sim/simulator.h"
#include "random.h"

#include <algorithm>
#include <cmath>

namespace floor_features
{
namespace
{
/// How the odometry integrates a step: the true motion, or the motion with the model's scale and heading drift.
struct StepErrors
{
  double distance_scale = 1.0;
  double turn_scale = 1.0;
  double yaw_rad_per_m = 0.0;
};

/// `pose` moved by `dt_s` of `segment`, in the frame `pose` is in.
void advance(PlanarPose& pose, const TrajectorySegment& segment, double dt_s, const StepErrors& errors)
{
  switch (segment.kind)
  {
    case TrajectorySegment::Kind::kStop:
      return;
    case TrajectorySegment::Kind::kTurn:
      pose.yaw_rad += segment.yaw_rate_radps * dt_s * errors.turn_scale;
      return;
    case TrajectorySegment::Kind::kDrive:
    {
      const double s = segment.speed_mps * dt_s * errors.distance_scale;  // signed path length
      const double turned = errors.yaw_rad_per_m * s;
      // Exact integration of the arc that a heading drift makes of a straight drive; a chord for tiny turns.
      const double chord = std::abs(turned) < 1e-9 ? s : 2.0 * std::sin(0.5 * turned) * s / turned;
      const double heading = pose.yaw_rad + 0.5 * turned;
      pose.x_m += chord * std::cos(heading);
      pose.y_m += chord * std::sin(heading);
      pose.yaw_rad += turned;
      return;
    }
  }
}

/// The trajectory integrated from (0, 0, 0) for t seconds.
PlanarPose integrate(const std::vector<TrajectorySegment>& trajectory, double t_s, const StepErrors& errors)
{
  PlanarPose pose;
  double left_s = t_s;
  for (const TrajectorySegment& segment : trajectory)
  {
    if (!(left_s > 0.0))
      break;
    const double dt = std::min(left_s, segment.duration_s);
    advance(pose, segment, dt, errors);
    left_s -= dt;
  }
  return pose;
}

/// `local` expressed in the frame in which `frame` is a pose.
PlanarPose compose(const PlanarPose& frame, const PlanarPose& local)
{
  const double c = std::cos(frame.yaw_rad);
  const double s = std::sin(frame.yaw_rad);
  return { frame.x_m + c * local.x_m - s * local.y_m, frame.y_m + s * local.x_m + c * local.y_m,
           frame.yaw_rad + local.yaw_rad };
}

void translate(Primitive& p, const Eigen::Vector3d& shift)
{
  for (Eigen::Vector4d& plane : p.planes)
    plane[3] += plane.head<3>().dot(shift);
  p.axis_point += shift;
  p.bound_centre += shift;
}

}  // namespace

Eigen::Vector2d ObjectMotion::displacementM(double t_s) const
{
  const double moving_s = std::max(0.0, std::min(t_s, stop_s) - start_s);
  return velocity_mps * moving_s;
}

bool OdometryModel::exact() const
{
  return drift_per_m == 0.0 && yaw_drift_per_rad == 0.0 && yaw_drift_rad_per_m == 0.0 && noise_m == 0.0 &&
         yaw_noise_rad == 0.0;
}

std::string OdometryModel::validate() const
{
  Reasons why;
  if (!(std::abs(drift_per_m) < 0.5) || !(std::abs(yaw_drift_per_rad) < 0.5))
    why.add() << "drift_per_m and yaw_drift_per_rad must be within -0.5..0.5 (fractions of the motion)";
  if (!(std::abs(yaw_drift_rad_per_m) < 1.0))
    why.add() << "yaw_drift_rad_per_m must be within -1..1 rad/m";
  if (!(noise_m >= 0.0 && noise_m < 1.0) || !(yaw_noise_rad >= 0.0 && yaw_noise_rad < 1.0))
    why.add() << "noise_m and yaw_noise_rad must be within 0..1";
  return why.str();
}

double trajectoryDuration(const Scene& scene)
{
  double total_s = 0.0;
  for (const TrajectorySegment& segment : scene.trajectory)
    total_s += segment.duration_s;
  return total_s;
}

PlanarPose trueOdometry(const Scene& scene, double t_s)
{
  return integrate(scene.trajectory, t_s, StepErrors());
}

PlanarPose trajectoryPose(const Scene& scene, double t_s)
{
  return compose({ scene.robot.x_m, scene.robot.y_m, scene.robot.yaw_rad }, trueOdometry(scene, t_s));
}

PlanarPose reportedOdometry(const Scene& scene, double t_s)
{
  const OdometryModel& model = scene.odometry;
  StepErrors errors;
  errors.distance_scale = 1.0 + model.drift_per_m;
  errors.turn_scale = 1.0 + model.yaw_drift_per_rad;
  errors.yaw_rad_per_m = model.yaw_drift_rad_per_m;
  PlanarPose pose = integrate(scene.trajectory, t_s, errors);
  if (model.noise_m > 0.0 || model.yaw_noise_rad > 0.0)
  {
    // Keyed by the time in microseconds: the same t always gives the same noise, whoever asks.
    using sim_random::mix;
    const std::uint64_t stream =
        mix(model.seed ^ mix(static_cast<std::uint64_t>(std::llround(std::max(0.0, t_s) * 1e6))));
    pose.x_m += model.noise_m * sim_random::gaussian(mix(stream ^ 1u), mix(stream ^ 2u));
    pose.y_m += model.noise_m * sim_random::gaussian(mix(stream ^ 3u), mix(stream ^ 4u));
    pose.yaw_rad += model.yaw_noise_rad * sim_random::gaussian(mix(stream ^ 5u), mix(stream ^ 6u));
  }
  return pose;
}

Eigen::Isometry3d worldFromOdom(const Scene& scene)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(scene.robot.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(scene.robot.x_m, scene.robot.y_m, 0.0);
  return t;
}

bool sceneAt(const Scene& scene, double t_s, Scene& at, std::string* error)
{
  const PlanarPose pose = trajectoryPose(scene, t_s);
  at = scene;
  at.trajectory.clear();
  at.motions.clear();
  at.robot.x_m = pose.x_m;
  at.robot.y_m = pose.y_m;
  at.robot.yaw_rad = pose.yaw_rad;

  // The robot stands on the static scene: placed without the moving objects, which then join it, and without
  // the bumps it rolls over (a cable's flank is no surface to stand on, and a wheelchair is not tilted by it).
  const auto moves = [&scene](const Primitive& p)
  {
    return std::any_of(scene.motions.begin(), scene.motions.end(),
                       [&p](const ObjectMotion& m) { return m.object == p.object; });
  };
  const double bump_max_height_m = scene.truth.bump_max_height_m;
  Scene still = at;
  still.solids.erase(std::remove_if(still.solids.begin(), still.solids.end(),
                                    [&](const Primitive& p) { return moves(p) || p.height_m <= bump_max_height_m; }),
                     still.solids.end());
  still.cuts.erase(std::remove_if(still.cuts.begin(), still.cuts.end(), moves), still.cuts.end());
  if (!still.finalize(error))
    return false;
  at.world_from_base = still.world_from_base;
  at.base_from_camera = still.base_from_camera;
  at.world_from_camera = still.world_from_camera;
  for (const ObjectMotion& motion : scene.motions)
  {
    const Eigen::Vector2d d = motion.displacementM(t_s);
    const Eigen::Vector3d shift(d.x(), d.y(), 0.0);
    for (auto* list : { &at.solids, &at.cuts })
      for (Primitive& p : *list)
        if (p.object == motion.object)
          translate(p, shift);
  }
  return true;
}

}  // namespace floor_features
