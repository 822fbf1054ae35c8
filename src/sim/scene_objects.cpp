// The objects of a scene file (box, cable, cylinder, wall, ramp, stairs, hole, drop) as the primitives they become:
// the primitive builders (local frame -> world) and each type's fields.
#include "floor_features/common/angles.h"

#include "scene_internal.h"

#include <cmath>

namespace floor_features
{
namespace scene_detail
{
namespace
{
// Cuts reach this high above the floor so that they remove the ground's top face cleanly [m].
constexpr double kCutTopM = 1.0;

// ---- Primitive builders (local frame -> world) ---------------------------------------------------------

Primitive polyhedron(const Eigen::Isometry3d& world_from_local, const std::vector<Eigen::Vector4d>& local_planes,
                     const Eigen::Vector3d& local_min, const Eigen::Vector3d& local_max)
{
  Primitive p;
  p.shape = Primitive::Shape::kPolyhedron;
  for (const Eigen::Vector4d& lp : local_planes)
  {
    const Eigen::Vector3d n_local = lp.head<3>().normalized();
    const double offset_local = lp[3] / lp.head<3>().norm();
    const Eigen::Vector3d n = world_from_local.linear() * n_local;
    p.planes.emplace_back(n.x(), n.y(), n.z(), offset_local + n.dot(world_from_local.translation()));
  }
  // The polyhedra here lie inside the local box [local_min, local_max].
  p.bound_centre = world_from_local * (0.5 * (local_min + local_max));
  p.bound_radius_m = 0.5 * (local_max - local_min).norm() + 1e-6;
  return p;
}

Primitive box(const Eigen::Isometry3d& world_from_local, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  return polyhedron(
      world_from_local,
      { Eigen::Vector4d(1, 0, 0, hi.x()), Eigen::Vector4d(-1, 0, 0, -lo.x()), Eigen::Vector4d(0, 1, 0, hi.y()),
        Eigen::Vector4d(0, -1, 0, -lo.y()), Eigen::Vector4d(0, 0, 1, hi.z()), Eigen::Vector4d(0, 0, -1, -lo.z()) },
      lo, hi);
}

Primitive cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius_m, double half_length_m)
{
  Primitive p;
  p.shape = Primitive::Shape::kCylinder;
  p.axis_point = centre;
  p.axis = axis.normalized();
  p.radius_m = radius_m;
  p.half_length_m = half_length_m;
  p.bound_centre = centre;
  p.bound_radius_m = std::hypot(radius_m, half_length_m) + 1e-6;
  return p;
}

Eigen::Isometry3d planarPose(double x, double y, double z, double yaw_rad)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

}  // namespace

void setRules(Primitive& p, ClassRule top, FloorClass top_class, ClassRule side, FloorClass side_class)
{
  p.top_rule = top;
  p.top_class = top_class;
  p.side_rule = side;
  p.side_class = side_class;
}

Built buildObject(Fields& f, const std::string& type)
{
  Built b;
  const double yaw = f.number("yaw_deg", 0.0) * kDegToRad;
  if (type == "box")
  {
    // A box of any size and pose; `at_m` is its bottom centre, `z_m` the height of its bottom.
    const Eigen::VectorXd at = f.vector("at_m", 2);
    const Eigen::VectorXd size = f.vector("size_m", 3);
    if ((size.array() <= 0.0).any())
      throw SceneError(f.where() + ": 'size_m' must be positive");
    const double z = f.number("z_m", 0.0);
    Eigen::Isometry3d pose = planarPose(at[0], at[1], z, yaw);
    pose.linear() =
        pose.linear() *
        Eigen::AngleAxisd(f.number("pitch_deg", 0.0) * kDegToRad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
        Eigen::AngleAxisd(f.number("roll_deg", 0.0) * kDegToRad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d lo(-0.5 * size[0], -0.5 * size[1], 0.0);
    const Eigen::Vector3d hi(0.5 * size[0], 0.5 * size[1], size[2]);
    Primitive p = box(pose, lo, hi);
    double top = -1e9;
    for (int i = 0; i < 8; ++i)
      top = std::max(
          top, (pose * Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()))
                   .z());
    p.height_m = top - z;
    setRules(p, ClassRule::kByHeight, FloorClass::kObstacle, ClassRule::kByHeight, FloorClass::kObstacle);
    b.solids.push_back(p);
  }
  else if (type == "cable")
  {
    // A cable (or pipe) lying on the floor from `from_m` to `to_m`.
    const Eigen::VectorXd from = f.vector("from_m", 2);
    const Eigen::VectorXd to = f.vector("to_m", 2);
    const double r = f.positive("radius_m", 0.0, true);
    const double z = f.number("z_m", 0.0);
    const Eigen::Vector3d a(from[0], from[1], z + r);
    const Eigen::Vector3d c(to[0], to[1], z + r);
    if ((c - a).norm() < 1e-6)
      throw SceneError(f.where() + ": 'from_m' and 'to_m' must differ");
    Primitive p = cylinder(0.5 * (a + c), c - a, r, 0.5 * (c - a).norm());
    p.height_m = 2.0 * r;
    setRules(p, ClassRule::kByHeight, FloorClass::kObstacle, ClassRule::kByHeight, FloorClass::kObstacle);
    b.solids.push_back(p);
  }
  else if (type == "cylinder")
  {
    // An upright cylinder (a barrel, a post).
    const Eigen::VectorXd at = f.vector("at_m", 2);
    const double r = f.positive("radius_m", 0.0, true);
    const double h = f.positive("height_m", 0.0, true);
    const double z = f.number("z_m", 0.0);
    Primitive p = cylinder(Eigen::Vector3d(at[0], at[1], z + 0.5 * h), Eigen::Vector3d::UnitZ(), r, 0.5 * h);
    p.height_m = h;
    setRules(p, ClassRule::kByHeight, FloorClass::kObstacle, ClassRule::kByHeight, FloorClass::kObstacle);
    b.solids.push_back(p);
  }
  else if (type == "wall")
  {
    const Eigen::VectorXd from = f.vector("from_m", 2);
    const Eigen::VectorXd to = f.vector("to_m", 2);
    const double thickness = f.positive("thickness_m", 0.1);
    const double h = f.positive("height_m", 2.5);
    const double z = f.number("z_m", -1.0);  // walls reach below the floor so holes next to them stay closed
    const Eigen::Vector2d a(from[0], from[1]);
    const Eigen::Vector2d c(to[0], to[1]);
    const double length = (c - a).norm();
    if (length < 1e-6)
      throw SceneError(f.where() + ": 'from_m' and 'to_m' must differ");
    const Eigen::Vector2d mid = 0.5 * (a + c);
    const Eigen::Isometry3d pose = planarPose(mid.x(), mid.y(), 0.0, std::atan2(c.y() - a.y(), c.x() - a.x()));
    Primitive p = box(pose, Eigen::Vector3d(-0.5 * length, -0.5 * thickness, z),
                      Eigen::Vector3d(0.5 * length, 0.5 * thickness, h));
    p.height_m = h;
    setRules(p, ClassRule::kFixed, FloorClass::kObstacle, ClassRule::kFixed, FloorClass::kObstacle);
    b.solids.push_back(p);
  }
  else if (type == "ramp")
  {
    // Local frame: origin at the middle of the ramp's start edge, x along the direction of travel.
    // up: rises from the floor to `rise` over `length_m`, then a level landing at the top.
    // down: descends below the floor (a cut), then a level landing at the bottom.
    const Eigen::VectorXd at = f.vector("at_m", 2);
    const std::string direction = f.text("direction", "up");
    const double length = f.positive("length_m", 0.0, true);
    const double width = f.positive("width_m", 1.0);
    const double landing = f.number("landing_m", 1.0);
    if (landing < 0.0)
      throw SceneError(f.where() + ": 'landing_m' must not be negative");
    double slope;
    if (f.has("slope_deg") == f.has("rise_m"))
      throw SceneError(f.where() + ": give exactly one of 'slope_deg' and 'rise_m'");
    if (f.has("slope_deg"))
      slope = f.positive("slope_deg", 0.0) * kDegToRad;
    else
      slope = std::atan2(f.positive("rise_m", 0.0), length);
    if (!(slope < 80.0 * kDegToRad))
      throw SceneError(f.where() + ": the slope must be below 80 deg");
    const double rise = length * std::tan(slope);
    const double s = std::sin(slope);
    const double c = std::cos(slope);
    const double hw = 0.5 * width;
    const Eigen::Isometry3d pose = planarPose(at[0], at[1], f.number("z_m", 0.0), yaw);
    if (direction == "up")
    {
      Primitive wedge =
          polyhedron(pose,
                     { Eigen::Vector4d(0, 0, -1, 0), Eigen::Vector4d(-s, 0, c, 0), Eigen::Vector4d(1, 0, 0, length),
                       Eigen::Vector4d(0, 1, 0, hw), Eigen::Vector4d(0, -1, 0, hw) },
                     Eigen::Vector3d(0, -hw, 0), Eigen::Vector3d(length, hw, rise));
      wedge.height_m = rise;
      setRules(wedge, ClassRule::kBySlope, FloorClass::kRamp, ClassRule::kFixed, FloorClass::kObstacle);
      b.solids.push_back(wedge);
      if (landing > 0.0)
      {
        Primitive top = box(pose, Eigen::Vector3d(length, -hw, 0.0), Eigen::Vector3d(length + landing, hw, rise));
        top.height_m = rise;
        setRules(top, ClassRule::kBySlope, FloorClass::kFloor, ClassRule::kFixed, FloorClass::kObstacle);
        b.solids.push_back(top);
      }
    }
    else if (direction == "down")
    {
      Primitive wedge =
          polyhedron(pose,
                     { Eigen::Vector4d(-s, 0, -c, 0), Eigen::Vector4d(0, 0, 1, kCutTopM), Eigen::Vector4d(-1, 0, 0, 0),
                       Eigen::Vector4d(1, 0, 0, length), Eigen::Vector4d(0, 1, 0, hw), Eigen::Vector4d(0, -1, 0, hw) },
                     Eigen::Vector3d(0, -hw, -rise), Eigen::Vector3d(length, hw, kCutTopM));
      setRules(wedge, ClassRule::kBySlope, FloorClass::kRamp, ClassRule::kFixed, FloorClass::kObstacle);
      b.cuts.push_back(wedge);
      if (landing > 0.0)
      {
        Primitive bottom =
            box(pose, Eigen::Vector3d(length, -hw, -rise), Eigen::Vector3d(length + landing, hw, kCutTopM));
        setRules(bottom, ClassRule::kBySlope, FloorClass::kFloor, ClassRule::kFixed, FloorClass::kObstacle);
        b.cuts.push_back(bottom);
      }
    }
    else
      throw SceneError(f.where() + ": 'direction' must be up or down");
  }
  else if (type == "stairs")
  {
    // Local frame: origin at the middle of the first edge (the foot of the first riser going up, the first
    // nosing going down), x along the direction of travel. `count` risers; the last one leads to a landing.
    const Eigen::VectorXd at = f.vector("at_m", 2);
    const std::string direction = f.text("direction", "up");
    const double rise = f.positive("rise_m", 0.18);
    const double tread = f.positive("tread_m", 0.28);
    const int count = f.integer("count", 0, true);
    if (count < 1 || count > 100)
      throw SceneError(f.where() + ": 'count' must be 1..100");
    const double width = f.positive("width_m", 1.2);
    const double landing = f.positive("landing_m", 1.5);
    // Treads cannot be reached by a wheelchair: obstacle by default. The thesis's classifier marks them
    // level floor with obstacle edges (fig. 57); `tread_class: floor` scores against that.
    const FloorClass tread_class = classFromName(f.text("tread_class", "obstacle"), f.where());
    const double hw = 0.5 * width;
    const double end = (count - 1) * tread + landing;
    const Eigen::Isometry3d pose = planarPose(at[0], at[1], f.number("z_m", 0.0), yaw);
    for (int k = 1; k <= count; ++k)
    {
      const double x0 = (k - 1) * tread;
      if (direction == "up")
      {
        Primitive step = box(pose, Eigen::Vector3d(x0, -hw, 0.0), Eigen::Vector3d(end, hw, k * rise));
        setRules(step, ClassRule::kFixed, tread_class, ClassRule::kFixed, FloorClass::kObstacle);
        step.height_m = k * rise;
        b.solids.push_back(step);
      }
      else if (direction == "down")
      {
        Primitive step = box(pose, Eigen::Vector3d(x0, -hw, -k * rise), Eigen::Vector3d(end, hw, kCutTopM));
        setRules(step, ClassRule::kFixed, tread_class, ClassRule::kFixed, FloorClass::kObstacle);
        b.cuts.push_back(step);
      }
      else
        throw SceneError(f.where() + ": 'direction' must be up or down");
    }
  }
  else if (type == "hole")
  {
    const Eigen::VectorXd at = f.vector("at_m", 2);
    const Eigen::VectorXd size = f.vector("size_m", 2);
    if ((size.array() <= 0.0).any())
      throw SceneError(f.where() + ": 'size_m' must be positive");
    const double depth = f.positive("depth_m", 1.0);
    Primitive p = box(planarPose(at[0], at[1], 0.0, yaw), Eigen::Vector3d(-0.5 * size[0], -0.5 * size[1], -depth),
                      Eigen::Vector3d(0.5 * size[0], 0.5 * size[1], kCutTopM));
    setRules(p, ClassRule::kFixed, FloorClass::kObstacle, ClassRule::kFixed, FloorClass::kObstacle);
    b.cuts.push_back(p);
  }
  else if (type == "drop")
  {
    // A drop-off: the floor ends at the edge through `at_m`, across the direction `yaw_deg`, and continues
    // `depth_m` lower for `length_m`.
    const Eigen::VectorXd at = f.vector("at_m", 2);
    const double width = f.positive("width_m", 10.0);
    const double length = f.positive("length_m", 10.0);
    const double depth = f.positive("depth_m", 1.0);
    Primitive p = box(planarPose(at[0], at[1], 0.0, yaw), Eigen::Vector3d(0.0, -0.5 * width, -depth),
                      Eigen::Vector3d(length, 0.5 * width, kCutTopM));
    setRules(p, ClassRule::kFixed, FloorClass::kObstacle, ClassRule::kFixed, FloorClass::kObstacle);
    b.cuts.push_back(p);
  }
  else
    throw SceneError(f.where() + ": unknown object type '" + type +
                     "' (box, cable, cylinder, wall, ramp, stairs, hole, drop)");
  return b;
}

}  // namespace scene_detail
}  // namespace floor_features
