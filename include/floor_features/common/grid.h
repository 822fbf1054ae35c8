// Geometry of the robot-centric grid in base_footprint, in grid_map's conventions.
#pragma once

#include "floor_features/common/types.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace floor_features
{
/// A class id (FloorClass) per cell of a grid, in the layers' layout (rows x cols, column-major).
using ClassMatrix = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

/// Physical sanity of a cell edge [m], for every grid (the classifier's, the floor map's, the simulator's truth): no
/// depth camera resolves a floor finer than 2 mm, and a cell over 1 m is no map of where a wheel can go.
constexpr double kMinCellM = 0.002;
constexpr double kMaxCellM = 1.0;

/// A rectangular grid in base_footprint. Index convention as grid_map: cell (0,0) is at the +x,+y corner,
/// the row index grows toward -x, the column index toward -y. Layers are Eigen column-major matrices
/// of rows() x cols(), so a layer's data() is already grid_map's Float32MultiArray layout.
struct GridGeometry
{
  double resolution_m = 0.02;              ///< cell edge [m]
  double length_x_m = 3.5;                 ///< extent along x [m]
  double length_y_m = 3.0;                 ///< extent along y [m]
  Eigen::Vector2d center_m { 1.75, 0.0 };  ///< centre of the grid in base_footprint [m]

  /// Empty when usable, else what is wrong.
  std::string validate() const;

  int rows() const;  ///< cells along x
  int cols() const;  ///< cells along y

  /// Cell of a point in base_footprint [m]; false when outside the grid.
  bool cellOf(double x_m, double y_m, int& row, int& col) const
  {
    const double from_top_x = (center_m.x() + 0.5 * length_x_m - x_m) / resolution_m;
    const double from_left_y = (center_m.y() + 0.5 * length_y_m - y_m) / resolution_m;
    if (!(from_top_x >= 0.0) || !(from_left_y >= 0.0))
      return false;
    row = static_cast<int>(from_top_x);
    col = static_cast<int>(from_left_y);
    return row < rows() && col < cols();
  }

  /// Centre of a cell in base_footprint [m].
  Eigen::Vector2d cellCenter(int row, int col) const
  {
    return { center_m.x() + 0.5 * length_x_m - (row + 0.5) * resolution_m,
             center_m.y() + 0.5 * length_y_m - (col + 0.5) * resolution_m };
  }
};

/// A grid with grid_map-style named float layers (NaN = no data) and a class per cell. Every layer is
/// rows() x cols() of `geometry`, column-major, cell (0,0) at the +x,+y corner. What the layers are and in which
/// order is the derived type's: ClassifiedGrid (classifier/layers.h, layers::Index), FusedGrid
/// (mapper/floor_map.h, map_layers::Index).
struct LayeredGrid
{
  GridGeometry geometry;
  std::vector<std::string> layer_names;
  std::vector<Eigen::MatrixXf> layers;                ///< parallel to layer_names
  ClassMatrix classes;                                ///< FloorClass ids
  std::array<int, kNumFloorClasses> class_counts {};  ///< cells per FloorClass

  /// The layer of that name; throws std::out_of_range when there is none.
  const Eigen::MatrixXf& layer(const std::string& name) const;
};

}  // namespace floor_features
