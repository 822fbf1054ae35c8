// The classified grid as a nav_msgs/OccupancyGrid payload, ROS-free (images and map files: class_map.h).
#pragma once

#include "floor_features/classifier/layers.h"

#include <cstdint>
#include <vector>

namespace floor_features
{
/// Cost of each class in the occupancy grid (nav_msgs/OccupancyGrid: 0..100, -1 unknown). With
/// costmap_2d's static layer (trinary_costmap false) 100 is lethal and the others scale into its cost range.
struct CostmapValues
{
  std::int8_t floor = 0;
  std::int8_t ramp = 30;  ///< drivable with care (thesis: the planner decides speed and approach)
  std::int8_t bump = 60;  ///< drivable, better avoided (thesis ch. 5)
  std::int8_t obstacle = 100;
  std::int8_t unknown = -1;

  std::int8_t of(FloorClass c) const;
};

/// Occupancy-grid layout of a GridGeometry: x (width) along base x, y (height) along base y, data row-major
/// from the lower-left corner (min x, min y), which is `origin` [m].
struct OccupancyLayout
{
  int width = 0;   ///< cells along x (= geometry.rows())
  int height = 0;  ///< cells along y (= geometry.cols())
  double resolution_m = 0.0;
  double origin_x_m = 0.0;  ///< x of the lower-left corner of cell (0,0) of the occupancy grid [m]
  double origin_y_m = 0.0;
};
OccupancyLayout occupancyLayout(const GridGeometry& geometry);

/// Class ids -> occupancy values in OccupancyGrid order: data[iy * width + ix], ix along +x from min x,
/// iy along +y from min y. Reuses `data`'s storage.
void toOccupancyGrid(const ClassifiedGrid& grid, const CostmapValues& values, std::vector<std::int8_t>& data);

}  // namespace floor_features
