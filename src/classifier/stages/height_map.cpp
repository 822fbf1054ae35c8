// Stage 1, the height map: see height_map.h.
#include "floor_features/classifier/stages/height_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floor_features
{
namespace classifier
{
namespace
{
template <typename DepthT>
inline float depthAt(const std::uint8_t* row_ptr, int col, float scale);
template <>
inline float depthAt<std::uint16_t>(const std::uint8_t* row_ptr, int col, float scale)
{
  std::uint16_t raw;
  __builtin_memcpy(&raw, row_ptr + static_cast<std::size_t>(col) * 2u, 2u);
  return raw == 0 ? kNaN : static_cast<float>(raw) * scale;
}
template <>
inline float depthAt<float>(const std::uint8_t* row_ptr, int col, float)
{
  float metres;
  __builtin_memcpy(&metres, row_ptr + static_cast<std::size_t>(col) * 4u, 4u);
  return (std::isfinite(metres) && metres > 0.0f) ? metres : kNaN;
}

/// Depths [lo_m, hi_m] whose squared range z^2 q (as the height map computes it) lies in [min_range2, max_range2] for
/// every q in [q_lo, q_hi]: z^2 q rounds monotonically in z and q, so the ends are found exactly, a few floats from
/// the square roots.
struct DepthBand
{
  float lo_m, hi_m;
};
DepthBand depthsInRange(float q_lo, float q_hi, float min_range2, float max_range2)
{
  constexpr float kInf = std::numeric_limits<float>::infinity();
  auto range2 = [](float z, float q) { return z * z * q; };
  float hi = std::sqrt(max_range2 / q_hi);
  while (hi > 0.0f && range2(hi, q_hi) > max_range2)
    hi = std::nextafter(hi, 0.0f);
  while (range2(std::nextafter(hi, kInf), q_hi) <= max_range2)
    hi = std::nextafter(hi, kInf);
  float lo = std::sqrt(min_range2 / q_lo);
  while (range2(lo, q_lo) < min_range2)
    lo = std::nextafter(lo, kInf);
  while (lo > 0.0f && range2(std::nextafter(lo, 0.0f), q_lo) >= min_range2)
    lo = std::nextafter(lo, 0.0f);
  return { lo, hi };
}

/// Whether a cloud's point is a return (the sensor covers its pixel), whatever its range.
inline bool returned(const Eigen::Vector3f& q)
{
  return q.z() > 0.0f && std::isfinite(q.x()) && std::isfinite(q.y());
}

/// The first and last column of a depth image's row with a return, from either end (mostly the image's edge pixels);
/// false: none.
template <typename DepthT>
bool rowReturnEnds(const std::uint8_t* data, int width, float scale, int& first, int& last)
{
  first = 0;
  while (first < width && !(depthAt<DepthT>(data, first, scale) > 0.0f))
    ++first;
  if (first == width)
    return false;
  for (last = width - 1; !(depthAt<DepthT>(data, last, scale) > 0.0f);)
    --last;
  return true;
}

/// The first and last column of an organized cloud's row with a return, as rowReturnEnds; false: none.
bool rowReturnEnds(const Eigen::Vector3f* row, int width, int& first, int& last)
{
  first = 0;
  while (first < width && !returned(row[first]))
    ++first;
  if (first == width)
    return false;
  for (last = width - 1; !returned(row[last]);)
    --last;
  return true;
}

/// The area of an image that returned points, row by row: columns [col_begin, col_end), rows [row_begin, row_end).
struct ReturnArea
{
  int width, height;
  int col_begin, col_end = 0, row_begin, row_end = 0;

  ReturnArea(int image_width, int image_height)
    : width(image_width), height(image_height), col_begin(image_width), row_begin(image_height)
  {
  }
  /// Row v returned points from column first to last.
  void addRow(int v, int first, int last)
  {
    col_begin = std::min(col_begin, first);
    col_end = std::max(col_end, last + 1);
    row_begin = std::min(row_begin, v);
    row_end = v + 1;
  }
  /// The image's size and this area into `view`.
  void into(ViewModel& view) const
  {
    view.intrinsics.width = width;
    view.intrinsics.height = height;
    view.valid_col_begin = col_begin;
    view.valid_col_end = col_end;
    view.valid_row_begin = row_begin;
    view.valid_row_end = row_end;
  }
};
}  // namespace

void HeightMap::allocate(GridShape shape)
{
  shape_ = shape;
  sums_.assign(static_cast<std::size_t>(shape.cells()), CellSums());
  changed_cells_.assign(sums_.size(), 0);
}

void HeightMap::finish(Eigen::MatrixXf& elevation_layer, Eigen::MatrixXf& point_count_layer)
{
  float* elevation = elevation_layer.data();
  float* point_count = point_count_layer.data();
  const int n = shape_.cells();
  float highest = -1.0f;
  for (int i = 0; i < n; ++i)
  {
    const CellSums& sums = sums_[i];
    elevation[i] = sums.count > 0 ? sums.z / static_cast<float>(sums.count) : kNaN;
    point_count[i] = static_cast<float>(sums.count);
    highest = std::max(highest, sums.count > 0 ? elevation[i] : -1.0f);
  }
  highest_m_ = highest;
}

template <typename DepthT>
void HeightMap::accumulateDepth(const GridGeometry& grid, const HeightMapParams& params, const DepthImageView& depth,
                                const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& base_from_camera,
                                ViewModel& view)
{
  const CellLocator locate(grid, shape_);
  const Eigen::Matrix3f rotation = base_from_camera.linear().cast<float>();
  const Eigen::Vector3f translation = base_from_camera.translation().cast<float>();
  const float inv_fx = static_cast<float>(1.0 / intrinsics.fx);
  const float inv_fy = static_cast<float>(1.0 / intrinsics.fy);
  const float cx = static_cast<float>(intrinsics.cx);
  const float cy = static_cast<float>(intrinsics.cy);
  const float min_range2 = static_cast<float>(params.min_range_m * params.min_range_m);
  const float max_range2 = static_cast<float>(params.max_range_m * params.max_range_m);
  const float max_height = static_cast<float>(params.max_height_m);
  const float scale = static_cast<float>(depth.depth_scale_m);
  ReturnArea area(depth.width, depth.height);
  column_rays_.resize(static_cast<std::size_t>(depth.width));  // allocates only when the width changes
  for (int u = 0; u < depth.width; ++u)
  {
    const float xu = (static_cast<float>(u) - cx) * inv_fx;
    column_rays_[static_cast<std::size_t>(u)] = { rotation.col(0) * xu, xu * xu };
  }
  const ColumnRay* columns = column_rays_.data();
  float xu2_min = std::numeric_limits<float>::infinity(), xu2_max = 0.0f;
  for (const ColumnRay& column : column_rays_)
  {
    xu2_min = std::min(xu2_min, column.xu2);
    xu2_max = std::max(xu2_max, column.xu2);
  }
  // Per pixel its cell (-1: none) and height, for the stages that go back to the pixels (pixel_bumps.h).
  pixel_cells_.resize(static_cast<std::size_t>(depth.width) * depth.height);  // allocates only on a new size
  pixel_heights_.resize(pixel_cells_.size());
  CellSums* sums = sums_.data();
  const int width = depth.width;
  // The rows in order, each pixel once: a pixel's base point is z (ray_u + ray_v) + t, the rotated ray's column part
  // from the table above and its row part once a row.
  for (int v = 0; v < depth.height; ++v)
  {
    const std::uint8_t* data = depth.data + static_cast<std::size_t>(v) * depth.step_bytes;
    const float yv = (static_cast<float>(v) - cy) * inv_fy;
    const Eigen::Vector3f ray_v = rotation.col(1) * yv + rotation.col(2);
    const float q_v = 1.0f + yv * yv;
    // The depths whose points lie in range whatever their column: the range test below only for the others.
    const DepthBand in_range = depthsInRange(q_v + xu2_min, q_v + xu2_max, min_range2, max_range2);
    int* cells = pixel_cells_.data() + static_cast<std::size_t>(v) * width;
    float* heights = pixel_heights_.data() + static_cast<std::size_t>(v) * width;
    std::fill(cells, cells + width, -1);  // no cell, until a pixel's point falls in one
    for (int u = 0; u < width; ++u)
    {
      const float z = depthAt<DepthT>(data, u, scale);
      if (!(z > 0.0f))
        continue;
      const ColumnRay& column = columns[u];
      // Out of range comes in whole regions of the image (the far floor): branches that are seldom mispredicted.
      if (!((z >= in_range.lo_m) & (z <= in_range.hi_m)))
      {
        const float range2 = z * z * (q_v + column.xu2);
        if (range2 < min_range2 || range2 > max_range2)
          continue;
      }
      const Eigen::Vector3f p = z * (column.ray_u + ray_v) + translation;
      const int i = locate.index(p.x(), p.y());
      // One branch for the height and grid tests together (they change at every object's edge).
      if (!(!(p.z() > max_height) & (i >= 0)))
        continue;
      CellSums& cell_sums = sums[i];
      cell_sums.z += p.z();
      cell_sums.z2 += p.z() * p.z();
      ++cell_sums.count;
      cells[u] = i;
      heights[u] = p.z();
    }
    int first = -1, last = -1;  // the row's first and last pixel the sensor covers, whatever the range
    if (rowReturnEnds<DepthT>(data, width, scale, first, last))
      area.addRow(v, first, last);
  }
  view.base_from_camera = base_from_camera;
  view.intrinsics = intrinsics;
  area.into(view);
}

bool HeightMap::fromDepth(const GridGeometry& grid, const HeightMapParams& params, const DepthImageView& depth,
                          const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& base_from_camera,
                          Eigen::MatrixXf& elevation, Eigen::MatrixXf& point_count, ViewModel& view)
{
  std::fill(sums_.begin(), sums_.end(), CellSums());
  if (depth.encoding == DepthEncoding::kUnsigned16)
    accumulateDepth<std::uint16_t>(grid, params, depth, intrinsics, base_from_camera, view);
  else
    accumulateDepth<float>(grid, params, depth, intrinsics, base_from_camera, view);
  finish(elevation, point_count);
  return view.valid_col_end > view.valid_col_begin;
}

bool HeightMap::fromCloud(const GridGeometry& grid, const HeightMapParams& params, const OrganizedCloud& cloud,
                          const Eigen::Isometry3d& base_from_camera, Eigen::MatrixXf& elevation,
                          Eigen::MatrixXf& point_count, ViewModel& view)
{
  std::fill(sums_.begin(), sums_.end(), CellSums());
  const CellLocator locate(grid, shape_);
  const Eigen::Matrix3f rotation = base_from_camera.linear().cast<float>();
  const Eigen::Vector3f translation = base_from_camera.translation().cast<float>();
  const float min_range2 = static_cast<float>(params.min_range_m * params.min_range_m);
  const float max_range2 = static_cast<float>(params.max_range_m * params.max_range_m);
  const float max_height = static_cast<float>(params.max_height_m);
  pixel_cells_.assign(cloud.points.size(), -1);  // allocates only on a new size
  pixel_heights_.resize(cloud.points.size());
  for (int v = 0; v < cloud.height; ++v)
  {
    const Eigen::Vector3f* row = cloud.points.data() + static_cast<std::size_t>(v) * cloud.width;
    for (int u = 0; u < cloud.width; ++u)
    {
      const Eigen::Vector3f& q = row[u];
      if (!returned(q))
        continue;
      const float range2 = q.squaredNorm();
      if (range2 < min_range2 || range2 > max_range2)
        continue;
      const Eigen::Vector3f p = rotation * q + translation;
      if (p.z() > max_height)
        continue;
      const int i = locate.index(p.x(), p.y());
      if (i < 0)
        continue;
      addPoint(i, p.z());
      const std::size_t k = static_cast<std::size_t>(v) * cloud.width + u;
      pixel_cells_[k] = i;
      pixel_heights_[k] = p.z();
    }
  }
  finish(elevation, point_count);
  return cloudView(params, cloud, base_from_camera, view);
}

bool HeightMap::cloudView(const HeightMapParams& params, const OrganizedCloud& cloud,
                          const Eigen::Isometry3d& base_from_camera, ViewModel& view) const
{
  if (!cloud.isOrganized())
    return false;
  // For the ray-based stages an organized cloud gives its pinhole back: column = fx x/z + cx (least squares on a
  // sparse sample of the points in range), and the image area that returned points.
  const float min_range2 = static_cast<float>(params.min_range_m * params.min_range_m);
  const float max_range2 = static_cast<float>(params.max_range_m * params.max_range_m);
  double su = 0, sa = 0, saa = 0, sau = 0, sv = 0, sb = 0, sbb = 0, sbv = 0;
  int samples = 0;
  for (int v = 0; v < cloud.height; v += 8)
  {
    const Eigen::Vector3f* row = cloud.points.data() + static_cast<std::size_t>(v) * cloud.width;
    for (int u = 0; u < cloud.width; u += 8)
    {
      const Eigen::Vector3f& q = row[u];
      const float range2 = q.squaredNorm();
      if (!returned(q) || range2 < min_range2 || range2 > max_range2)
        continue;
      const double a = q.x() / q.z();
      const double b = q.y() / q.z();
      su += u;
      sa += a;
      saa += a * a;
      sau += a * u;
      sv += v;
      sb += b;
      sbb += b * b;
      sbv += b * v;
      ++samples;
    }
  }
  if (samples < 20)
    return false;
  const double det_u = samples * saa - sa * sa;
  const double det_v = samples * sbb - sb * sb;
  if (!(det_u > 1e-9 && det_v > 1e-9))
    return false;
  ReturnArea area(cloud.width, cloud.height);
  for (int v = 0; v < cloud.height; ++v)
  {
    int first = -1, last = -1;
    if (rowReturnEnds(cloud.points.data() + static_cast<std::size_t>(v) * cloud.width, cloud.width, first, last))
      area.addRow(v, first, last);
  }
  view.base_from_camera = base_from_camera;
  view.intrinsics.fx = (samples * sau - sa * su) / det_u;
  view.intrinsics.cx = (su - view.intrinsics.fx * sa) / samples;
  view.intrinsics.fy = (samples * sbv - sb * sv) / det_v;
  view.intrinsics.cy = (sv - view.intrinsics.fy * sb) / samples;
  area.into(view);
  return view.intrinsics.fx > 1.0 && view.intrinsics.fy > 1.0 && area.col_end > area.col_begin;
}

void HeightMap::sumPixelsLeavingOut(const std::vector<int>& left_out, Eigen::MatrixXf& elevation,
                                    Eigen::MatrixXf& point_count)
{
  // Only the cells the left-out pixels fell in change: their sums again from their other pixels, in the order they
  // were added in, so the same sums as a height map of the frame without them.
  std::uint8_t* changed = changed_cells_.data();
  for (const int k : left_out)
  {
    int& cell = pixel_cells_[static_cast<std::size_t>(k)];
    if (cell >= 0)
    {
      changed[cell] = 1;
      sums_[static_cast<std::size_t>(cell)] = CellSums();
    }
    cell = -1;
  }
  const std::size_t pixels = pixel_cells_.size();
  for (std::size_t k = 0; k < pixels; ++k)
  {
    const int cell = pixel_cells_[k];
    if (cell >= 0 && changed[cell])  // seldom taken
      addPoint(cell, pixel_heights_[k]);
  }
  std::fill(changed_cells_.begin(), changed_cells_.end(), 0);
  finish(elevation, point_count);
}

bool HeightMap::leaveOut(const std::vector<int>& left_out, const DepthImageView& without, Eigen::MatrixXf& elevation,
                         Eigen::MatrixXf& point_count, ViewModel& view)
{
  sumPixelsLeavingOut(left_out, elevation, point_count);
  const float scale = static_cast<float>(without.depth_scale_m);
  ReturnArea area(without.width, without.height);
  for (int v = 0; v < without.height; ++v)
  {
    const std::uint8_t* data = without.data + static_cast<std::size_t>(v) * without.step_bytes;
    int first = -1, last = -1;
    const bool any = without.encoding == DepthEncoding::kUnsigned16
                         ? rowReturnEnds<std::uint16_t>(data, without.width, scale, first, last)
                         : rowReturnEnds<float>(data, without.width, scale, first, last);
    if (any)
      area.addRow(v, first, last);
  }
  area.into(view);
  return view.valid_col_end > view.valid_col_begin;
}

bool HeightMap::leaveOut(const std::vector<int>& left_out, const OrganizedCloud& without, const HeightMapParams& params,
                         const Eigen::Isometry3d& base_from_camera, Eigen::MatrixXf& elevation,
                         Eigen::MatrixXf& point_count, ViewModel& view)
{
  sumPixelsLeavingOut(left_out, elevation, point_count);
  return cloudView(params, without, base_from_camera, view);
}

void HeightMap::fromElevation(const Eigen::MatrixXf& elevation_in, Eigen::MatrixXf& elevation,
                              Eigen::MatrixXf& point_count_layer)
{
  pixel_cells_.clear();
  elevation = elevation_in;
  float* point_count = point_count_layer.data();
  const int n = shape_.cells();
  highest_m_ = -1.0;
  for (int i = 0; i < n; ++i)
  {
    sums_[i] = CellSums();
    if (std::isfinite(elevation_in.data()[i]))
    {
      addPoint(i, elevation_in.data()[i]);  // one sample: no spread to judge
      highest_m_ = std::max(highest_m_, static_cast<double>(elevation_in.data()[i]));
    }
    point_count[i] = static_cast<float>(sums_[i].count);
  }
}

}  // namespace classifier
}  // namespace floor_features
