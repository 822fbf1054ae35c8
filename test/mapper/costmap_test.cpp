// Costmap and image helpers: nav_msgs/OccupancyGrid order and origin, the changed cells of an update, map_server
// image orientation.
#include "floor_features/mapper/costmap.h"
#include "floor_features/io/class_map.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace floor_features
{
namespace
{
// A 4 x 3 cell grid at 0.5 m (x 0..2, y -0.75..0.75) whose cells hold distinct classes.
LayeredGrid smallGrid()
{
  LayeredGrid g;
  g.geometry.resolution_m = 0.5;
  g.geometry.length_x_m = 2.0;
  g.geometry.length_y_m = 1.5;
  g.geometry.center_m = Eigen::Vector2d(1.0, 0.0);
  g.classes.setConstant(4, 3, static_cast<std::uint8_t>(FloorClass::kFloor));
  return g;
}

TEST(Costmap, LayoutAndOrigin)
{
  const OccupancyLayout layout = occupancyLayout(smallGrid().geometry);
  EXPECT_EQ(layout.width, 4);   // along x
  EXPECT_EQ(layout.height, 3);  // along y
  EXPECT_DOUBLE_EQ(layout.resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(layout.origin_x_m, 0.0);
  EXPECT_DOUBLE_EQ(layout.origin_y_m, -0.75);
}

TEST(Costmap, OccupancyOrderIsRowMajorFromTheLowerLeftCorner)
{
  LayeredGrid g = smallGrid();
  // Grid cell (0,0) is the +x,+y corner: occupancy (ix = 3, iy = 2). The -x,-y corner (3,2) is (0, 0).
  g.classes(0, 0) = static_cast<std::uint8_t>(FloorClass::kObstacle);
  g.classes(3, 2) = static_cast<std::uint8_t>(FloorClass::kUnknown);
  g.classes(3, 0) = static_cast<std::uint8_t>(FloorClass::kBump);  // min x, max y: (0, 2)
  g.classes(0, 2) = static_cast<std::uint8_t>(FloorClass::kRamp);  // max x, min y: (3, 0)
  const CostmapValues values;
  std::vector<std::int8_t> data;
  toOccupancyGrid(g, values, data);
  ASSERT_EQ(data.size(), 12u);
  const int width = 4;
  EXPECT_EQ(data[2 * width + 3], 100);
  EXPECT_EQ(data[0], -1);
  EXPECT_EQ(data[2 * width + 0], values.bump);
  EXPECT_EQ(data[0 * width + 3], values.ramp);
  EXPECT_EQ(data[1 * width + 1], 0);
  // Cross-check against the geometry: the centre of occupancy cell (ix, iy) maps back to the same class.
  const OccupancyLayout layout = occupancyLayout(g.geometry);
  for (int iy = 0; iy < layout.height; ++iy)
    for (int ix = 0; ix < layout.width; ++ix)
    {
      int r = 0, c = 0;
      ASSERT_TRUE(g.geometry.cellOf(layout.origin_x_m + (ix + 0.5) * layout.resolution_m,
                                    layout.origin_y_m + (iy + 0.5) * layout.resolution_m, r, c));
      EXPECT_EQ(data[iy * width + ix], values.of(static_cast<FloorClass>(g.classes(r, c))));
    }
  EXPECT_LT(values.floor, values.ramp);
  EXPECT_LT(values.ramp, values.bump);
  EXPECT_LT(values.bump, values.obstacle);
}

TEST(Costmap, MapServerImageRowZeroIsTheFarPlusYEdge)
{
  LayeredGrid g = smallGrid();
  g.classes(0, 0) = static_cast<std::uint8_t>(FloorClass::kObstacle);  // +x,+y
  g.classes(3, 2) = static_cast<std::uint8_t>(FloorClass::kUnknown);   // -x,-y
  std::vector<std::uint8_t> ids;
  int width = 0, height = 0;
  classMapImage(g.classes, false, width, height, ids);
  ASSERT_EQ(width, 4);
  ASSERT_EQ(height, 3);
  EXPECT_EQ(ids[0 * width + 3], 4);  // top row (+y), right column (+x)
  EXPECT_EQ(ids[2 * width + 0], 0);  // bottom row (-y), left column (min x): the lower-left pixel
  EXPECT_EQ(ids[1 * width + 1], 1);
  std::vector<std::uint8_t> rgb;
  classMapImage(g.classes, true, width, height, rgb);
  const Rgb obstacle = floorClassColour(FloorClass::kObstacle);
  EXPECT_EQ(rgb[(0 * width + 3) * 3 + 0], obstacle.r);
  EXPECT_EQ(rgb[(0 * width + 3) * 3 + 1], obstacle.g);
  EXPECT_EQ(rgb[(0 * width + 3) * 3 + 2], obstacle.b);
}

TEST(Costmap, NoChangedCellsInEqualPayloads)
{
  const std::vector<std::int8_t> costs(12, 0);
  const CellBox box = changedCells(costs, costs, 4, 3);
  EXPECT_TRUE(box.empty());
  EXPECT_EQ(box.width, 0);
  EXPECT_EQ(box.height, 0);
  std::vector<std::int8_t> data { 1, 2, 3 };
  cellsOf(costs, 4, box, data);
  EXPECT_TRUE(data.empty());
}

TEST(Costmap, OneChangedCellIsABoxOfOne)
{
  const std::vector<std::int8_t> previous(12, 0);
  std::vector<std::int8_t> current = previous;
  current[2 * 4 + 1] = 100;  // x 1, y 2 of a 4 x 3 payload
  const CellBox box = changedCells(previous, current, 4, 3);
  EXPECT_EQ(box.x, 1);
  EXPECT_EQ(box.y, 2);
  EXPECT_EQ(box.width, 1);
  EXPECT_EQ(box.height, 1);
  std::vector<std::int8_t> data;
  cellsOf(current, 4, box, data);
  EXPECT_EQ(data, std::vector<std::int8_t> { 100 });
}

TEST(Costmap, ChangedCellsSpanTheirBoundingBoxAndUpdateThePrevious)
{
  // A 5 x 4 payload; cells (x 3, y 0), (x 1, y 2) and (x 2, y 1) change, to and from unknown too.
  const int width = 5, height = 4;
  std::vector<std::int8_t> previous(static_cast<std::size_t>(width * height));
  for (std::size_t i = 0; i < previous.size(); ++i)
    previous[i] = static_cast<std::int8_t>(i);
  std::vector<std::int8_t> current = previous;
  current[0 * width + 3] = -1;
  current[2 * width + 1] = 100;
  current[1 * width + 2] = 60;
  const CellBox box = changedCells(previous, current, width, height);
  EXPECT_EQ(box.x, 1);
  EXPECT_EQ(box.y, 0);
  EXPECT_EQ(box.width, 3);   // x 1..3
  EXPECT_EQ(box.height, 3);  // y 0..2
  std::vector<std::int8_t> data;
  cellsOf(current, width, box, data);
  ASSERT_EQ(data.size(), 9u);
  EXPECT_EQ(data[0 * 3 + 2], -1);  // row by row from (box.x, box.y)
  EXPECT_EQ(data[2 * 3 + 0], 100);
  EXPECT_EQ(data[1 * 3 + 1], 60);
  // The update written over the previous payload gives the current one: costmap_2d's static layer's view.
  std::vector<std::int8_t> updated = previous;
  for (int y = 0; y < box.height; ++y)
    for (int x = 0; x < box.width; ++x)
      updated[static_cast<std::size_t>((box.y + y) * width + box.x + x)] =
          data[static_cast<std::size_t>(y * box.width + x)];
  EXPECT_EQ(updated, current);
}

TEST(Costmap, ChangedCellsAtTheCornersSpanTheWholeGrid)
{
  const std::vector<std::int8_t> previous(12, -1);
  std::vector<std::int8_t> current = previous;
  current.front() = 0;
  current.back() = 0;
  const CellBox box = changedCells(previous, current, 4, 3);
  EXPECT_EQ(box.x, 0);
  EXPECT_EQ(box.y, 0);
  EXPECT_EQ(box.width, 4);
  EXPECT_EQ(box.height, 3);
}

TEST(Costmap, ChangedCellsRefusePayloadsOfAnotherSize)
{
  const std::vector<std::int8_t> twelve(12, 0), eleven(11, 0);
  EXPECT_THROW(changedCells(twelve, eleven, 4, 3), std::invalid_argument);
  EXPECT_THROW(changedCells(eleven, twelve, 4, 3), std::invalid_argument);
  EXPECT_THROW(changedCells(twelve, twelve, 4, 4), std::invalid_argument);
  EXPECT_TRUE(changedCells({}, {}, 0, 0).empty());
}

TEST(Costmap, AWindowShiftedOnTheGridsCellsReadsTheSameCellsAndUnknownOutside)
{
  LayeredGrid g = smallGrid();
  g.classes(3, 2) = static_cast<std::uint8_t>(FloorClass::kObstacle);  // occupancy (0, 0)
  g.classes(2, 2) = static_cast<std::uint8_t>(FloorClass::kBump);      // occupancy (1, 0)
  OccupancyLayout window = occupancyLayout(g.geometry);
  window.origin_x_m += 0.5;  // one cell along +x
  window.origin_y_m -= 0.5;  // one cell along -y
  const CostmapValues values;
  std::vector<std::int8_t> data;
  toOccupancyGrid(g, window, values, data);
  ASSERT_EQ(data.size(), 12u);
  const int width = 4;
  EXPECT_EQ(data[1 * width + 0], values.bump);  // grid occupancy (1, 0) is window (0, 1)
  for (int ix = 0; ix < width; ++ix)
    EXPECT_EQ(data[0 * width + ix], values.unknown) << "row below the grid, ix " << ix;
  for (int iy = 0; iy < 3; ++iy)
    EXPECT_EQ(data[iy * width + 3], values.unknown) << "column beyond the grid, iy " << iy;
  EXPECT_EQ(data[1 * width + 1], values.floor);
  OccupancyLayout coarse = window;
  coarse.resolution_m = 0.25;
  EXPECT_THROW(toOccupancyGrid(g, coarse, values, data), std::invalid_argument);
}

TEST(Costmap, TheWindowMovesOnlyWhenTheMapHasMovedMoreThanAStep)
{
  OccupancyLayout map;
  map.width = 400;
  map.height = 400;
  map.resolution_m = 0.02;
  map.origin_x_m = -4.0;
  map.origin_y_m = -4.0;
  const OccupancyLayout first = costmapWindow(map, OccupancyLayout(), 0.5);
  EXPECT_EQ(first.origin_x_m, map.origin_x_m);
  OccupancyLayout moved = map;
  moved.origin_x_m += 0.48;
  moved.origin_y_m -= 0.5;
  EXPECT_EQ(costmapWindow(moved, first, 0.5).origin_x_m, first.origin_x_m) << "within a step: it stays";
  moved.origin_x_m += 0.04;
  const OccupancyLayout next = costmapWindow(moved, first, 0.5);
  EXPECT_EQ(next.origin_x_m, moved.origin_x_m) << "beyond a step: it joins the map";
  EXPECT_EQ(next.origin_y_m, moved.origin_y_m);
  EXPECT_EQ(costmapWindow(moved, first, 0.0).origin_x_m, moved.origin_x_m) << "step 0: it follows every move";
  OccupancyLayout bigger = map;
  bigger.width = 500;
  EXPECT_EQ(costmapWindow(bigger, first, 0.5).width, 500) << "a new size is a new window";
}

TEST(Costmap, TheStreamSendsTheFullMapThenTheChangedCellsAndTheFullMapAgainWhenDue)
{
  OccupancyLayout layout;
  layout.width = 4;
  layout.height = 3;
  layout.resolution_m = 0.5;
  std::vector<std::int8_t> data(12, 0);
  CostmapStream stream(1.0);
  EXPECT_EQ(stream.next(layout, data, 0.0).send, CostmapStream::Send::kFull);
  std::vector<std::int8_t> copy = data;  // the subscriber's copy
  EXPECT_EQ(stream.next(layout, data, 0.1).send, CostmapStream::Send::kNothing);
  data[1 * 4 + 2] = 100;
  data[2 * 4 + 3] = -1;
  const CostmapStream::Message update = stream.next(layout, data, 0.2);
  ASSERT_EQ(update.send, CostmapStream::Send::kUpdate);
  std::vector<std::int8_t> cells;
  cellsOf(data, 4, update.box, cells);
  // Applied as costmap_2d's static layer does: row by row from (x, y).
  std::size_t k = 0;
  for (int y = update.box.y; y < update.box.y + update.box.height; ++y)
    for (int x = update.box.x; x < update.box.x + update.box.width; ++x)
      copy[static_cast<std::size_t>(y * 4 + x)] = cells[k++];
  EXPECT_EQ(copy, data);
  data[0] = 60;
  EXPECT_EQ(stream.next(layout, data, 0.3).send, CostmapStream::Send::kUpdate) << "against what was sent last";
  EXPECT_EQ(stream.next(layout, data, 1.05).send, CostmapStream::Send::kFull) << "a second since the last full";
  EXPECT_EQ(stream.next(layout, data, 1.1).send, CostmapStream::Send::kNothing);
  EXPECT_EQ(stream.next(layout, data, 0.5).send, CostmapStream::Send::kFull) << "time went backwards (a bag loop)";
  OccupancyLayout moved = layout;
  moved.origin_x_m = 0.5;
  EXPECT_EQ(stream.next(moved, data, 0.6).send, CostmapStream::Send::kFull) << "the window moved";
  stream.reset();
  EXPECT_EQ(stream.next(moved, data, 0.7).send, CostmapStream::Send::kFull);
  stream.setFullPeriod(0.0);
  EXPECT_EQ(stream.next(moved, data, 0.8).send, CostmapStream::Send::kFull) << "period 0: always full";
}

}  // namespace
}  // namespace floor_features
