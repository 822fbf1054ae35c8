#include "floor_features/mapper/costmap.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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

void toOccupancyGrid(const LayeredGrid& grid, const CostmapValues& values, std::vector<std::int8_t>& data)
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

CellBox changedCells(const std::vector<std::int8_t>& previous, const std::vector<std::int8_t>& current, int width,
                     int height)
{
  const std::size_t cells = width > 0 && height > 0 ? static_cast<std::size_t>(width) * height : 0;
  if (previous.size() != cells || current.size() != cells)
    throw std::invalid_argument("changedCells: payloads of " + std::to_string(previous.size()) + " and " +
                                std::to_string(current.size()) + " cells for a " + std::to_string(width) + " x " +
                                std::to_string(height) + " grid");
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (current[static_cast<std::size_t>(y) * width + x] != previous[static_cast<std::size_t>(y) * width + x])
      {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  CellBox box;
  if (x1 >= 0)
  {
    box.x = x0;
    box.y = y0;
    box.width = x1 - x0 + 1;
    box.height = y1 - y0 + 1;
  }
  return box;
}

void cellsOf(const std::vector<std::int8_t>& data, int width, const CellBox& box, std::vector<std::int8_t>& out)
{
  out.clear();
  if (box.empty())
    return;
  out.reserve(static_cast<std::size_t>(box.width) * box.height);
  for (int y = box.y; y < box.y + box.height; ++y)
  {
    const auto row = data.begin() + static_cast<std::ptrdiff_t>(y) * width + box.x;
    out.insert(out.end(), row, row + box.width);
  }
}

}  // namespace floor_features
