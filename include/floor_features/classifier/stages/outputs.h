// Outputs: the classes decided, the layers that carry them for grid_map, the costmap and rviz (the class as a
// float, the slope and uphill direction of ramp cells) and the count of each class.
#pragma once

#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>

#include <array>

namespace floor_features
{
namespace classifier
{
/// `ramp_slope_rad` and `ramp_direction_rad` (uphill, atan2(y, x) in base_footprint, of `smooth_m`; against
/// gravity `uphill_rad`, classification::levelSlopes's, when given) on ramp cells, NaN elsewhere; `class_layer` the
/// class id of every cell.
void writeClassLayers(GridShape g, const ClassMatrix& classes, const Eigen::MatrixXf& slope_rad,
                      const Eigen::MatrixXf& smooth_m, const Eigen::MatrixXf* uphill_rad,
                      Eigen::MatrixXf& ramp_slope_rad, Eigen::MatrixXf& ramp_direction_rad,
                      Eigen::MatrixXf& class_layer);
/// Cells per class id (ids past the last class count as the last).
void countClasses(const ClassMatrix& classes, std::array<int, kNumFloorClasses>& counts);

}  // namespace classifier
}  // namespace floor_features
