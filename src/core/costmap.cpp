#include "floor_features/core/costmap.h"

namespace floor_features
{
std::int8_t CostmapValues::of(FloorClass c) const
{
  switch (c)
  {
    case FloorClass::kFloor:
      return floor;
    case FloorClass::kRamp:
      return ramp;
    case FloorClass::kBump:
      return bump;
    case FloorClass::kObstacle:
      return obstacle;
    case FloorClass::kUnknown:
    default:
      return unknown;
  }
}

OccupancyLayout occupancyLayout(const GridGeometry& geometry)
{
  OccupancyLayout layout;
  layout.width = geometry.rows();
  layout.height = geometry.cols();
  layout.resolution_m = geometry.resolution_m;
  // The grid's cells span exactly rows() x cols() cells from its +x,+y corner (which may differ from
  // length / resolution by rounding), so the lower-left corner is counted back from there.
  layout.origin_x_m = geometry.center_m.x() + 0.5 * geometry.length_x_m - layout.width * geometry.resolution_m;
  layout.origin_y_m = geometry.center_m.y() + 0.5 * geometry.length_y_m - layout.height * geometry.resolution_m;
  return layout;
}

void toOccupancyGrid(const ClassifiedGrid& grid, const CostmapValues& values, std::vector<std::int8_t>& data)
{
  const int rows = static_cast<int>(grid.classes.rows());
  const int cols = static_cast<int>(grid.classes.cols());
  data.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  std::int8_t lookup[256];
  for (int k = 0; k < 256; ++k)
    lookup[k] = values.of(k < kNumFloorClasses ? static_cast<FloorClass>(k) : FloorClass::kUnknown);
  // Grid cell (r, c): ix = rows-1-r (row grows toward -x), iy = cols-1-c (column grows toward -y).
  for (int c = 0; c < cols; ++c)
  {
    std::int8_t* out_row = data.data() + static_cast<std::size_t>(cols - 1 - c) * rows;
    for (int r = 0; r < rows; ++r)
      out_row[rows - 1 - r] = lookup[grid.classes(r, c)];
  }
}

void classIdImage(const ClassifiedGrid& grid, std::vector<std::uint8_t>& pixels, int& width, int& height)
{
  const int rows = static_cast<int>(grid.classes.rows());
  const int cols = static_cast<int>(grid.classes.cols());
  width = rows;
  height = cols;
  pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  // Image row 0 is the +y edge = grid column 0; image column 0 is min x = grid row rows-1.
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
      pixels[static_cast<std::size_t>(c) * width + (rows - 1 - r)] = grid.classes(r, c);
}

void classColourImage(const ClassifiedGrid& grid, std::vector<std::uint8_t>& rgb, int& width, int& height)
{
  const int rows = static_cast<int>(grid.classes.rows());
  const int cols = static_cast<int>(grid.classes.cols());
  width = rows;
  height = cols;
  rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3u);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const std::uint8_t id = grid.classes(r, c);
      const Rgb colour = floorClassColour(id < kNumFloorClasses ? static_cast<FloorClass>(id) : FloorClass::kUnknown);
      std::uint8_t* px = rgb.data() + (static_cast<std::size_t>(c) * width + (rows - 1 - r)) * 3u;
      px[0] = colour.r;
      px[1] = colour.g;
      px[2] = colour.b;
    }
}

}  // namespace floor_features
