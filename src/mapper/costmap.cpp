#include "floor_features/mapper/costmap.h"

#include <algorithm>
#include <cmath>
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
  toOccupancyGrid(grid, occupancyLayout(grid.geometry), values, data);
}

void toOccupancyGrid(const LayeredGrid& grid, const OccupancyLayout& window, const CostmapValues& values,
                     std::vector<std::int8_t>& data)
{
  const OccupancyLayout own = occupancyLayout(grid.geometry);
  if (std::abs(window.resolution_m - own.resolution_m) > 1e-9 * own.resolution_m)
    throw std::invalid_argument("toOccupancyGrid: the window's resolution " + std::to_string(window.resolution_m) +
                                " m is not the grid's " + std::to_string(own.resolution_m) + " m");
  const int width = std::max(0, window.width), height = std::max(0, window.height);
  data.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), values.unknown);
  std::int8_t lookup[256];
  for (int k = 0; k < 256; ++k)
    lookup[k] = values.of(k < kNumFloorClasses ? static_cast<FloorClass>(k) : FloorClass::kUnknown);
  // Window cell (ix, iy) is the grid's occupancy cell (ix + shift_x, iy + shift_y), i.e. grid cell
  // (rows-1-(ix+shift_x), cols-1-(iy+shift_y)).
  const long shift_x = std::lround((window.origin_x_m - own.origin_x_m) / own.resolution_m);
  const long shift_y = std::lround((window.origin_y_m - own.origin_y_m) / own.resolution_m);
  const long rows = grid.classes.rows(), cols = grid.classes.cols();
  const long ix_begin = std::max(0L, -shift_x), ix_end = std::min<long>(width, rows - shift_x);
  const long iy_begin = std::max(0L, -shift_y), iy_end = std::min<long>(height, cols - shift_y);
  for (long iy = iy_begin; iy < iy_end; ++iy)
  {
    std::int8_t* out_row = data.data() + static_cast<std::size_t>(iy) * static_cast<std::size_t>(width);
    const long c = cols - 1 - (iy + shift_y);
    for (long ix = ix_begin; ix < ix_end; ++ix)
      out_row[ix] = lookup[grid.classes(rows - 1 - (ix + shift_x), c)];
  }
}

OccupancyLayout costmapWindow(const OccupancyLayout& map, const OccupancyLayout& previous, double step_m)
{
  if (previous.width != map.width || previous.height != map.height || previous.width <= 0 ||
      std::abs(previous.resolution_m - map.resolution_m) > 1e-9 * map.resolution_m)
    return map;
  // Same size: the centres differ as the corners do.
  if (std::abs(map.origin_x_m - previous.origin_x_m) > step_m ||
      std::abs(map.origin_y_m - previous.origin_y_m) > step_m)
    return map;
  return previous;
}

CostmapStream::Message CostmapStream::next(const OccupancyLayout& layout, const std::vector<std::int8_t>& data,
                                           double now_s)
{
  Message message;
  const bool same_layout = has_sent_ && layout.width == layout_.width && layout.height == layout_.height &&
                           layout.resolution_m == layout_.resolution_m && layout.origin_x_m == layout_.origin_x_m &&
                           layout.origin_y_m == layout_.origin_y_m && sent_.size() == data.size();
  const bool full_due = full_period_s_ <= 0.0 || now_s < last_full_s_ || now_s - last_full_s_ >= full_period_s_;
  if (!same_layout || full_due)
  {
    message.send = Send::kFull;
    layout_ = layout;
    last_full_s_ = now_s;
    has_sent_ = true;
  }
  else
  {
    message.box = changedCells(sent_, data, layout.width, layout.height);
    if (message.box.empty())
      return message;
    message.send = Send::kUpdate;
  }
  sent_ = data;
  return message;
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
