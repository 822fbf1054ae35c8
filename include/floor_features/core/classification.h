// Floor classification (thesis chapter 5, then beyond it): every cell of a robot-centric grid becomes
// level floor, ramp, bump, obstacle or unknown.
#pragma once

#include "floor_features/core/grid.h"
#include "floor_features/core/types.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace floor_features
{
/// Every threshold is a physical quantity (DESIGN.md, Classification). Defaults are justified in the README.
struct ClassifierParams
{
  GridGeometry grid;
  // Tunable thresholds and sizes; the implementation documents each (units in the name).
  double bump_gradient_m = 0.010;      ///< short-range gradient above which a cell is a bump [m]
  double obstacle_gradient_m = 0.030;  ///< short-range gradient above which a cell is an obstacle [m]
  double smoothing_window_m = 0.60;    ///< edge of the floor-only mean filter (thesis: 30 cells) [m]
  double ramp_slope_min_rad = 0.044;   ///< long-range slope above which floor is ramp (~2.5 deg)
  double ramp_slope_max_rad = 0.157;   ///< ramps steeper than this are obstacles (~9 deg)
  double min_range_m = 0.0;            ///< points nearer the camera are ignored [m]
  double max_range_m = 4.5;            ///< points farther are ignored [m]
  double drop_depth_m = 0.05;          ///< points this far below the floor mark a drop or hole [m]
  double max_height_m = 2.0;           ///< points higher above the floor are ignored (ceiling, door frames) [m]
  int min_bump_cells = 3;              ///< smaller bump blobs are noise (thesis ch. 5) and become floor
  int fill_max_iterations = 10;        ///< isolated-hole fill iterations (thesis: until nothing changes)

  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// Time per stage of one frame [ms].
struct StageTimes
{
  double height_map_ms = 0.0;
  double fill_ms = 0.0;
  double gradient_ms = 0.0;
  double smooth_ms = 0.0;
  double classify_ms = 0.0;
  double total_ms = 0.0;
};

/// The classified grid, with grid_map-style named float layers (NaN = no data). Every layer is
/// rows() x cols() of `geometry`, column-major, cell (0,0) at the +x,+y corner.
struct ClassifiedGrid
{
  GridGeometry geometry;
  std::vector<std::string> layer_names;  ///< "elevation", "elevation_filled", "gradient", "elevation_smooth", "slope", "class", ...
  std::vector<Eigen::MatrixXf> layers;   ///< parallel to layer_names
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> classes;  ///< FloorClass ids
  std::array<int, kNumFloorClasses> class_counts{};
  StageTimes times;

  /// The layer of that name; throws std::out_of_range when there is none.
  const Eigen::MatrixXf& layer(const std::string& name) const;
};

/// Classifies frames. Holds preallocated buffers: after the first frame of a given geometry, no heap
/// allocation per frame. Not thread-safe; one per thread.
class FloorClassifier
{
public:
  /// Throws std::invalid_argument with ClassifierParams::validate()'s text when the parameters are bad.
  explicit FloorClassifier(const ClassifierParams& params = ClassifierParams());
  void setParams(const ClassifierParams& params);  ///< same contract as the constructor
  const ClassifierParams& params() const;

  /// Points in the optical frame, `base_from_camera` from the calibration.
  const ClassifiedGrid& classify(const OrganizedCloud& cloud, const Eigen::Isometry3d& base_from_camera);
  /// A depth image straight to classes, without building a cloud.
  const ClassifiedGrid& classify(const DepthImageView& depth, const CameraIntrinsics& intrinsics,
                                 const Eigen::Isometry3d& base_from_camera);
  /// All cells unknown (stale input, bad data): the safe answer.
  const ClassifiedGrid& unknownGrid();

  const ClassifiedGrid& result() const { return grid_; }

private:
  ClassifierParams params_;
  ClassifiedGrid grid_;
  // The implementation adds its buffers here.
};

}  // namespace floor_features
