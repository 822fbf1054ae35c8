// Stage 1, the height map (thesis step 1): every point with a return becomes a point in base_footprint and
// adds to the sums of the cell it falls in; a cell's height is the mean of its points. The sums stay for the
// stages that judge a cell's spread and its number of points (cell_noise.h), and the image area that returned
// points is what the ray-based stages (drop_edges.h, shadows.h) need to know of the view.
#pragma once

#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace floor_features
{
namespace classifier
{
class HeightMap
{
public:
  /// Sizes the sums for the grid (the only allocation; the column rays grow with the first frame of a width).
  void allocate(GridShape shape);

  /// A depth image straight to the layers: `elevation` (mean z [m], NaN: no points) and `point_count`; `view` the
  /// camera, its intrinsics and the image area that returned points. Points nearer than min_range_m, farther than
  /// max_range_m or higher than max_height_m are left out. True when any pixel returned (the view is usable).
  bool fromDepth(const GridGeometry& grid, const HeightMapParams& params, const DepthImageView& depth,
                 const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& base_from_camera,
                 Eigen::MatrixXf& elevation, Eigen::MatrixXf& point_count, ViewModel& view);
  /// Points in the optical frame to the layers, as fromDepth(). An organized cloud gives its pinhole back
  /// (column = fx x / z + cx, least squares on a sparse sample) for `view`; true when that view is usable.
  bool fromCloud(const GridGeometry& grid, const HeightMapParams& params, const OrganizedCloud& cloud,
                 const Eigen::Isometry3d& base_from_camera, Eigen::MatrixXf& elevation, Eigen::MatrixXf& point_count,
                 ViewModel& view);
  /// The height map of the last depth image or cloud without the pixels `left_out` (v * width + u), as fromDepth() or
  /// fromCloud() of `without` (that frame with no return at them) would build it, without mapping its pixels again:
  /// the same sums, the view's image area (and a cloud's pinhole) from `without`. True when the view is usable.
  bool leaveOut(const std::vector<int>& left_out, const DepthImageView& without, Eigen::MatrixXf& elevation,
                Eigen::MatrixXf& point_count, ViewModel& view);
  /// The same for a cloud, whose pinhole is fitted again (`params`, `base_from_camera` as fromCloud() takes them).
  bool leaveOut(const std::vector<int>& left_out, const OrganizedCloud& without, const HeightMapParams& params,
                const Eigen::Isometry3d& base_from_camera, Eigen::MatrixXf& elevation, Eigen::MatrixXf& point_count,
                ViewModel& view);
  /// A given height map (NaN = no data): one sample a cell with data, so no spread to judge.
  void fromElevation(const Eigen::MatrixXf& elevation_in, Eigen::MatrixXf& elevation, Eigen::MatrixXf& point_count);

  /// Per cell: the sums of its points' heights, squared heights and the count.
  const std::vector<CellSums>& sums() const { return sums_; }
  /// The highest cell's mean height [m] (-1: none): nothing in the grid stands higher, the hole fill included.
  double highestM() const { return highest_m_; }
  /// Per pixel of the last depth image or cloud (row-major, v * width + u): the cell its point fell in (-1: none,
  /// or filtered out) and its height [m]; empty after fromElevation().
  const std::vector<int>& pixelCells() const { return pixel_cells_; }
  const std::vector<float>& pixelHeights() const { return pixel_heights_; }

private:
  template <typename DepthT>
  void accumulateDepth(const GridGeometry& grid, const HeightMapParams& params, const DepthImageView& depth,
                       const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& base_from_camera, ViewModel& view);
  void finish(Eigen::MatrixXf& elevation, Eigen::MatrixXf& point_count);
  /// An organized cloud's pinhole and image area into `view`; true when usable.
  bool cloudView(const HeightMapParams& params, const OrganizedCloud& cloud, const Eigen::Isometry3d& base_from_camera,
                 ViewModel& view) const;
  /// The sums again from the pixels' cells and heights, `left_out` no longer in a cell.
  void sumPixelsLeavingOut(const std::vector<int>& left_out, Eigen::MatrixXf& elevation, Eigen::MatrixXf& point_count);
  void addPoint(int cell, float z_m)
  {
    CellSums& s = sums_[static_cast<std::size_t>(cell)];
    s.z += z_m;
    s.z2 += z_m * z_m;
    ++s.count;
  }

  GridShape shape_;
  std::vector<CellSums> sums_;               // per cell
  std::vector<std::uint8_t> changed_cells_;  // per cell, 0 but within sumPixelsLeavingOut()
  std::vector<int> pixel_cells_;             // per pixel, sized on the first frame of a size
  std::vector<float> pixel_heights_;         // per pixel [m]
  double highest_m_ = -1.0;
  /// Per image column u: the rotated column part of the ray, xu R.col(0), and xu^2, with xu = (u - cx) / fx.
  struct ColumnRay
  {
    Eigen::Vector3f ray_u;
    float xu2;
  };
  std::vector<ColumnRay> column_rays_;  // sized on the first frame of a width
};

}  // namespace classifier
}  // namespace floor_features
