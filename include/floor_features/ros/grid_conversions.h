// Grids <-> ROS messages: grid_map-compatible GridMap both ways, and out an OccupancyGrid, an rgb class image, a
// coloured cloud. The layers are whatever the grid holds: the classifier's (ClassifiedGrid) or the fused map's
// (FusedGrid).
#pragma once

#include "floor_features/GridMap.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/mapper/costmap.h"
#include "floor_features/mapper/floor_map.h"

#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>

namespace floor_features
{
/// grid_map's layout: each layer a column-major Float32MultiArray with dim[0] "column_index" and
/// dim[1] "row_index"; the map's centre is `grid.geometry.center_m` in header.frame_id.
GridMapPtr toGridMapMessage(const LayeredGrid& grid, const std_msgs::Header& header);

/// The other way, for the floor map: a received GridMap (the classifier's, toGridMapMessage's layout) as the
/// observation FloorMap::fuse reads, its layers pointing into `msg`'s data, not copied: "class" (required),
/// "point_count", "height_sigma" and "elevation" when present with one value a cell. The grid must be in
/// `frame_id` (the mapper's ~base_frame). Empty when usable, else why not (then `obs` is partly filled).
std::string fromGridMapMessage(const GridMap& msg, const std::string& frame_id, GridObservation& obs);

/// OccupancyGrid with the map's x along base x and y along base y, origin at the (min x, min y) corner.
nav_msgs::OccupancyGridPtr toOccupancyGrid(const LayeredGrid& grid, const std_msgs::Header& header,
                                           const CostmapValues& costs = CostmapValues());
/// The same, of the cells of `layout` (mapper/costmap.h's toOccupancyGrid with a window).
nav_msgs::OccupancyGridPtr toOccupancyGrid(const LayeredGrid& grid, const OccupancyLayout& layout,
                                           const std_msgs::Header& header,
                                           const CostmapValues& costs = CostmapValues());
/// An OccupancyGrid of `layout` holding `data` (OccupancyGrid order, width x height cells).
nav_msgs::OccupancyGridPtr occupancyGridOf(const OccupancyLayout& layout, const std_msgs::Header& header,
                                           const std::vector<std::int8_t>& data);

/// rgb8 image of the classes seen from above, in the thesis's colours: row 0 = far edge (+x),
/// column 0 = left edge (+y), so the robot is at the bottom.
sensor_msgs::ImagePtr toClassImage(const LayeredGrid& grid, const std_msgs::Header& header);

/// x y z rgb cloud of the cells with data (z = elevation), coloured by class, for rviz.
sensor_msgs::PointCloud2Ptr toClassCloud(const LayeredGrid& grid, const std_msgs::Header& header);

}  // namespace floor_features
