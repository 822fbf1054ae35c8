// What every stage of the classifier shares (doc/architecture.md): the grid's shape and 4-neighbourhood, the
// class ids, a cell's point sums, and the scratch buffers a stage may use for the time of its call. The layers
// themselves are ClassifiedGrid's (layers.h); each stage names the ones it reads and writes.
#pragma once

#include "floor_features/classifier/layers.h"
#include "floor_features/classifier/params.h"
#include "floor_features/classifier/thesis_steps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace floor_features
{
namespace classifier
{
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr auto kUnknownId = static_cast<std::uint8_t>(FloorClass::kUnknown);
constexpr auto kFloorId = static_cast<std::uint8_t>(FloorClass::kFloor);
constexpr auto kRampId = static_cast<std::uint8_t>(FloorClass::kRamp);
constexpr auto kBumpId = static_cast<std::uint8_t>(FloorClass::kBump);
constexpr auto kObstacleId = static_cast<std::uint8_t>(FloorClass::kObstacle);

inline bool isDrivable(std::uint8_t c)
{
  return c == kFloorId || c == kRampId || c == kBumpId;
}
/// Floor and ramp: what the floor-only mean, the regions and the margins treat as the floor's surface.
inline bool isLevelCandidate(std::uint8_t c)
{
  return c == kFloorId || c == kRampId;
}

/// The grid's shape: cell i = r + c rows (column-major like the layers), row toward -x, column toward -y.
/// Passed by value: two ints in registers, never reloaded after a store into a class matrix.
struct GridShape
{
  int rows = 0;
  int cols = 0;
  int cells() const { return rows * cols; }
  /// The 4-neighbours of cell i at row r, column c; -1 where the grid ends.
  std::array<int, 4> neighbours4(int i, int r, int c) const
  {
    return { r > 0 ? i - 1 : -1, r + 1 < rows ? i + 1 : -1, c > 0 ? i - rows : -1, c + 1 < cols ? i + rows : -1 };
  }
  /// Calls f(j) for every cell j of the 3 x 3 cells around (r, c), that cell included, within the grid.
  template <typename F>
  void forEach3x3(int r, int c, F f) const
  {
    for (int cc = std::max(0, c - 1); cc <= std::min(cols - 1, c + 1); ++cc)
      for (int rr = std::max(0, r - 1); rr <= std::min(rows - 1, r + 1); ++rr)
        f(rr + cc * rows);
  }
  /// Whether any 4-neighbour of cell i (at r, c) satisfies pred(j).
  template <typename Pred>
  bool anyNeighbour4(int i, int r, int c, Pred pred) const
  {
    for (int j : neighbours4(i, r, c))
      if (j >= 0 && pred(j))
        return true;
    return false;
  }
};

/// classification::localStep() for one cell (max - min height of it and its 4 neighbours with data) [m]: only
/// cells past the obstacle gradient need it.
inline float localStepAt(GridShape g, const float* h, int r, int c)
{
  const int i = r + c * g.rows;
  float lo = h[i], hi = h[i];
  auto take = [&](float other)
  {
    if (std::isfinite(other))
    {
      lo = std::min(lo, other);
      hi = std::max(hi, other);
    }
  };
  if (r > 0)
    take(h[i - 1]);
  if (r + 1 < g.rows)
    take(h[i + 1]);
  if (c > 0)
    take(h[i - g.rows]);
  if (c + 1 < g.cols)
    take(h[i + g.rows]);
  return hi - lo;
}

/// Bump blobs (and too-steep ramp parts, and regions) smaller than this many cells are noise:
/// max(min_bump_cells, min_bump_area_m2 in cells).
int minBumpCells(const GridGeometry& grid, const ThesisParams& thesis);
/// Half the floor-only mean's window in cells (the thesis's 30 cells; an odd window keeps the cell at its centre).
int smoothingHalfWindowCells(const GridGeometry& grid, const ThesisParams& thesis);
/// The floor-only mean's full window [m]: (2 half + 1) cells.
double smoothingWindowM(const GridGeometry& grid, const ThesisParams& thesis);
/// How far the floor-only mean rounds the kink at the foot or top of the steepest drivable ramp [m]:
/// tan(ramp_slope_max_rad) window / 8 (half the window of a box filter over a corner).
double smoothingKinkM(const GridGeometry& grid, const ThesisParams& thesis, const RampParams& ramps);

/// A cell's point sums, together so a point touches one cache line (the accumulation's cost is its misses).
/// Float is enough: points are at most max_height_m high, so a cell's mean keeps ~1e-6 m and its variance,
/// used only against bump-sized spreads (1e-5 m^2), ~1e-7 m^2.
struct CellSums
{
  float z = 0.0f;   // [m]
  float z2 = 0.0f;  // [m^2]
  int count = 0;
};

/// Where a base_footprint point falls in the grid: cell index or -1. Hot loops, so the geometry is flattened.
struct CellLocator
{
  float top_x, left_y, inv_resolution;
  int rows, cols;
  CellLocator(const GridGeometry& g, GridShape shape)
    : top_x(static_cast<float>(g.center_m.x() + 0.5 * g.length_x_m)),
      left_y(static_cast<float>(g.center_m.y() + 0.5 * g.length_y_m)),
      inv_resolution(static_cast<float>(1.0 / g.resolution_m)),
      rows(shape.rows),
      cols(shape.cols)
  {
  }
  inline int index(float x, float y) const
  {
    const float fr = (top_x - x) * inv_resolution;
    const float fc = (left_y - y) * inv_resolution;
    if (!(fr >= 0.0f) || !(fc >= 0.0f))
      return -1;
    const int r = static_cast<int>(fr);
    const int c = static_cast<int>(fc);
    return (r < rows && c < cols) ? r + c * rows : -1;
  }
};

/// Buffers a stage may use for the time of its call (cell lists, queues, labels, masks, box sums): nothing in
/// them is kept from one stage to the next but where a signature says so (the spread flags in `mask`).
struct Scratch
{
  std::vector<int> a;  ///< 4 cells: room for an int and a float per cell
  std::vector<int> b;
  std::vector<int> c;
  std::vector<std::uint8_t> mask;
  classification::BoxSums box_sums;            ///< heights [m] and cell counts of the floor that counts
  classification::BoxSumsOf<int> mask_counts;  ///< set cells of a mask's opening
  std::vector<float> ramp_slopes;              ///< 2 x cells: the ramp regions' slopes, then half their medians
  classification::SmoothingScratch smoothing;  ///< the floor-only mean's
  /// Sizes every buffer for the grid (the only allocation).
  void allocate(GridShape shape);
};

/// Calls on_blob(cells, count, touches) once for every 4-connected blob of bump cells, in index order of their first
/// cell (`cells` its indices; touches: a cell 4-adjacent to it, not a bump, has a class `touch` is true of). on_blob
/// may change the blob's classes (later blobs then see them). Uses scratch.b and c.
template <typename Touch, typename OnBlob>
void forEachBumpBlob(GridShape g, ClassMatrix& classes, Scratch& scratch, Touch touch, OnBlob on_blob)
{
  const int rows = g.rows, n = g.cells();
  std::uint8_t* cls = classes.data();
  int* visited = scratch.b.data();
  int* queue = scratch.c.data();
  std::fill(visited, visited + n, 0);
  for (int seed = 0; seed < n; ++seed)
  {
    if (cls[seed] != kBumpId || visited[seed])
      continue;
    int head = 0, tail = 0;
    queue[tail++] = seed;
    visited[seed] = 1;
    bool touches = false;
    while (head < tail)
    {
      const int i = queue[head++];
      for (int j : g.neighbours4(i, i % rows, i / rows))
      {
        if (j < 0)
          continue;
        if (cls[j] != kBumpId)
          touches = touches || touch(cls[j]);
        else if (!visited[j])
        {
          visited[j] = 1;
          queue[tail++] = j;
        }
      }
    }
    on_blob(static_cast<const int*>(queue), tail, touches);
  }
}

}  // namespace classifier
}  // namespace floor_features
