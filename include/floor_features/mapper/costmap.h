// A grid's classes as a nav_msgs/OccupancyGrid payload, and the cells that changed between two of them (a
// map_msgs/OccupancyGridUpdate), ROS-free (images and map files: class_map.h).
#pragma once

#include "floor_features/common/grid.h"
#include "floor_features/common/types.h"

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
void toOccupancyGrid(const LayeredGrid& grid, const CostmapValues& values, std::vector<std::int8_t>& data);

/// A rectangle of cells in OccupancyGrid order: columns x..x+width-1, rows y..y+height-1 (map_msgs/
/// OccupancyGridUpdate's x, y, width, height).
struct CellBox
{
  int x = 0;
  int y = 0;
  int width = 0;  ///< 0: no cell
  int height = 0;

  bool empty() const { return width <= 0 || height <= 0; }
};

/// toOccupancyGrid of the cells of `window` (a layout of `grid`'s resolution whose corner lies on `grid`'s cell
/// lattice): a window cell outside `grid` is unknown. Reuses `data`'s storage. Throws std::invalid_argument on another
/// resolution.
void toOccupancyGrid(const LayeredGrid& grid, const OccupancyLayout& window, const CostmapValues& values,
                     std::vector<std::int8_t>& data);

/// The window a rolling map's costmap covers: `map`'s layout, moved in steps. It stays where `previous` is while
/// the map's centre is within `step_m` of previous's centre along x and y (and size and resolution agree), so
/// a subscriber (costmap_2d's static layer) needs a full map only when the window moves; a window cell the map
/// no longer covers is unknown. `previous` with width 0: the map's layout.
OccupancyLayout costmapWindow(const OccupancyLayout& map, const OccupancyLayout& previous, double step_m);

/// What goes out of a costmap next: the full map, or the cells that changed since what was last sent (a
/// map_msgs/OccupancyGridUpdate, as costmap_2d's static layer applies with subscribe_to_updates), or nothing.
/// A full map goes out first, whenever the layout changes, when time goes backwards and at least every
/// full_period_s, so a subscriber that came late to the latched map or lost an update catches up.
class CostmapStream
{
public:
  enum class Send
  {
    kNothing,
    kFull,
    kUpdate
  };
  struct Message
  {
    Send send = Send::kNothing;
    CellBox box;  ///< kUpdate: the changed cells
  };

  /// full_period_s <= 0: every message is full.
  explicit CostmapStream(double full_period_s = 1.0) : full_period_s_(full_period_s) {}
  void setFullPeriod(double full_period_s) { full_period_s_ = full_period_s; }
  /// The next message for `data` (layout's width x height, OccupancyGrid order) at now_s [s]; it counts as sent.
  Message next(const OccupancyLayout& layout, const std::vector<std::int8_t>& data, double now_s);
  /// Forget what was sent: the next message is full.
  void reset() { has_sent_ = false; }

private:
  double full_period_s_;
  bool has_sent_ = false;
  OccupancyLayout layout_;
  std::vector<std::int8_t> sent_;  // the subscriber's copy: the last full map with the updates since
  double last_full_s_ = 0.0;
};

/// The smallest box holding every cell whose value differs between `previous` and `current`, two occupancy
/// payloads of the same width x height layout (row-major: data[y * width + x]); empty when none differs. Throws
/// std::invalid_argument when either does not hold width * height cells.
CellBox changedCells(const std::vector<std::int8_t>& previous, const std::vector<std::int8_t>& current, int width,
                     int height);

/// The cells of `box` in `data` (width cells a row), row by row: an OccupancyGridUpdate's data. Reuses `out`'s
/// storage.
void cellsOf(const std::vector<std::int8_t>& data, int width, const CellBox& box, std::vector<std::int8_t>& out);

}  // namespace floor_features
