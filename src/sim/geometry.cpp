// Ray casting against the simulator's analytic primitives (convex polyhedra and finite cylinders), and the
// classes of the surfaces hit.
#include "floor_features/sim/simulator.h"

#include "floor_features/common/angles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floor_features
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
// A ray is parallel to a plane when |n·d| is below this (d is not normalized, but never tiny).
constexpr double kParallel = 1e-15;
// cos(45 deg): faces whose normal is closer to world up than this are "top" faces.
constexpr double kTopFaceCos = 0.70710678118654752;

/// The part of a ray inside a convex solid: [t0, t1] with the outward normals of the faces where it enters
/// and leaves.
struct Interval
{
  double t0 = kInf;
  double t1 = -kInf;
  Eigen::Vector3d n0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d n1 = Eigen::Vector3d::Zero();
  bool valid() const { return t0 <= t1; }
};

bool mayHitSphere(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d)
{
  const Eigen::Vector3d w = p.bound_centre - o;
  const double dd = d.squaredNorm();
  const double wd = w.dot(d);
  const double dist2 = w.squaredNorm() - wd * wd / dd;
  return dist2 <= p.bound_radius_m * p.bound_radius_m;
}

Interval intersectPolyhedron(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d)
{
  Interval in;
  in.t0 = -kInf;
  in.t1 = kInf;
  for (const Eigen::Vector4d& plane : p.planes)
  {
    const Eigen::Vector3d n = plane.head<3>();
    const double denom = n.dot(d);
    const double num = plane[3] - n.dot(o);  // inside: t·denom <= num
    if (std::abs(denom) < kParallel)
    {
      if (num < 0.0)
        return Interval();
      continue;
    }
    const double t = num / denom;
    if (denom < 0.0)
    {
      if (t > in.t0)
      {
        in.t0 = t;
        in.n0 = n;
      }
    }
    else if (t < in.t1)
    {
      in.t1 = t;
      in.n1 = n;
    }
    if (in.t0 > in.t1)
      return Interval();
  }
  return in;
}

Interval intersectCylinder(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d)
{
  const Eigen::Vector3d& a = p.axis;
  const Eigen::Vector3d oc = o - p.axis_point;
  const double oa = oc.dot(a);
  const double da = d.dot(a);
  const Eigen::Vector3d o_perp = oc - oa * a;
  const Eigen::Vector3d d_perp = d - da * a;

  Interval in;
  // Side: |o_perp + t·d_perp|^2 = r^2.
  const double qa = d_perp.squaredNorm();
  const double qc = o_perp.squaredNorm() - p.radius_m * p.radius_m;
  if (qa < kParallel)
  {
    if (qc > 0.0)
      return Interval();
    in.t0 = -kInf;
    in.t1 = kInf;
  }
  else
  {
    const double qb = 2.0 * o_perp.dot(d_perp);
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0)
      return Interval();
    const double root = std::sqrt(disc);
    // Numerically stable roots.
    const double q = -0.5 * (qb + (qb >= 0.0 ? root : -root));
    double ta = q / qa;
    double tb = (q != 0.0) ? qc / q : -ta;
    if (ta > tb)
      std::swap(ta, tb);
    in.t0 = ta;
    in.t1 = tb;
    in.n0 = (o_perp + ta * d_perp).normalized();
    in.n1 = (o_perp + tb * d_perp).normalized();
  }
  // Caps: -h <= oa + t·da <= h.
  const double h = p.half_length_m;
  if (std::abs(da) < kParallel)
  {
    if (std::abs(oa) > h)
      return Interval();
  }
  else
  {
    double tc0 = (-h - oa) / da;
    double tc1 = (h - oa) / da;
    Eigen::Vector3d nc0 = -a;
    Eigen::Vector3d nc1 = a;
    if (tc0 > tc1)
    {
      std::swap(tc0, tc1);
      std::swap(nc0, nc1);
    }
    if (tc0 > in.t0)
    {
      in.t0 = tc0;
      in.n0 = nc0;
    }
    if (tc1 < in.t1)
    {
      in.t1 = tc1;
      in.n1 = nc1;
    }
  }
  if (!in.valid())
    return Interval();
  return in;
}

Interval intersect(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d)
{
  if (!mayHitSphere(p, o, d))
    return Interval();
  return p.shape == Primitive::Shape::kCylinder ? intersectCylinder(p, o, d) : intersectPolyhedron(p, o, d);
}

/// The level floor: the slab -50 m <= z <= 0 (thick enough that no cut reaches through it).
const Primitive& groundPrimitive()
{
  static const Primitive ground = []
  {
    Primitive g;
    g.shape = Primitive::Shape::kPolyhedron;
    g.planes = { Eigen::Vector4d(0.0, 0.0, 1.0, 0.0), Eigen::Vector4d(0.0, 0.0, -1.0, 50.0) };
    g.bound_centre = Eigen::Vector3d::Zero();
    g.bound_radius_m = kInf;
    g.top_rule = ClassRule::kBySlope;
    g.side_rule = ClassRule::kFixed;
    g.side_class = FloorClass::kObstacle;
    return g;
  }();
  return ground;
}

FloorClass byHeight(const TruthParams& truth, double height_m)
{
  if (height_m <= truth.floor_max_height_m)
    return FloorClass::kFloor;
  if (height_m <= truth.bump_max_height_m)
    return FloorClass::kBump;
  return FloorClass::kObstacle;
}

}  // namespace

FloorClass surfaceClass(const Scene& scene, const Primitive& primitive, const Eigen::Vector3d& normal)
{
  const bool top = normal.z() >= kTopFaceCos;
  const ClassRule rule = top ? primitive.top_rule : primitive.side_rule;
  switch (rule)
  {
    case ClassRule::kFixed:
      return top ? primitive.top_class : primitive.side_class;
    case ClassRule::kByHeight:
      return byHeight(scene.truth, primitive.height_m);
    case ClassRule::kBySlope:
    {
      const Eigen::Vector3d up = scene.truth.slope_relative_to_robot
                                     ? Eigen::Vector3d(scene.world_from_base.linear().col(2))
                                     : Eigen::Vector3d::UnitZ();
      const double slope_rad = angleBetweenVectors(normal, up);
      if (slope_rad < scene.truth.ramp_min_slope_rad)
        return FloorClass::kFloor;
      if (slope_rad <= scene.truth.ramp_max_slope_rad)
        return FloorClass::kRamp;
      return FloorClass::kObstacle;
    }
  }
  return FloorClass::kUnknown;
}

RayHit castRay(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min,
               double t_max)
{
  RayHit best;
  best.t = t_max;
  const Primitive* best_primitive = nullptr;

  // Ground minus the cuts: start where the ray enters the ground; while that point is inside a cut, move on to
  // where the ray leaves the cut (the exposed face is the cut's exit face, seen from inside).
  const Primitive& ground = groundPrimitive();
  const Interval g = intersectPolyhedron(ground, origin, direction);
  if (g.valid() && g.t1 > t_min && g.t0 < t_max)
  {
    thread_local std::vector<std::pair<Interval, const Primitive*>> cut_intervals;
    cut_intervals.clear();
    for (const Primitive& cut : scene.cuts)
    {
      const Interval c = intersect(cut, origin, direction);
      if (c.valid() && c.t1 > g.t0)
        cut_intervals.emplace_back(c, &cut);
    }
    double t = g.t0;
    Eigen::Vector3d n = g.n0;
    const Primitive* source = &ground;
    // Tolerance on "inside a cut" so that a ray through a cut's edge does not slip between two cuts.
    const double eps = 1e-9 * std::max(1.0, std::abs(t));
    bool moved = true;
    while (moved)
    {
      moved = false;
      for (const auto& [c, cut] : cut_intervals)
      {
        if (c.t0 <= t + eps && t < c.t1)
        {
          t = c.t1;
          n = -c.n1;
          source = cut;
          moved = true;
        }
      }
    }
    if (t < g.t1 && t > t_min && t < best.t)
    {
      best.hit = true;
      best.t = t;
      best.normal = n;
      best_primitive = source;
    }
  }

  for (const Primitive& solid : scene.solids)
  {
    const Interval s = intersect(solid, origin, direction);
    if (s.valid() && s.t0 > t_min && s.t0 < best.t)
    {
      best.hit = true;
      best.t = s.t0;
      best.normal = s.n0;
      best_primitive = &solid;
    }
  }

  if (best.hit)
  {
    best.normal.normalize();
    best.cls = surfaceClass(scene, *best_primitive, best.normal);
    best.object = best_primitive->object;
  }
  return best;
}

std::vector<std::uint8_t> classColours(const std::vector<std::uint8_t>& classes)
{
  std::vector<std::uint8_t> rgb(classes.size() * 3u);
  for (std::size_t i = 0; i < classes.size(); ++i)
  {
    const FloorClass c = classes[i] < kNumFloorClasses ? static_cast<FloorClass>(classes[i]) : FloorClass::kUnknown;
    const Rgb colour = floorClassColour(c);
    rgb[3 * i] = colour.r;
    rgb[3 * i + 1] = colour.g;
    rgb[3 * i + 2] = colour.b;
  }
  return rgb;
}

}  // namespace floor_features
