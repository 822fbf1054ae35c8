// ClassifiedGrid -> ROS messages: grid_map-compatible GridMap, an rgb class image, a coloured cloud.
#pragma once

#include "floor_features/GridMap.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/mapper/costmap.h"

#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>

namespace floor_features
{
/// grid_map's layout: each layer a column-major Float32MultiArray with dim[0] "column_index" and
/// dim[1] "row_index"; the map's centre is `grid.geometry.center_m` in header.frame_id.
GridMapPtr toGridMapMessage(const ClassifiedGrid& grid, const std_msgs::Header& header);

/// OccupancyGrid with the map's x along base x and y along base y, origin at the (min x, min y) corner.
nav_msgs::OccupancyGridPtr toOccupancyGrid(const ClassifiedGrid& grid, const std_msgs::Header& header,
                                           const CostmapValues& costs = CostmapValues());

/// rgb8 image of the classes seen from above, in the thesis's colours: row 0 = far edge (+x),
/// column 0 = left edge (+y), so the robot is at the bottom.
sensor_msgs::ImagePtr toClassImage(const ClassifiedGrid& grid, const std_msgs::Header& header);

/// x y z rgb cloud of the cells with data (z = elevation), coloured by class, for rviz.
sensor_msgs::PointCloud2Ptr toClassCloud(const ClassifiedGrid& grid, const std_msgs::Header& header);

}  // namespace floor_features
