// Floor memory on simulated drives: the classifier's grids of a moving robot fused into the map in odom
// (here the world frame), scored against the scene's truth at every frame.
#include "floor_features/mapper/floor_map.h"
#include "floor_features/sim/simulator.h"

#include "support/classifier_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
constexpr double kRate = 30.0;  // [Hz] camera frames
constexpr double kRes = 0.02;

bool drivable(FloorClass c)
{
  return c == FloorClass::kFloor || c == FloorClass::kRamp || c == FloorClass::kBump;
}

Scene sceneFromYaml(const std::string& yaml)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneString(yaml, scene, &error)) << error;
  return scene;
}

/// The scene's truth on a world-aligned grid (cell edges on multiples of kRes, as the map's).
GroundTruthGrid worldTruth(Scene scene, const GridGeometry& region)
{
  scene.robot = RobotPose();  // base_footprint = world
  std::string error;
  EXPECT_TRUE(scene.finalize(&error)) << error;
  SimulatedFrame unused;
  return groundTruthGrid(scene, region, unused);
}

GridGeometry region(double min_x, double max_x, double min_y, double max_y)
{
  GridGeometry g;
  g.resolution_m = kRes;
  g.length_x_m = max_x - min_x;
  g.length_y_m = max_y - min_y;
  g.center_m = Eigen::Vector2d(0.5 * (min_x + max_x), 0.5 * (min_y + max_y));
  return g;
}

/// The safety metric (test/support/classifier_evaluation.h) on the map: the chair, a disc of its footprint's half
/// width, starts where it stands (the disc on the heading, its front at the footprint's) and goes wherever no cell the
/// map calls obstacle stops the disc.
test::SafetyScore reachableHazards(const FloorMap& map, const FloorMapParams& params, const GroundTruthGrid& truth,
                                   const Pose2D& pose, double now_s)
{
  const GridGeometry& g = truth.geometry;
  const int rows = g.rows(), cols = g.cols();
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  const double radius_m = 0.5 * params.footprint_width_m;
  std::vector<char> drivable_cells(n), blocked(n);
  std::vector<test::SafetyTruth> safety_truth(n);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const std::size_t i = static_cast<std::size_t>(r + c * rows);
      const Eigen::Vector2d p = g.cellCenter(r, c);
      const FloorClass cls = map.classAt(p.x(), p.y(), now_s);
      drivable_cells[i] = drivable(cls);
      blocked[i] = cls == FloorClass::kObstacle;
      safety_truth[i] = test::safetyTruth(truth.classes(r, c));
    }
  const double back_m = params.footprint_front_m - radius_m;
  const double cy = std::cos(pose.yaw_rad), sy = std::sin(pose.yaw_rad);
  int r = 0, c = 0;
  EXPECT_TRUE(g.cellOf(pose.x_m + cy * back_m, pose.y_m + sy * back_m, r, c)) << "the robot outside the truth's region";
  const std::vector<int> start = { r + c * rows };
  std::vector<char> swept;
  const test::SafetyScore score =
      test::scoreSafety(rows, cols, g.resolution_m, drivable_cells, blocked, start, safety_truth, radius_m, &swept);
  if (std::getenv("FLOOR_MAP_DEBUG"))
    for (std::size_t i = 0; i < n; ++i)
      if (swept[i] && drivable_cells[i] && safety_truth[i] == test::SafetyTruth::kHazard)
      {
        const Eigen::Vector2d p = g.cellCenter(static_cast<int>(i) % rows, static_cast<int>(i) / rows);
        std::printf("reached hazard at %.2f %.2f\n", p.x(), p.y());
      }
  return score;
}

/// Fused and single-frame precision / recall of a class over the truth cells the map has seen so far.
struct Tally
{
  int truth = 0, predicted = 0, hit = 0;
  double precision() const { return predicted ? static_cast<double>(hit) / predicted : 1.0; }
  double recall() const { return truth ? static_cast<double>(hit) / truth : 1.0; }
};

void tally(std::array<Tally, kNumFloorClasses>& t, FloorClass truth, FloorClass predicted)
{
  ++t[static_cast<int>(truth)].truth;
  ++t[static_cast<int>(predicted)].predicted;
  if (truth == predicted)
    ++t[static_cast<int>(truth)].hit;
}

struct DriveStats
{
  int frames = 0;
  test::SafetyScore safety;  // every frame scored, summed
  double max_fuse_ms = 0.0;
  std::array<Tally, kNumFloorClasses> fused {};
  std::array<Tally, kNumFloorClasses> single {};  // the last frame's grid alone, over the same cells
  FloorMap map;                                   // as it is after the last frame
  long single_frame_bump_obstacle = 0;            // bump + obstacle cells of the single-frame grids, summed
};

/// Drives: at each frame t, `scene_at(t)` (robot pose, objects), renders, classifies, fuses with the true pose.
/// `check(map, pose, t)` runs after every fuse. Safety is scored on `safety_truth` (a region holding the robot at every
/// frame) or else `truth`.
DriveStats drive(const std::function<Scene(double)>& scene_at, double duration_s, const GroundTruthGrid& truth,
                 bool truth_at_every_frame, const std::function<void(const FloorMap&, const Pose2D&, double)>& check,
                 const GroundTruthGrid* safety_truth = nullptr)
{
  DriveStats stats;
  FloorClassifier classifier;
  FloorMap map;
  SimulatedFrame frame;
  Pose2D pose;
  const int frames = static_cast<int>(std::lround(duration_s * kRate)) + 1;
  for (int f = 0; f < frames; ++f)
  {
    const double t = f / kRate;
    const Scene scene = scene_at(t);
    renderFrame(scene, frame, static_cast<std::uint64_t>(f));
    const ClassifiedGrid& grid = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
    pose.x_m = scene.robot.x_m;
    pose.y_m = scene.robot.y_m;
    pose.yaw_rad = scene.robot.yaw_rad;
    const FuseResult result = map.fuse(grid, pose, t);
    EXPECT_FALSE(result.cleared) << result.clear_reason;
    stats.max_fuse_ms = std::max(stats.max_fuse_ms, result.fuse_ms);
    stats.single_frame_bump_obstacle += grid.class_counts[static_cast<int>(FloorClass::kBump)] +
                                        grid.class_counts[static_cast<int>(FloorClass::kObstacle)];
    check(map, pose, t);
    ++stats.frames;
    if (!truth_at_every_frame && f + 1 < frames)
      continue;
    const test::SafetyScore safety =
        reachableHazards(map, FloorMapParams(), safety_truth ? *safety_truth : truth, pose, t);
    test::addSafety(stats.safety, safety);
    if (std::getenv("FLOOR_MAP_DEBUG") && safety.reached > 0)
      std::printf("frame %d at %.2f %.2f: %s\n", f, pose.x_m, pose.y_m, test::safetySummary(safety).c_str());
    if (f + 1 < frames)
      continue;
    // The last frame: fused against single-frame, over the cells both the map and the truth know.
    const GridGeometry& g = truth.geometry;
    const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
    for (int col = 0; col < g.cols(); ++col)
      for (int r = 0; r < g.rows(); ++r)
      {
        const FloorClass want = static_cast<FloorClass>(truth.classes(r, col));
        const Eigen::Vector2d p = g.cellCenter(r, col);
        const FloorClass fused = map.classAt(p.x(), p.y(), t);
        if (want == FloorClass::kUnknown || fused == FloorClass::kUnknown)
          continue;
        tally(stats.fused, want, fused);
        int gr = 0, gc = 0;
        const double bx = c * (p.x() - pose.x_m) + s * (p.y() - pose.y_m);
        const double by = -s * (p.x() - pose.x_m) + c * (p.y() - pose.y_m);
        const FloorClass one =
            grid.geometry.cellOf(bx, by, gr, gc) ? static_cast<FloorClass>(grid.classes(gr, gc)) : FloorClass::kUnknown;
        tally(stats.single, want, one);
      }
  }
  stats.map = map;
  return stats;
}

void report(const char* scene, const DriveStats& s)
{
  std::printf("\n%s: %d frames, fuse at worst %.2f ms; safety over %d frames scored: %s\n", scene, s.frames,
              s.max_fuse_ms, s.safety.frames, test::safetySummary(s.safety).c_str());
  std::printf("| class | fused precision | fused recall | single-frame precision | single-frame recall |\n");
  for (int k = 1; k < kNumFloorClasses; ++k)
    if (s.fused[k].truth > 0 || s.fused[k].predicted > 0)
      std::printf("| %s | %.3f | %.3f | %.3f | %.3f |\n", floorClassName(static_cast<FloorClass>(k)),
                  s.fused[k].precision(), s.fused[k].recall(), s.single[k].precision(), s.single[k].recall());
}

/// The drive's safety: no frame's map lets the chair reach a hazard cell deeper than `tolerance_cells` from the truth's
/// drivable cells, at most `max_fringe` cells within that in any frame, and the chair went somewhere.
void expectSafe(const DriveStats& s, int tolerance_cells, int max_fringe)
{
  EXPECT_LE(s.safety.deepest, tolerance_cells);
  EXPECT_LE(s.safety.worst_frame_reached, max_fringe);
  EXPECT_GT(s.safety.swept_cells, 1000 * s.safety.frames);
}

/// Share of the cells of a world box whose fused class satisfies `pred`.
double shareOf(const FloorMap& map, double now_s, double x0, double x1, double y0, double y1,
               const std::function<bool(FloorClass)>& pred)
{
  int n = 0, yes = 0;
  for (double x = x0 + 0.5 * kRes; x < x1; x += kRes)
    for (double y = y0 + 0.5 * kRes; y < y1; y += kRes)
    {
      ++n;
      yes += pred(map.classAt(x, y, now_s)) ? 1 : 0;
    }
  return n ? static_cast<double>(yes) / n : 0.0;
}

// Stairs going down 1.5 m ahead of the start (thesis fig. 56's flight). The robot drives at 0.5 m/s and stops
// with the edge 0.35 m ahead of base_footprint: inside the blind zone of a Kinect 1 m up at 40 deg (nothing
// nearer than ~0.5 m ahead of the camera is seen).
TEST(FloorMapDrive, StairsDownApproachNeverReachableEdgeRemembered)
{
  const std::string yaml =
      "name: stairs_down_approach\ncamera: {height_m: 1.0, pitch_deg: 40}\n"
      "objects:\n  - {type: stairs, direction: down, at_m: [1.5, 0.0], rise_m: 0.18, tread_m: 0.28, count: 6, "
      "width_m: 1.4, landing_m: 2.0}\n";
  const Scene base = sceneFromYaml(yaml);
  const double start_x = -0.5, stop_x = 1.15, speed = 0.5;
  const double drive_s = (stop_x - start_x) / speed;
  auto scene_at = [&](double t)
  {
    Scene s = base;
    s.robot.x_m = std::min(stop_x, start_x + speed * t);
    std::string error;
    EXPECT_TRUE(s.finalize(&error)) << error;
    return s;
  };
  const GroundTruthGrid truth = worldTruth(base, region(-1.0, 4.0, -1.5, 1.5));
  bool edge_left_view = false;
  const DriveStats stats =
      drive(scene_at, drive_s + 1.0, truth, true,
            [&](const FloorMap& map, const Pose2D& pose, double t)
            {
              // The edge band (the cells either side of x = 1.5) is out of view once the
              // robot is within ~0.5 m of it; it must stay a hazard.
              if (1.5 - pose.x_m < 0.45)
              {
                edge_left_view = true;
                const double obstacle =
                    shareOf(map, t, 1.48, 1.52, -0.6, 0.6, [](FloorClass c) { return c == FloorClass::kObstacle; });
                EXPECT_GE(obstacle, 0.9) << "edge band at t " << t;
              }
            });
  EXPECT_TRUE(edge_left_view);
  report("stairs_down_approach", stats);
  // Tolerance 1 cell: the edge lies on a cell border (x 1.5 m) and the truth's 5 mm ring makes the cell before it
  // (x 1.48-1.50 m, all floor) a hazard, which the map rightly calls floor. Measured: nothing deeper in any frame;
  // at worst 80 cells a frame (that row across the 1.4 m edge and along the stairwell's sides).
  expectSafe(stats, 1, 80);
  // The floor driven over (behind and under the robot now, long out of view) is still floor.
  const double t_end = (stats.frames - 1) / kRate;
  EXPECT_GE(shareOf(stats.map, t_end, 0.2, 1.0, -0.3, 0.3, [](FloorClass c) { return c == FloorClass::kFloor; }), 0.95);
  // Nothing of the stairwell beyond the edge is drivable.
  EXPECT_EQ(shareOf(stats.map, t_end, 1.54, 3.0, -0.6, 0.6, drivable), 0.0);
  EXPECT_GE(stats.fused[static_cast<int>(FloorClass::kFloor)].recall(), 0.9);
}

// A person-sized box (0.5 x 0.4 x 1.7 m) walks across the path 2 m ahead at 1 m/s and stops beside it; the
// robot stands. The floor it walked over is seen again and must be floor; where it stands is never drivable.
TEST(FloorMapDrive, PersonCrossingIsClearedWhereItWasAndKeptWhereItStands)
{
  const double start_y = -1.0, stop_y = 0.75, speed = 1.0;
  auto scene_at = [&](double t)
  {
    const double y = std::min(stop_y, start_y + speed * t);
    return sceneFromYaml(
        "name: person_crossing\ncamera: {height_m: 1.0, pitch_deg: 40}\nobjects:\n"
        "  - {type: box, at_m: [2.0, " +
        std::to_string(y) + "], size_m: [0.5, 0.4, 1.7]}\n");
  };
  const double walk_s = (stop_y - start_y) / speed;
  const Scene last = scene_at(walk_s + 1.0);
  const GroundTruthGrid truth = worldTruth(last, region(0.0, 4.0, -1.5, 1.5));
  const GroundTruthGrid with_robot = worldTruth(last, region(-1.0, 4.0, -1.5, 1.5));
  const DriveStats stats = drive(
      scene_at, walk_s + 1.0, truth, false, [](const FloorMap&, const Pose2D&, double) {}, &with_robot);
  report("person_crossing", stats);
  // Scored at the last frame (the person moves; the truth is where it stands then). Measured: nothing reached.
  expectSafe(stats, 0, 0);
  const double t_end = (stats.frames - 1) / kRate;
  // Walked over (x 1.75..2.25 while it passed y -1.0..0.35), seen again: floor.
  EXPECT_GE(shareOf(stats.map, t_end, 1.78, 2.22, -0.9, 0.35, [](FloorClass c) { return c == FloorClass::kFloor; }),
            0.9);
  // Where it stands (y 0.55..0.95): nothing drivable; its near face (x 1.75) an obstacle.
  EXPECT_EQ(shareOf(stats.map, t_end, 1.76, 2.24, 0.57, 0.93, drivable), 0.0);
  EXPECT_GE(shareOf(stats.map, t_end, 1.74, 1.78, 0.6, 0.9, [](FloorClass c) { return c == FloorClass::kObstacle; }),
            0.9);
}

// Level floor driven over for 3 s at 0.5 m/s: each frame's noise (far bump speckle, single obstacle cells)
// must not pile up in the map.
TEST(FloorMapDrive, LevelFloorNoiseDoesNotPileUp)
{
  const Scene base = sceneFromYaml("name: level_floor_drive\ncamera: {height_m: 1.0, pitch_deg: 40}\n");
  auto scene_at = [&](double t)
  {
    Scene s = base;
    s.robot.x_m = 0.5 * t;
    std::string error;
    EXPECT_TRUE(s.finalize(&error)) << error;
    return s;
  };
  const GroundTruthGrid truth = worldTruth(base, region(0.0, 5.5, -1.6, 1.6));
  const GroundTruthGrid with_robot = worldTruth(base, region(-1.0, 5.5, -1.6, 1.6));
  const DriveStats stats = drive(
      scene_at, 3.0, truth, true, [](const FloorMap&, const Pose2D&, double) {}, &with_robot);
  report("level_floor_drive", stats);
  expectSafe(stats, 0, 0);  // no hazard in the scene: the disc must still go somewhere
  FusedGrid fused;
  stats.map.snapshot((stats.frames - 1) / kRate, fused);
  const int fused_false = fused.class_counts[static_cast<int>(FloorClass::kBump)] +
                          fused.class_counts[static_cast<int>(FloorClass::kObstacle)];
  const double single_false = static_cast<double>(stats.single_frame_bump_obstacle) / stats.frames;
  std::printf(
      "level_floor_drive: false bump + obstacle cells: %.1f per single frame, %d in the fused map; fused "
      "floor cells %d\n",
      single_false, fused_false, fused.class_counts[static_cast<int>(FloorClass::kFloor)]);
  if (std::getenv("FLOOR_MAP_DEBUG"))
    for (int c = 0; c < fused.geometry.cols(); ++c)
      for (int r = 0; r < fused.geometry.rows(); ++r)
        if (fused.classes(r, c) == 3 || fused.classes(r, c) == 4)
          std::printf("false %d at %.2f %.2f evidence %.2f age %.2f\n", fused.classes(r, c),
                      fused.geometry.cellCenter(r, c).x(), fused.geometry.cellCenter(r, c).y(),
                      fused.layers[map_layers::kEvidence](r, c), fused.layers[map_layers::kAge](r, c));
  EXPECT_LE(fused_false, 0.1 * single_false + 0.5);
}

// The library's turn in place (src/sim/scenes/drives/turn_in_place.yaml: 90 deg left at 30 deg/s among a box, a
// barrel, a wall and a mat), played with the simulator's own trajectory: the map keeps what each heading saw.
TEST(FloorMapDrive, TurnInPlaceKeepsWhatEachHeadingSaw)
{
  Scene base;
  std::string error;
  ASSERT_TRUE(loadSceneFile(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/drives/turn_in_place.yaml", base, &error))
      << error;
  auto scene_at = [&](double t)
  {
    Scene at;
    EXPECT_TRUE(sceneAt(base, t, at, &error)) << error;
    return at;
  };
  const GroundTruthGrid truth = worldTruth(base, region(-1.0, 3.5, -2.0, 3.0));
  const DriveStats stats =
      drive(scene_at, trajectoryDuration(base), truth, true, [](const FloorMap&, const Pose2D&, double) {});
  report("turn_in_place", stats);
  // Tolerance 2 cells: the truth's 5 mm ring cells beside the box's near face and side (x 1.59, y -0.19) read floor,
  // and along the barrel's rim, where the edge runs diagonally through the cells, the cells it touches form a band
  // two deep: cells centred 8-15 mm inside the rim (x 1.39-1.41, y 1.03; x 1.65, y 1.05) are 2 cells from truth
  // floor and read floor, 16 of them in 14 frames (the rim placed a cell off). Measured: nothing deeper; at worst 25
  // cells a frame.
  expectSafe(stats, 2, 25);
  const double t_end = (stats.frames - 1) / kRate;
  // The box ahead was seen at the start (heading 0) and is out of view at the end (heading 90 deg): still there.
  EXPECT_GE(
      shareOf(stats.map, t_end, 1.58, 1.62, -0.55, -0.25, [](FloorClass c) { return c == FloorClass::kObstacle; }),
      0.8);
  // The box on the left, seen at the end: its near face (y 1.7).
  EXPECT_GE(shareOf(stats.map, t_end, 0.1, 0.5, 1.68, 1.72, [](FloorClass c) { return c == FloorClass::kObstacle; }),
            0.5);
  EXPECT_GE(stats.fused[static_cast<int>(FloorClass::kFloor)].recall(), 0.9);
}

}  // namespace
}  // namespace floor_features
