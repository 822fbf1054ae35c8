#include "floor_features/ros/grid_conversions.h"

#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>
#include <string>

namespace floor_features
{
namespace
{
/// The layer of that name in a received grid, checked against the grid's size; null when absent or malformed.
const float* layerOf(const GridMap& msg, const std::string& name, std::size_t cells)
{
  for (std::size_t i = 0; i < msg.layers.size() && i < msg.data.size(); ++i)
    if (msg.layers[i] == name)
      return msg.data[i].data.size() == cells && msg.data[i].layout.data_offset == 0 ? msg.data[i].data.data()
                                                                                     : nullptr;
  return nullptr;
}
}  // namespace

GridMapPtr toGridMapMessage(const LayeredGrid& grid, const std_msgs::Header& header)
{
  GridMapPtr msg(new GridMap);
  const GridGeometry& geometry = grid.geometry;
  const int rows = geometry.rows();
  const int cols = geometry.cols();
  msg->info.header = header;
  msg->info.resolution = geometry.resolution_m;
  msg->info.length_x = rows * geometry.resolution_m;
  msg->info.length_y = cols * geometry.resolution_m;
  msg->info.pose.position.x = geometry.center_m.x();
  msg->info.pose.position.y = geometry.center_m.y();
  msg->info.pose.position.z = 0.0;
  msg->info.pose.orientation.w = 1.0;
  msg->layers = grid.layer_names;
  msg->outer_start_index = 0;
  msg->inner_start_index = 0;
  msg->data.resize(grid.layers.size());
  for (std::size_t i = 0; i < grid.layers.size(); ++i)
  {
    const Eigen::MatrixXf& layer = grid.layers[i];
    std_msgs::Float32MultiArray& array = msg->data[i];
    array.layout.dim.resize(2);
    array.layout.dim[0].label = "column_index";
    array.layout.dim[0].size = static_cast<std::uint32_t>(layer.cols());
    array.layout.dim[0].stride = static_cast<std::uint32_t>(layer.size());
    array.layout.dim[1].label = "row_index";
    array.layout.dim[1].size = static_cast<std::uint32_t>(layer.rows());
    array.layout.dim[1].stride = static_cast<std::uint32_t>(layer.rows());
    array.layout.data_offset = 0;
    // Eigen's default storage is column-major, as grid_map's message layout.
    array.data.assign(layer.data(), layer.data() + layer.size());
  }
  return msg;
}

std::string fromGridMapMessage(const GridMap& msg, const std::string& frame_id, GridObservation& obs)
{
  obs.geometry.resolution_m = msg.info.resolution;
  obs.geometry.length_x_m = msg.info.length_x;
  obs.geometry.length_y_m = msg.info.length_y;
  obs.geometry.center_m = Eigen::Vector2d(msg.info.pose.position.x, msg.info.pose.position.y);
  std::string why = obs.geometry.validate();
  if (!why.empty())
    return "bad grid geometry: " + why;
  if (msg.outer_start_index != 0 || msg.inner_start_index != 0)
    return "grids with a circular-buffer start index are not supported (the classifier's start at 0)";
  if (msg.info.header.frame_id != frame_id)
    return "the grid is in '" + msg.info.header.frame_id + "', not in ~base_frame '" + frame_id + "'";
  const std::size_t cells =
      static_cast<std::size_t>(obs.geometry.rows()) * static_cast<std::size_t>(obs.geometry.cols());
  obs.classes = layerOf(msg, "class", cells);
  if (!obs.classes)
    return "the grid has no 'class' layer of " + std::to_string(cells) + " cells";
  obs.point_count = layerOf(msg, "point_count", cells);
  obs.height_sigma = layerOf(msg, "height_sigma", cells);
  obs.elevation = layerOf(msg, "elevation", cells);
  return std::string();
}

nav_msgs::OccupancyGridPtr toOccupancyGrid(const LayeredGrid& grid, const std_msgs::Header& header,
                                           const CostmapValues& costs)
{
  return toOccupancyGrid(grid, occupancyLayout(grid.geometry), header, costs);
}

nav_msgs::OccupancyGridPtr toOccupancyGrid(const LayeredGrid& grid, const OccupancyLayout& layout,
                                           const std_msgs::Header& header, const CostmapValues& costs)
{
  nav_msgs::OccupancyGridPtr map = occupancyGridOf(layout, header, {});
  floor_features::toOccupancyGrid(grid, layout, costs, map->data);
  return map;
}

nav_msgs::OccupancyGridPtr occupancyGridOf(const OccupancyLayout& layout, const std_msgs::Header& header,
                                           const std::vector<std::int8_t>& data)
{
  nav_msgs::OccupancyGridPtr map(new nav_msgs::OccupancyGrid);
  map->header = header;
  map->info.map_load_time = header.stamp;
  map->info.resolution = static_cast<float>(layout.resolution_m);
  map->info.width = static_cast<std::uint32_t>(layout.width);
  map->info.height = static_cast<std::uint32_t>(layout.height);
  map->info.origin.position.x = layout.origin_x_m;
  map->info.origin.position.y = layout.origin_y_m;
  map->info.origin.orientation.w = 1.0;
  map->data = data;
  return map;
}

sensor_msgs::ImagePtr toClassImage(const LayeredGrid& grid, const std_msgs::Header& header)
{
  sensor_msgs::ImagePtr image(new sensor_msgs::Image);
  image->header = header;
  image->height = static_cast<std::uint32_t>(grid.classes.rows());
  image->width = static_cast<std::uint32_t>(grid.classes.cols());
  image->encoding = sensor_msgs::image_encodings::RGB8;
  image->is_bigendian = 0;
  image->step = image->width * 3u;
  image->data.resize(static_cast<std::size_t>(image->step) * image->height);
  for (Eigen::Index row = 0; row < grid.classes.rows(); ++row)
  {
    std::uint8_t* out = &image->data[static_cast<std::size_t>(row) * image->step];
    for (Eigen::Index col = 0; col < grid.classes.cols(); ++col)
    {
      const Rgb colour = floorClassColour(static_cast<FloorClass>(grid.classes(row, col)));
      out[3 * col + 0] = colour.r;
      out[3 * col + 1] = colour.g;
      out[3 * col + 2] = colour.b;
    }
  }
  return image;
}

sensor_msgs::PointCloud2Ptr toClassCloud(const LayeredGrid& grid, const std_msgs::Header& header)
{
  sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2);
  cloud->header = header;
  const Eigen::MatrixXf* elevation = nullptr;
  for (const char* name : { "elevation_filled", "elevation" })
  {
    for (std::size_t i = 0; i < grid.layer_names.size() && elevation == nullptr; ++i)
    {
      if (grid.layer_names[i] == name)
        elevation = &grid.layers[i];
    }
  }
  std::size_t count = 0;
  if (elevation != nullptr)
  {
    for (Eigen::Index i = 0; i < elevation->size(); ++i)
      count += std::isfinite((*elevation)(i)) ? 1u : 0u;
  }
  sensor_msgs::PointCloud2Modifier modifier(*cloud);
  modifier.setPointCloud2FieldsByString(2, "xyz", "rgb");
  modifier.resize(count);
  cloud->height = 1;
  cloud->width = static_cast<std::uint32_t>(count);
  if (count == 0)
    return cloud;
  sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z");
  sensor_msgs::PointCloud2Iterator<std::uint8_t> rgb(*cloud, "rgb");
  for (Eigen::Index col = 0; col < elevation->cols(); ++col)
  {
    for (Eigen::Index row = 0; row < elevation->rows(); ++row)
    {
      const float height = (*elevation)(row, col);
      if (!std::isfinite(height))
        continue;
      const Eigen::Vector2d centre = grid.geometry.cellCenter(static_cast<int>(row), static_cast<int>(col));
      *x = static_cast<float>(centre.x());
      *y = static_cast<float>(centre.y());
      *z = height;
      const Rgb colour = floorClassColour(static_cast<FloorClass>(grid.classes(row, col)));
      rgb[0] = colour.b;  // PCL's packed rgb: b, g, r, a in memory
      rgb[1] = colour.g;
      rgb[2] = colour.r;
      ++x;
      ++y;
      ++z;
      ++rgb;
    }
  }
  return cloud;
}

}  // namespace floor_features
