#include "floor_features/mapper/costmap.h"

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

}  // namespace floor_features
