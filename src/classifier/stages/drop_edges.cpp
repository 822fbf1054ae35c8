// Drops and the view's edges: see drop_edges.h.
#include "floor_features/classifier/stages/drop_edges.h"

#include "floor_features/classifier/stages/pixel_bumps.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floor_features
{
namespace classifier
{
namespace
{
// Where a floor cell's centre falls in the image the sensor covers: outside it, within the ragged border
// (a registered Kinect leaves blank bands up to sensor_band_max_px wide, and a cell's points may come from
// anywhere in its footprint), or well inside.
enum class ViewPlace
{
  kOutside,
  kBorder,
  kInside
};
struct ViewBounds
{
  Eigen::Isometry3d camera_from_base;
  CameraIntrinsics k;
  double focal, col_begin, col_end, row_begin, row_end, margin_px, resolution;
  ViewBounds(const ViewModel& view, const GridGeometry& grid, const DropParams& drops)
    : camera_from_base(view.base_from_camera.inverse()),
      k(view.intrinsics),
      focal(std::min(view.intrinsics.fx, view.intrinsics.fy)),
      margin_px(drops.image_margin_px),
      resolution(grid.resolution_m)
  {
    // A blank block wider than the sensor's band is the scene (the rows above a drop return nothing).
    const int band = drops.sensor_band_max_px;
    col_begin = view.valid_col_begin <= band ? view.valid_col_begin : 0;
    col_end = k.width - view.valid_col_end <= band ? view.valid_col_end : k.width;
    row_begin = view.valid_row_begin <= band ? view.valid_row_begin : 0;
    row_end = k.height - view.valid_row_end <= band ? view.valid_row_end : k.height;
  }
  ViewPlace place(const Eigen::Vector2d& floor_point) const
  {
    const Eigen::Vector3d in_camera = camera_from_base * Eigen::Vector3d(floor_point.x(), floor_point.y(), 0.0);
    if (!(in_camera.z() > 0.0))
      return ViewPlace::kOutside;
    const double u = k.fx * in_camera.x() / in_camera.z() + k.cx;
    const double v = k.fy * in_camera.y() / in_camera.z() + k.cy;
    if (u < col_begin || u > col_end - 1 || v < row_begin || v > row_end - 1)
      return ViewPlace::kOutside;
    const double margin = margin_px + 0.5 * focal * resolution / in_camera.z();
    const bool inside =
        !(u < col_begin + margin || u > col_end - 1 - margin || v < row_begin + margin || v > row_end - 1 - margin);
    return inside ? ViewPlace::kInside : ViewPlace::kBorder;
  }
};
}  // namespace

/// What the pixels beyond a gap show first: level floor, something off its level (lower: a wall going down; or
/// higher), or no return at all.
enum class ImageFloor
{
  kLevel,
  kOffLevel,
  kNone
};

/// A frontier cell whose rays sample level floor up to this much more sparsely than drop_min_sampling allows
/// is a drop edge only where an edge found with dense rays leads into it.
constexpr double kWeakSamplingFactor = 1.5;
/// The longest empty run along a ray that counts as evidence for sparser sampling [m].
constexpr double kMaxRayGapM = 0.5;
/// The Kinect v1's focal length, which sensor_band_max_px is the blank band of [px].
constexpr double kKinectFocalPx = 525.0;

void markDropEdges(GridShape g, const ClassifierParams& params, const ViewModel& view, const Eigen::MatrixXf& filled_m,
                   const Eigen::MatrixXf& point_counts, const Eigen::MatrixXf& sigma_m, double highest_m,
                   const FramePixels* pixels, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes, Scratch& scratch)
{
  const int rows = g.rows, cols = g.cols;
  const Eigen::Vector3d camera = view.base_from_camera.translation();
  const double camera_height = camera.z();
  if (!(camera_height > 0.05))
    return;
  const CameraIntrinsics& k = view.intrinsics;
  const double focal = std::min(k.fx, k.fy);
  const double resolution = params.grid.resolution_m;
  // The gap that counts as evidence is at least drop_probe_m long (fine cells are sparsely hit far away even
  // on level floor; a drop leaves a long gap).
  const double probe = std::max(resolution, params.drops.drop_probe_m);
  const int probe_cells = std::max(1, static_cast<int>(std::lround(probe / resolution)));
  const double max_spacing = params.drops.drop_min_sampling * probe;
  // The structured-light projector sits beside the camera: floor it cannot light returns nothing either,
  // so shadow from its viewpoint is excused too (Kinect v1 baseline 7.5 cm; both sides, sign varies).
  const double projector_baseline_m = 0.075;
  const Eigen::Vector3d camera_x_in_base = view.base_from_camera.linear().col(0);
  const Eigen::Vector3d sources[3] = { camera, camera + projector_baseline_m * camera_x_in_base,
                                       camera - projector_baseline_m * camera_x_in_base };
  const float* h = filled_m.data();
  const float* point_count = point_counts.data();
  float* hazard = hazard_codes.data();
  std::uint8_t* cls = classes.data();
  const float bump = static_cast<float>(params.thesis.bump_gradient_m);
  const CellLocator locate(params.grid, g);

  const ViewBounds bounds(view, params.grid, params.drops);

  // Candidates first (marking changes the classes the frontier test reads).
  int* frontier = scratch.b.data();
  int num_frontier = 0;
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const int i = r + c * rows;
      if (cls[i] != kUnknownId)
        continue;
      const bool next_to_drivable = (r > 0 && isDrivable(cls[i - 1])) || (r + 1 < rows && isDrivable(cls[i + 1])) ||
                                    (c > 0 && isDrivable(cls[i - rows])) || (c + 1 < cols && isDrivable(cls[i + rows]));
      if (next_to_drivable)
        frontier[num_frontier++] = i;
    }

  int* deferred = scratch.a.data();
  float* deferred_range = reinterpret_cast<float*>(scratch.a.data() + rows * cols);
  // Weakly sampled cells keep the point their rays were to be followed to, tested only beside an edge; the judging
  // passes below then keep in deferred_x whether each deferred cell is to be marked.
  float* deferred_x = reinterpret_cast<float*>(scratch.a.data() + 2 * rows * cols);
  float* deferred_y = reinterpret_cast<float*>(scratch.a.data() + 3 * rows * cols);
  int num_deferred = 0;
  auto markEdge = [&](int i, double range)
  {
    const int r = i % rows, c = i / rows;
    cls[i] = kObstacleId;
    hazard[i] = static_cast<float>(HazardCode::kDropEdge);
    // The edge itself is the danger (thesis: "the edges of stairs, going up and going down"), and depth
    // noise spills floor points a little past it: the drivable cells across the edge join it, for
    // drop_edge_margin_m and then for as long as they hold fewer points than level floor there would.
    const double expected_points = resolution * resolution * k.fx * k.fy * camera_height / (range * range * range);
    const int margin_cells = std::max(1, static_cast<int>(std::lround(params.drops.drop_edge_margin_m / resolution)));
    // The diagonals too, for the margin only: where the edge turns a corner its margin goes round it.
    const int steps[8][2] = { { -1, 0 }, { 1, 0 }, { 0, -1 }, { 0, 1 }, { -1, -1 }, { -1, 1 }, { 1, -1 }, { 1, 1 } };
    for (const auto& step : steps)
    {
      const bool diagonal = step[0] != 0 && step[1] != 0;
      int rr = r, cc = c;
      for (int k_back = 1; k_back <= (diagonal ? margin_cells : margin_cells + 2); ++k_back)
      {
        rr += step[0];
        cc += step[1];
        if (rr < 0 || cc < 0 || rr >= rows || cc >= cols)
          break;
        const int j = rr + cc * rows;
        if (!isDrivable(cls[j]) || (k_back > margin_cells && point_count[j] >= 0.5 * expected_points))
          break;
        cls[j] = kObstacleId;
        hazard[j] = static_cast<float>(HazardCode::kDropEdge);
      }
    }
  };

  // A gap behind something standing up is its shadow, not a drop: the floor point cannot be seen. A drivable
  // object (a cable, a mat) casts a shadow a few cm long, and it may lie right at a real drop's edge: its
  // shadow excuses the gap only where the rays find the floor again beyond the gap, level with the floor
  // before the object, no farther than the shadow the tallest bump could cast from there. A drop shows
  // lower floor there, or nothing.
  const double tan_ramp = std::tan(params.ramps.ramp_slope_max_rad);
  const double ray_step = std::max(0.5 * resolution, 0.01);
  struct Ray
  {
    Eigen::Vector2d from, unit;
    double distance;  // ground distance from the source to the edge point [m]
  };
  auto cell_on = [&](const Ray& ray, double s_m)
  {
    const Eigen::Vector2d q = ray.from + s_m * ray.unit;
    return locate.index(static_cast<float>(q.x()), static_cast<float>(q.y()));
  };
  // Mean height of the floor and ramp cells on the ray between s0 and s1 lower than below_m [m], or 0 (the
  // robot's floor).
  auto floor_on = [&](const Ray& ray, double s0, double s1, double below_m)
  {
    double sum = 0.0;
    int cells = 0;
    for (double s_m = std::max(0.0, s0); s_m < s1; s_m += 0.5 * resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j >= 0 && (cls[j] == kFloorId || cls[j] == kRampId) && std::isfinite(h[j]) && h[j] < below_m)
      {
        sum += h[j];
        ++cells;
      }
    }
    return cells > 0 ? sum / cells : 0.0;
  };
  // The first cells with data beyond the edge on the ray, pooled until they hold half the points one cell of
  // level floor would there and 2 at least (far away a fine cell holds one point or none), in min_cells cells or
  // more: their mean height, the sum of their predicted variances, and where that happened. False when the ray
  // leaves the grid or reaches end_m first.
  const float* sigma = sigma_m.data();
  struct Pooled
  {
    double mean_m = 0.0, var_m2 = 0.0, s_m = 0.0;
    int cells = 0;
  };
  auto pool_beyond =
      [&](const Ray& ray, double end_m, double eye_height, int min_cells, Pooled& out, bool* left_grid = nullptr)
  {
    out = Pooled();
    double sum = 0.0, points = 0.0;
    int last = -1;
    for (double s_m = ray.distance + 0.5 * resolution; s_m <= end_m; s_m += 0.5 * resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j < 0)
      {
        if (left_grid)
          *left_grid = true;
        return false;
      }
      if (j == last || !std::isfinite(h[j]) || point_count[j] == 0)
        continue;
      last = j;
      sum += static_cast<double>(h[j]) * point_count[j];
      points += point_count[j];
      out.var_m2 += static_cast<double>(sigma[j]) * sigma[j];
      ++out.cells;
      // Fewer than 2 points or min_cells cells never end the pool: the expected count is wanted only past them.
      if (points < 2.0 || out.cells < min_cells)
        continue;
      const double range = std::hypot(s_m, eye_height);
      const double expected = resolution * resolution * k.fx * k.fy * eye_height / (range * range * range);
      if (points >= std::max(2.0, 0.5 * expected))
      {
        out.mean_m = sum / points;
        out.s_m = s_m;
        return true;
      }
    }
    return false;
  };
  auto low_blocker_explains = [&](const Ray& ray, double source_z, double blocker_s, double floor_m)
  {
    const double eye_height = source_z - floor_m;
    const double tallest = params.regions.bump_max_height_m;
    const double shadowend = blocker_s * eye_height / std::max(0.05, eye_height - tallest) + 2.0 * resolution;
    // A point scattered into the shadow (noise off the object's top, spill past an edge) is no floor.
    Pooled pooled;
    if (!pool_beyond(ray, shadowend, eye_height, 1, pooled))
      return false;
    // Level, or lower by a bump's height at most (a mat's far side steps down to the floor it lies on).
    const double rise = pooled.mean_m - floor_m;
    const double allowance = params.regions.level_tolerance_m + (pooled.s_m - blocker_s) * tan_ramp;
    return rise <= allowance && rise >= -params.regions.bump_max_height_m - allowance;
  };
  // The ray from a source (camera or projector) to the edge point; false when the point is too near it.
  auto ray_to = [&](const Eigen::Vector2d& edge, const Eigen::Vector3d& source, Ray& ray)
  {
    ray.from = source.head<2>();
    const Eigen::Vector2d along = edge - ray.from;
    ray.distance = along.norm();
    if (!(ray.distance > 4.0 * resolution))
      return false;
    ray.unit = along / ray.distance;
    return true;
  };
  auto in_shadow = [&](const Ray& ray, const Eigen::Vector3d& source)
  {
    const double end = ray.distance - 1.5 * resolution;
    // Nothing in the grid stands higher than highest_m: the ray can only be blocked where it is lower.
    const double low_enough = ray.distance * (1.0 - (highest_m + params.drops.occlusion_margin_m) / source.z());
    for (double s_m = std::max(ray_step, low_enough); s_m < end; s_m += ray_step)
    {
      const int j = cell_on(ray, s_m);
      if (j < 0 || !std::isfinite(h[j]))
        continue;
      const double ray_z = source.z() * (1.0 - s_m / ray.distance);
      if (!(h[j] > bump && h[j] > ray_z - params.drops.occlusion_margin_m))
        continue;
      // The floor the object stands on: before it on the ray, leaving out its own top (a box's top is floor
      // to the classifier until its region is judged).
      const double floor_m = floor_on(ray, s_m - 1.0, s_m - 0.5 * resolution, h[j] - params.bumps.bump_min_height_m);
      if (h[j] - floor_m > params.regions.bump_max_height_m || low_blocker_explains(ray, source.z(), s_m, floor_m))
        return true;
    }
    return false;
  };
  // The cells right before the edge are left out above: level floor's noise there must not excuse a real
  // drop. A cable there is a bump, or its cells (which mix it with floor) stand out of the floor before it by
  // bump_min_height_m; it still casts a shadow a few fine cells long.
  auto bump_at_edge = [&](const Ray& ray, const Eigen::Vector3d& source)
  {
    // Two cells, and at fine cells as wide as the widest drivable cable (bump_max_height_m across) and the cell of
    // points its noise spills past its back: at 1 cm the cell right before a 20 mm cable's shadow holds that spill.
    const double zone = std::max(2.0 * resolution, params.regions.bump_max_height_m + resolution);
    const double floor_m = floor_on(ray, ray.distance - zone - 3.0 * resolution, ray.distance - zone,
                                    std::numeric_limits<double>::infinity());
    for (double s_m = ray.distance - zone; s_m < ray.distance; s_m += 0.5 * resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j < 0 || !std::isfinite(h[j]) || h[j] - floor_m > params.regions.bump_max_height_m)
        continue;
      if ((cls[j] == kBumpId || h[j] - floor_m > params.bumps.bump_min_height_m) &&
          low_blocker_explains(ray, source.z(), s_m, floor_m))
        return true;
    }
    return false;
  };

  // Active stereo: a texture hole. The floor before the gap and the floor the camera's ray finds again beyond
  // it, within texture_hole_max_m, are one level (level_tolerance_m and 3 sigmas of their noise): nothing
  // there dropped. A drop shows lower floor beyond, or nothing.
  const DepthNoiseModel pixel_noise = resolvePixelNoise(params.noise, k.fx);
  const double hole_max = pixel_noise.texture_hole_max_m;
  // The pixels that level floor beyond the gap would show, read from the depth image or the cloud, must agree: the
  // first returns among them are level floor (their height within 3 sigmas of the pixel's and the floor's noise, higher
  // by level_tolerance_m more), 2 of them. Where the ray leaves the grid (its side) within texture_hole_max_m, the
  // pixels alone decide: 2 level ones before any other is a hole, nothing is not. Where the cells beyond were level,
  // pixels off that level (2; one may be a stray) refuse the hole (a trench's far wall), none leave it a hole (a hole
  // stretched along the pixels' column).
  const int image_width = pixels && pixels->depth   ? pixels->depth->width
                          : pixels && pixels->cloud ? pixels->cloud->width
                                                    : 0;
  const int image_height = pixels && pixels->depth   ? pixels->depth->height
                           : pixels && pixels->cloud ? pixels->cloud->height
                                                     : 0;
  const bool image_heights = image_width > 1 && image_height > 1;
  const Eigen::Isometry3d camera_from_base = view.base_from_camera.inverse();
  // A pixel's height in base_footprint [m], NaN without a return.
  auto pixel_height = [&](int u, int v)
  {
    Eigen::Vector3d optical;
    if (pixels->depth)
    {
      const double z = pixels->depth->depthMetres(v, u);
      optical = Eigen::Vector3d((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z);
    }
    else
      optical = pixels->cloud->at(v, u).cast<double>();
    return optical.allFinite() && optical.z() > 0.0 ? (view.base_from_camera * optical).z()
                                                    : std::numeric_limits<double>::quiet_NaN();
  };
  // The side of a stereo camera's image is blank in a band as wide as the disparity at each row's range (f b / z, the
  // near rows' the widest), with stray returns in it: the frame's box of returns does not bound it. A cell whose pixel
  // lies in its row's blank run from the image's nearer side (at most 1 return in 4) is seen no better than the ragged
  // border: its evidence counts where an edge found inside leads. The run is the sensor's up to sensor_band_max_px at
  // a Kinect v1's focal length, scaled to this camera's: a band f b / z wide grows with f.
  const double side_band_max_px = params.drops.sensor_band_max_px * k.fx / kKinectFocalPx;
  auto in_side_band = [&](const Eigen::Vector2d& floor_point)
  {
    const Eigen::Vector3d q = camera_from_base * Eigen::Vector3d(floor_point.x(), floor_point.y(), 0.0);
    if (!image_heights || !(q.z() > 0.0))
      return false;
    const long u = std::lround(k.fx * q.x() / q.z() + k.cx), v = std::lround(k.fy * q.y() / q.z() + k.cy);
    const long from_side = std::min(u, image_width - 1 - u);
    if (v < 0 || v >= image_height || from_side < 0 || from_side >= side_band_max_px)
      return false;
    const long side = u == from_side ? 0 : image_width - 1, step = u == from_side ? 1 : -1;
    int returns = 0;
    for (long x = side; x != u + step; x += step)
      returns += std::isfinite(pixel_height(static_cast<int>(x), static_cast<int>(v))) ? 1 : 0;
    return 4 * returns <= from_side + 1;
  };
  // `strays`: off-level pixels let pass before 2 level ones (one pixel may be a stray where the cells beyond were
  // level already; none where the pixels alone decide).
  auto floor_in_image = [&](const Ray& ray, double from_m, double end_m, double floor_m, double floor_sigma_m,
                            double eye_height, int strays)
  {
    int level = 0, off_level = 0;
    long last_u = -1, last_v = -1;
    for (double s_m = from_m; s_m <= end_m; s_m += 0.5 * resolution)
    {
      const Eigen::Vector2d ground = ray.from + s_m * ray.unit;
      const Eigen::Vector3d q = camera_from_base * Eigen::Vector3d(ground.x(), ground.y(), floor_m);
      if (!(q.z() > 0.0))
        return ImageFloor::kNone;
      const long u = std::lround(k.fx * q.x() / q.z() + k.cx), v = std::lround(k.fy * q.y() / q.z() + k.cy);
      if (u < 0 || v < 0 || u >= image_width || v >= image_height)
        return ImageFloor::kNone;
      if (u == last_u && v == last_v)  // near pixels are finer than the steps: each counts once
        continue;
      last_u = u;
      last_v = v;
      const double height_m = pixel_height(static_cast<int>(u), static_cast<int>(v));
      if (!std::isfinite(height_m))
        continue;
      // Depth noise along the optical axis moves a point vertically by sigma_z H / z. Higher by level_tolerance_m
      // is level; lower only by the noise: at a grazing view a drop's far wall, seen d beyond its near edge along the
      // ray, lies only d H / range below it.
      const double pixel_sigma = pixel_noise.sigmaM(q.z()) * eye_height / std::max(q.z(), 0.1);
      const double noise = 3.0 * std::sqrt(pixel_sigma * pixel_sigma + floor_sigma_m * floor_sigma_m);
      if (!(height_m - floor_m <= params.regions.level_tolerance_m + noise && height_m - floor_m >= -noise))
      {
        if (++off_level > strays)
          return ImageFloor::kOffLevel;
      }
      else if (++level >= 2)
        return ImageFloor::kLevel;
    }
    return ImageFloor::kNone;
  };
  auto texture_hole = [&](const Ray& ray, double source_z)
  {
    double before_sum = 0.0, before_var = 0.0;
    int before = 0;
    for (double s_m = ray.distance - 0.3; s_m < ray.distance - 0.5 * resolution; s_m += resolution)
    {
      const int j = cell_on(ray, s_m);
      if (j >= 0 && (cls[j] == kFloorId || cls[j] == kRampId) && std::isfinite(h[j]))
      {
        before_sum += h[j];
        before_var += static_cast<double>(sigma[j]) * sigma[j];
        ++before;
      }
    }
    if (before < 3)
      return false;
    const double floor_m = before_sum / before;
    const double floor_sigma = std::sqrt(before_var) / before;
    // From the gap on, not from where the ray left the grid: cells of a lower level it crossed first, too few to pool,
    // show lower in the image too.
    auto pixels_beyond = [&](int strays)
    {
      return floor_in_image(ray, ray.distance + 0.5 * resolution, ray.distance + hole_max, floor_m, floor_sigma,
                            source_z - floor_m, strays);
    };
    Pooled pooled;
    bool left_grid = false;
    if (!pool_beyond(ray, ray.distance + hole_max, source_z - floor_m, 2, pooled, &left_grid))
      return image_heights && left_grid && pixels_beyond(0) == ImageFloor::kLevel;
    const double noise =
        3.0 * std::sqrt(before_var / (before * before) + pooled.var_m2 / (pooled.cells * pooled.cells));
    // The cells' means may hide a wall going down: the visible top of a trench's far wall, a few cm, pools with the
    // far lip into a cell within the noise of level. Its pixels are the first returns beyond the gap, and lie lower.
    return std::fabs(pooled.mean_m - floor_m) <= params.regions.level_tolerance_m + noise &&
           (!image_heights || pixels_beyond(1) != ImageFloor::kOffLevel);
  };

  // A gap the floor point `centre` [m] lies at is no drop: a shadow of something standing up between the eye (or
  // the projector) and it, or an active-stereo texture hole.
  auto excused = [&](const Eigen::Vector2d& centre)
  {
    for (const Eigen::Vector3d& source : sources)
    {
      Ray ray;
      if (ray_to(centre, source, ray) && (in_shadow(ray, source) || bump_at_edge(ray, source)))
        return true;
    }
    Ray ray;
    return hole_max > 0.0 && ray_to(centre, camera, ray) && texture_hole(ray, camera.z());
  };

  // The spacing drop_min_sampling allows for the run of empty cells the camera's ray through `cell` [m] crosses, less 3
  // of the sensor's sigmas along the ray. The cell with points that ends the run beyond must lie lower than the one
  // before it by level_tolerance_m and 3 sigmas of both: the top of a trench's far wall, a lower level. Else 0: level
  // floor beyond is a texture hole or a shadow (judged as before), and a run that reaches the grid's end, max_range_m,
  // the view's end or kMaxRayGapM has no measured length.
  const double max_range = params.height_map.max_range_m;
  // Beyond max_range (as hypot rounds it): within a margin far above hypot's rounding the squares decide, hypot only
  // near the limit.
  const double surely_within2 = (1.0 - 1e-9) * (1.0 - 1e-9) * max_range * max_range;
  auto beyond_max_range = [&](double s_m)
  { return s_m * s_m + camera_height * camera_height > surely_within2 && std::hypot(s_m, camera_height) > max_range; };
  auto ray_gap_limit = [&](const Eigen::Vector2d& cell)
  {
    Ray ray;
    if (!pixel_noise.active() || !ray_to(cell, camera, ray))
      return 0.0;
    // The first cell with points from the cell on, toward the camera (direction -1) or away (+1).
    auto run_end = [&](double direction, double& s_end, int& end_cell)
    {
      for (double step = 0.5 * resolution; step < kMaxRayGapM; step += 0.5 * resolution)
      {
        const double s_m = ray.distance + direction * step;
        const Eigen::Vector2d q = ray.from + s_m * ray.unit;
        const int j = locate.index(static_cast<float>(q.x()), static_cast<float>(q.y()));
        if (s_m <= 0.0 || j < 0 || beyond_max_range(s_m) || bounds.place(q) == ViewPlace::kOutside)
          return false;
        if (point_count[j] > 0 && std::isfinite(h[j]))
        {
          s_end = s_m;
          end_cell = j;
          return true;
        }
      }
      return false;
    };
    double s_near = 0.0, s_far = 0.0;
    int near_cell = -1, far_cell = -1;
    if (!run_end(-1.0, s_near, near_cell) || !run_end(1.0, s_far, far_cell))
      return 0.0;
    const double noise = std::sqrt(static_cast<double>(sigma[near_cell]) * sigma[near_cell] +
                                   static_cast<double>(sigma[far_cell]) * sigma[far_cell]);
    if (!(h[far_cell] < h[near_cell] - params.regions.level_tolerance_m - 3.0 * noise))
      return 0.0;
    const Eigen::Vector3d in_camera = camera_from_base * Eigen::Vector3d(cell.x(), cell.y(), 0.0);
    const double along_ray_sigma = pixel_noise.sigmaM(in_camera.z()) * in_camera.norm() / std::max(in_camera.z(), 0.1);
    // The run is measured between the two cells' centres: a cell less at each end.
    return params.drops.drop_min_sampling * (s_far - s_near - resolution - 3.0 * along_ray_sigma);
  };

  for (int k_cell = 0; k_cell < num_frontier; ++k_cell)
  {
    const int i = frontier[k_cell];
    const int r = i % rows;
    const int c = i / rows;
    const Eigen::Vector2d cell_centre = params.grid.cellCenter(r, c);
    // The floor would have gone on across the edge this cell shares with the drivable ones: the rays are
    // followed to there.
    Eigen::Vector2d toward_known = Eigen::Vector2d::Zero();
    if (r > 0 && isDrivable(cls[i - 1]))
      toward_known.x() += 1.0;  // the previous row is at +x
    if (r + 1 < rows && isDrivable(cls[i + 1]))
      toward_known.x() -= 1.0;
    if (c > 0 && isDrivable(cls[i - rows]))
      toward_known.y() += 1.0;
    if (c + 1 < cols && isDrivable(cls[i + rows]))
      toward_known.y() -= 1.0;
    const Eigen::Vector2d centre =
        cell_centre +
        (toward_known.norm() > 0.0 ? 0.49 * resolution * toward_known.normalized() : Eigen::Vector2d::Zero().eval());
    const Eigen::Vector3d floor_point(centre.x(), centre.y(), 0.0);
    const double range = (floor_point - camera).norm();
    if (range < std::max(params.height_map.min_range_m, params.drops.sensor_min_range_m) ||
        range > params.height_map.max_range_m - resolution)
      continue;
    // Rays sample level floor every range^2 / (f H) along the line of sight: only where that is well
    // below a cell does an empty cell mean "no floor" rather than "no ray happened to land here". Up to half as
    // sparse again the evidence is weak on its own: it counts where an edge found with dense rays leads (as in
    // the image's border, below), so an edge does not stop a cell short where the sampling crosses the limit.
    const double spacing = range * range / (focal * camera_height);
    // A longer gap along the ray is evidence at sparser sampling: the rows the rays come in cannot all have missed
    // it, once what the noise moves a point along its ray (3 sigmas) is taken off it.
    const double cell_limit = spacing > max_spacing ? std::max(max_spacing, ray_gap_limit(cell_centre)) : max_spacing;
    if (spacing > kWeakSamplingFactor * cell_limit)
      continue;
    const bool weak_sampling = spacing > cell_limit;
    if (probe_cells > 1)
    {
      // The gap must go on for the probe's length away from the floor.
      const int dr = toward_known.x() > 0.0 ? 1 : (toward_known.x() < 0.0 ? -1 : 0);  // away: +row is -x
      const int dc = toward_known.y() > 0.0 ? 1 : (toward_known.y() < 0.0 ? -1 : 0);
      bool long_gap = true;
      for (int k_out = 1; k_out < probe_cells && long_gap; ++k_out)
      {
        const int rr = r + dr * k_out, cc = c + dc * k_out;
        long_gap = rr >= 0 && cc >= 0 && rr < rows && cc < cols && !std::isfinite(h[rr + cc * rows]);
      }
      if (!long_gap)
        continue;
    }
    // The view test at the cell's own centre: the edge it shares with the floor may be inside the image
    // while the cell is outside (the side of the field of view). Within the ragged border the evidence is
    // weak on its own; it counts where an edge found inside leads.
    const ViewPlace place = bounds.place(cell_centre);
    if (place == ViewPlace::kOutside)
      continue;
    const bool inside_margin = place == ViewPlace::kInside && !in_side_band(cell_centre);
    if (weak_sampling)
    {
      // Negative: weakly sampled (one step from an edge of dense rays, never a chain of them), judged below.
      deferred[num_deferred] = i;
      deferred_x[num_deferred] = static_cast<float>(centre.x());
      deferred_y[num_deferred] = static_cast<float>(centre.y());
      deferred_range[num_deferred++] = static_cast<float>(-range);
      continue;
    }
    if (excused(centre))
      continue;
    if (inside_margin)
      markEdge(i, range);
    else
    {
      deferred[num_deferred] = i;
      deferred_range[num_deferred++] = static_cast<float>(range);
    }
  }
  // A 4-neighbour of cell i is a drop edge (`empty_only`: one of the edge's empty cells, not a drivable cell its margin
  // took).
  auto beside_edge = [&](int i, bool empty_only)
  {
    const auto edge = static_cast<float>(HazardCode::kDropEdge);
    return g.anyNeighbour4(i, i % rows, i / rows,
                           [&](int j) { return hazard[j] == edge && !(empty_only && std::isfinite(h[j])); });
  };
  // The edge goes on into weakly sampled cells beside it, one step; then into the border where it was found inside
  // it.
  // Judged all first, then marked: a weak cell beside one just marked must not follow it (no chain).
  for (int d = 0; d < num_deferred; ++d)
    if (deferred_range[d] < 0.0f)
      deferred_x[d] =
          beside_edge(deferred[d], false) && !excused(Eigen::Vector2d(deferred_x[d], deferred_y[d])) ? 1.0f : 0.0f;
  for (int d = 0; d < num_deferred; ++d)
    if (deferred_range[d] < 0.0f && deferred_x[d] > 0.0f)
      markEdge(deferred[d], -deferred_range[d]);
  // Into the border a step a pass, judged before any is marked, and from the empty cells of an edge only (not the
  // drivable ones its margin took): 4 steps cross the border's band from an edge found inside; they do not run along
  // it, as a margin going round each new cell's corners would carry them along the whole band.
  for (int pass = 0; pass < 4; ++pass)
  {
    for (int d = 0; d < num_deferred; ++d)
      if (deferred_range[d] > 0.0f)
        deferred_x[d] = cls[deferred[d]] == kUnknownId && beside_edge(deferred[d], true) ? 1.0f : 0.0f;
    for (int d = 0; d < num_deferred; ++d)
      if (deferred_range[d] > 0.0f && deferred_x[d] > 0.0f)
        markEdge(deferred[d], deferred_range[d]);
  }
}

void guardViewBorder(GridShape g, const GridGeometry& grid, const DropParams& drops, const ViewModel& view,
                     ClassMatrix& classes, Eigen::MatrixXf& hazard_codes, Scratch& scratch)
{
  const int rows = g.rows, cols = g.cols;
  // Beyond the thesis, for the person on the chair: an obstacle that reaches the ragged border of the image
  // goes on beyond it. The drivable cells beside it within the border, partly seen, may hold its unseen part
  // (a wall's foot where the side of the view cuts it): floor and ramp cells there join it, for two cells
  // along the border.
  std::uint8_t* cls = classes.data();
  float* hazard = hazard_codes.data();
  int* grow = scratch.b.data();
  float* grow_hazard = reinterpret_cast<float*>(scratch.a.data());
  const ViewBounds bounds(view, grid, drops);
  for (int pass = 0; pass < 2; ++pass)
  {
    int num_grow = 0;
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r)
      {
        const int i = r + c * rows;
        if (!isLevelCandidate(cls[i]))  // floor and ramp: a bump stays a bump
          continue;
        int obstacle = -1;
        for (int j : g.neighbours4(i, r, c))
          if (j >= 0 && cls[j] == kObstacleId)
            obstacle = j;
        if (obstacle < 0 || bounds.place(grid.cellCenter(r, c)) != ViewPlace::kBorder)
          continue;
        grow_hazard[num_grow] = hazard[obstacle];
        grow[num_grow++] = i;
      }
    for (int k = 0; k < num_grow; ++k)
    {
      cls[grow[k]] = kObstacleId;
      hazard[grow[k]] = grow_hazard[k];
    }
    if (num_grow == 0)
      break;
  }
}

}  // namespace classifier
}  // namespace floor_features
