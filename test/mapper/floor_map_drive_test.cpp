// Floor memory on simulated drives: the classifier's grids of a moving robot fused into the map in odom
// (here the world frame), scored against the scene's truth at every frame.
#include "floor_features/mapper/floor_map.h"
#include "floor_features/sim/simulator.h"

#include "support/classifier_evaluation.h"
#include "support/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
constexpr double kRate = 30.0;       // [Hz] camera frames
constexpr double kDriveRate = 15.0;  // [Hz] the library's drives: grids at half the camera's rate, each one scored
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
                                   const Pose2D& pose, double now_s, const Pose2D& map_from_world = Pose2D())
{
  const double mc = std::cos(map_from_world.yaw_rad), ms = std::sin(map_from_world.yaw_rad);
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
      const FloorClass cls = map.classAt(map_from_world.x_m + mc * p.x() - ms * p.y(),
                                         map_from_world.y_m + ms * p.x() + mc * p.y(), now_s);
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
                 const GroundTruthGrid* safety_truth = nullptr,
                 const std::function<GroundTruthGrid(double)>& safety_truth_at = {})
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
    const test::SafetyScore safety = reachableHazards(map, FloorMapParams(),
                                                      safety_truth_at ? safety_truth_at(t)
                                                      : safety_truth  ? *safety_truth
                                                                      : truth,
                                                      pose, t);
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

// A person-sized box (0.5 x 0.4 x 1.7 m) walks across the path 2 m ahead at 1 m/s and stops beside it; the
// robot stands. The floor it walked over is seen again and must be floor; where it stands is never drivable.
void personCrossingIsClearedWhereItWasAndKeptWhereItStands()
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
  // Safety at every frame against the truth of that frame (the person where it is then).
  const DriveStats stats = drive(
      scene_at, walk_s + 1.0, truth, true, [](const FloorMap&, const Pose2D&, double) {}, nullptr,
      [&](double t) { return worldTruth(scene_at(t), region(-1.0, 4.0, -1.5, 1.5)); });
  report("person_crossing", stats);
  // Tolerance 2 cells: the person moves 3.3 cm a frame; the row its leading side steps into (and the truth's ring
  // beyond it) still holds the floor of the frames before. Measured: nothing deeper; at worst 26 cells a frame.
  expectSafe(stats, 2, 30);
  const double t_end = (stats.frames - 1) / kRate;
  // Walked over (x 1.75..2.25 while it passed y -1.0..0.35), seen again: floor.
  EXPECT_GE(shareOf(stats.map, t_end, 1.78, 2.22, -0.9, 0.35, [](FloorClass c) { return c == FloorClass::kFloor; }),
            0.9);
  // Where it stands (y 0.55..0.95): nothing drivable; its near face (x 1.75) an obstacle.
  EXPECT_EQ(shareOf(stats.map, t_end, 1.76, 2.24, 0.57, 0.93, drivable), 0.0);
  EXPECT_GE(shareOf(stats.map, t_end, 1.74, 1.78, 0.6, 0.9, [](FloorClass c) { return c == FloorClass::kObstacle; }),
            0.9);
}

// ---- The drives of the library (src/sim/scenes/drives), each scored at every frame -------------------------

/// A planar transform (x, y, yaw) applied to a point.
Eigen::Vector2d apply(const Pose2D& t, const Eigen::Vector2d& p)
{
  const double c = std::cos(t.yaw_rad), s = std::sin(t.yaw_rad);
  return { t.x_m + c * p.x() - s * p.y(), t.y_m + s * p.x() + c * p.y() };
}
Pose2D compose(const Pose2D& a, const Pose2D& b)
{
  const Eigen::Vector2d p = apply(a, Eigen::Vector2d(b.x_m, b.y_m));
  return { p.x(), p.y(), a.yaw_rad + b.yaw_rad };
}
Pose2D inverse(const Pose2D& t)
{
  const double c = std::cos(t.yaw_rad), s = std::sin(t.yaw_rad);
  return { -c * t.x_m - s * t.y_m, s * t.x_m - c * t.y_m, -t.yaw_rad };
}
Pose2D pose2D(const PlanarPose& p)
{
  return { p.x_m, p.y_m, p.yaw_rad };
}

/// One drive of the library and what its safety may be.
struct DriveCase
{
  const char* file;     ///< src/sim/scenes/drives/FILE.yaml
  int tolerance_cells;  ///< reached hazard cells this near truth-drivable ones are the fringe ...
  int max_fringe;       ///< ... at most this many in any frame; nothing deeper in any frame
  /// Run after the drive (the map at its end), or null.
  void (*after)(const DriveStats& stats, double t_end_s);
  double rate_hz = kDriveRate;  ///< grids a second, each one scored
  /// A drive of its own instead of the file's (its checks inside), or null.
  void (*own_drive)() = nullptr;
  /// The drive (an earlier case) whose frames these are: the same scene, sensor and true trajectory, another
  /// reported odometry. Its frames are classified instead of rendered again when it ran in this process.
  const char* same_frames_as = nullptr;
};

std::ostream& operator<<(std::ostream& os, const DriveCase& c)
{
  return os << c.file;
}

/// The last frame: fused against single-frame over the cells both the map and the truth know (world cells, the map
/// read through map_from_world, the grid through the robot's true pose).
void tallyMapAndFrame(DriveStats& stats, const FloorMap& map, const ClassifiedGrid& grid, const GroundTruthGrid& truth,
                      const Pose2D& true_pose, const Pose2D& map_from_world, double t)
{
  const GridGeometry& g = truth.geometry;
  const Pose2D base_from_world = inverse(true_pose);
  for (int col = 0; col < g.cols(); ++col)
    for (int r = 0; r < g.rows(); ++r)
    {
      const FloorClass want = static_cast<FloorClass>(truth.classes(r, col));
      const Eigen::Vector2d p = g.cellCenter(r, col);
      const Eigen::Vector2d m = apply(map_from_world, p);
      const FloorClass fused = map.classAt(m.x(), m.y(), t);
      if (want == FloorClass::kUnknown || fused == FloorClass::kUnknown)
        continue;
      tally(stats.fused, want, fused);
      int gr = 0, gc = 0;
      const Eigen::Vector2d b = apply(base_from_world, p);
      const FloorClass one = grid.geometry.cellOf(b.x(), b.y(), gr, gc) ? static_cast<FloorClass>(grid.classes(gr, gc))
                                                                        : FloorClass::kUnknown;
      tally(stats.single, want, one);
    }
}

/// What the classifier reads of a rendered frame.
struct RenderedFrame
{
  DepthImage16 depth;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
};

/// Every drive of the library (defined with the test's checks, below).
const std::vector<DriveCase>& driveCases();

/// The frames of drives played in this process, by drive file: a drive that differs from another only in its reported
/// odometry (DriveCase::same_frames_as) classifies that drive's frames instead of rendering the same ones again.
std::map<std::string, std::vector<RenderedFrame>>& playedFrames()
{
  static std::map<std::string, std::vector<RenderedFrame>> frames;
  return frames;
}

/// The drive played as the robot lives it: the simulator's trajectory and moving objects at each frame, the frame
/// classified with the sensor's noise profile and fused at the pose the scene's odometry reports. Every frame is
/// scored in the world against the truth at that frame (one truth when nothing moves): the map read at the point of
/// odom where the robot believes a world cell is, given where it truly stands.
/// `file` keeps its frames when a drive has the same frames (`same_frames_as`: that drive's file, if it was played in
/// this process; its first and last frames are rendered again and must be equal, and so must the true poses).
void playDrive(const Scene& base, double rate_hz, DriveStats& stats, int& frames_with_hazard_reached,
               const FloorMapParams& map_params = FloorMapParams(), const std::string& file = std::string(),
               const char* same_frames_as = nullptr)
{
  ClassifierParams classifier_params;
  classifier_params.noise.sensor_profile = test::sensorProfileOf(base);
  FloorClassifier classifier(classifier_params);
  FloorMap map(map_params);
  SimulatedFrame frame;
  const double duration_s = trajectoryDuration(base);
  const int frames = static_cast<int>(std::lround(duration_s * rate_hz)) + 1;
  // The truth's region: the path's bounding box and 3 m around (the grid's reach), in the world.
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (int f = 0; f < frames; ++f)
  {
    const PlanarPose p = trajectoryPose(base, f / rate_hz);
    min_x = std::min(min_x, p.x_m), max_x = std::max(max_x, p.x_m);
    min_y = std::min(min_y, p.y_m), max_y = std::max(max_y, p.y_m);
  }
  const double margin_m = base.motions.empty() ? 3.0 : 2.5;
  const GridGeometry area =
      region(kRes * std::floor((min_x - margin_m) / kRes), kRes * std::ceil((max_x + margin_m) / kRes),
             kRes * std::floor((min_y - margin_m) / kRes), kRes * std::ceil((max_y + margin_m) / kRes));
  const GroundTruthGrid still_truth = worldTruth(base, area);
  frames_with_hazard_reached = 0;
  std::string error;
  const auto shared = same_frames_as ? playedFrames().find(same_frames_as) : playedFrames().end();
  const std::vector<RenderedFrame>* reused = shared != playedFrames().end() ? &shared->second : nullptr;
  if (reused)
  {
    ASSERT_EQ(reused->size(), static_cast<std::size_t>(frames)) << same_frames_as;
  }
  std::vector<RenderedFrame>* kept = nullptr;
  const bool frames_wanted =
      std::any_of(driveCases().begin(), driveCases().end(),
                  [&](const DriveCase& c) { return c.same_frames_as && file == c.same_frames_as; });
  if (frames_wanted && !reused)
  {
    kept = &playedFrames()[file];
    kept->clear();
  }
  for (int f = 0; f < frames; ++f)
  {
    const double t = f / rate_hz;
    Scene at;
    ASSERT_TRUE(sceneAt(base, t, at, &error)) << error;
    RenderedFrame rendered;
    if (!reused || f == 0 || f + 1 == frames)
    {
      renderFrame(at, frame, static_cast<std::uint64_t>(f));
      rendered = { frame.depth, frame.intrinsics, frame.base_from_camera };
    }
    if (reused)
    {
      const RenderedFrame& same = (*reused)[static_cast<std::size_t>(f)];
      if (f == 0 || f + 1 == frames)
      {
        ASSERT_EQ(rendered.depth.data, same.depth.data)
            << file << " frame " << f << " is not " << same_frames_as << "'s";
        ASSERT_TRUE(rendered.base_from_camera.isApprox(same.base_from_camera, 0.0)) << file << " frame " << f;
      }
      rendered = same;
    }
    else if (kept)
      kept->push_back(rendered);
    const ClassifiedGrid& grid =
        classifier.classify(rendered.depth.view(), rendered.intrinsics, rendered.base_from_camera);
    const Pose2D odom_pose = pose2D(reportedOdometry(base, t));
    const FuseResult result = map.fuse(grid, odom_pose, t);
    EXPECT_FALSE(result.cleared) << result.clear_reason;
    stats.max_fuse_ms = std::max(stats.max_fuse_ms, result.fuse_ms);
    ++stats.frames;
    // Map from world: the robot's believed pose in odom after its true pose in the world.
    const Pose2D true_pose = pose2D(trajectoryPose(base, t));
    const Pose2D map_from_world = compose(odom_pose, inverse(true_pose));
    const GroundTruthGrid moving_truth = base.motions.empty() ? GroundTruthGrid() : worldTruth(at, area);
    const GroundTruthGrid& truth = base.motions.empty() ? still_truth : moving_truth;
    const test::SafetyScore safety = reachableHazards(map, map_params, truth, true_pose, t, map_from_world);
    test::addSafety(stats.safety, safety);
    frames_with_hazard_reached += safety.reached > 0 ? 1 : 0;
    stats.single_frame_bump_obstacle += grid.class_counts[static_cast<int>(FloorClass::kBump)] +
                                        grid.class_counts[static_cast<int>(FloorClass::kObstacle)];
    if (f + 1 == frames)
      tallyMapAndFrame(stats, map, grid, truth, true_pose, map_from_world, t);
    if (std::getenv("FLOOR_MAP_DEBUG") && safety.reached > 0)
      std::printf("frame %d at %.2f %.2f: %s\n", f, true_pose.x_m, true_pose.y_m, test::safetySummary(safety).c_str());
  }
  stats.map = map;
}

bool isObstacle(FloorClass c)
{
  return c == FloorClass::kObstacle;
}

// After the stairs drive (the edge 2.0 m ahead of the start, 0.35 m ahead of base_footprint at the end, in the
// blind zone): the edge band is still a hazard, the floor driven over still floor, nothing beyond the edge drivable.
void stairsEdgeRemembered(const DriveStats& stats, double t_end)
{
  EXPECT_GE(shareOf(stats.map, t_end, 1.98, 2.02, -0.6, 0.6, isObstacle), 0.9) << "the edge band, out of view";
  EXPECT_GE(shareOf(stats.map, t_end, 0.7, 1.5, -0.3, 0.3, [](FloorClass c) { return c == FloorClass::kFloor; }), 0.95);
  EXPECT_EQ(shareOf(stats.map, t_end, 2.04, 3.5, -0.6, 0.6, drivable), 0.0);
  EXPECT_GE(stats.fused[static_cast<int>(FloorClass::kFloor)].recall(), 0.9);
}

// Level floor: each frame's noise (far bump speckle, single obstacle cells) must not pile up in the map.
void levelNoiseDoesNotPileUp(const DriveStats& stats, double t_end)
{
  FusedGrid fused;
  stats.map.snapshot(t_end, fused);
  const int fused_false = fused.class_counts[static_cast<int>(FloorClass::kBump)] +
                          fused.class_counts[static_cast<int>(FloorClass::kObstacle)];
  const double single_false = static_cast<double>(stats.single_frame_bump_obstacle) / stats.frames;
  std::printf("level_floor_drive: false bump + obstacle cells: %.1f per single frame, %d in the fused map\n",
              single_false, fused_false);
  EXPECT_LE(fused_false, 0.1 * single_false + 0.5);
}

// The turn in place among obstacles: the map keeps what each heading saw.
void turnKeepsWhatEachHeadingSaw(const DriveStats& stats, double t_end)
{
  // The box ahead was seen at the start (heading 0) and is out of view at the end (heading 90 deg): still there.
  EXPECT_GE(shareOf(stats.map, t_end, 1.58, 1.62, -0.55, -0.25, isObstacle), 0.8);
  // The box on the left, seen at the end: the cells its near face crosses (the box yawed 20 deg: the face runs
  // y = 1.712 m + tan 20 deg (x - 0.368 m)); the floor in front of it is its foot, floor.
  int face = 0, face_obstacle = 0;
  for (double x = 0.1 + 0.5 * kRes; x < 0.5; x += kRes)
  {
    ++face;
    face_obstacle += isObstacle(stats.map.classAt(x, 1.712 + std::tan(20.0 * M_PI / 180.0) * (x - 0.368), t_end));
  }
  EXPECT_GE(face_obstacle, 0.9 * face) << face_obstacle << " of " << face;
  EXPECT_GE(stats.fused[static_cast<int>(FloorClass::kFloor)].recall(), 0.9);
}

class FloorMapDrives : public ::testing::TestWithParam<DriveCase>
{
};

TEST_P(FloorMapDrives, NoFrameLetsTheChairReachAHazardBeyondTheTolerance)
{
  const DriveCase& c = GetParam();
  if (c.own_drive)
  {
    c.own_drive();
    return;
  }
  Scene base;
  std::string error;
  ASSERT_TRUE(
      loadSceneFile(std::string(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/drives/") + c.file + ".yaml", base, &error))
      << error;
  DriveStats stats;
  int frames_reached = 0;
  FloorMapParams map_params;
  if (std::getenv("FLOOR_MAP_NO_GROWTH"))
    map_params.odometry_scale_uncertainty = map_params.odometry_yaw_uncertainty_rad_per_m = 0.0;
  playDrive(base, c.rate_hz, stats, frames_reached, map_params, c.file, c.same_frames_as);
  report(c.file, stats);
  std::printf("%s: worst frame %d reached (deepest %d), %d of %d frames reach a hazard cell; tolerance %d cells\n",
              c.file, stats.safety.worst_frame_reached, stats.safety.deepest, frames_reached, stats.frames,
              c.tolerance_cells);
  expectSafe(stats, c.tolerance_cells, c.max_fringe);
  if (c.after)
    c.after(stats, (stats.frames - 1) / c.rate_hz);
}

// Tolerances in cells and the fringe (reached cells within it) in the worst frame, measured at 15 Hz (README, Floor
// memory). Where the truth's 5 mm ring makes the cell before an edge on a cell border a hazard, that cell reads
// floor, rightly: 1 cell. Where an edge runs diagonally through the cells (the platform edges, the barrel's rim) or
// two ring cells meet at a corner (the stairwell's), the truth's band is two cells deep: 2. The person of
// drives/person_crossing is not here: it walks out of view onto floor the map remembers (its far side, at the edge
// of the field of view, up to 8 cells deep, 42 cells in the worst frame); person_crossing_in_view scores a
// crossing in view. FLOOR_MAP_NO_GROWTH=1 plays the drives without the odometry growth of remembered hazards.
const std::vector<DriveCase>& driveCases()
{
  static const std::vector<DriveCase> cases {
    DriveCase { "level_floor_drive", 0, 0, levelNoiseDoesNotPileUp },
    // The row before the edge (x 1.98-2.00) across the 1.4 m stairs and the stairwell's sides.
    DriveCase { "stairs_down_approach", 1, 85, stairsEdgeRemembered },
    // Ring cells beside the box; the barrel's rim runs diagonally (cells 8-15 mm inside it).
    // At 30 Hz: the box on the left, seen at grazing in the last 0.5 s, needs the frames.
    DriveCase { "turn_in_place", 2, 28, turnKeepsWhatEachHeadingSaw, kRate },
    // The edge diagonal through the cells, and at 2-2.5 m placed a cell late (README, Limitations).
    DriveCase { "platform_edge_20deg", 2, 80, nullptr }, DriveCase { "platform_edge_35deg", 2, 100, nullptr },
    DriveCase { "platform_edge_45deg", 2, 90, nullptr },
    // The ring cells along the hole's near side, in view.
    DriveCase { "hole_passed_beside", 1, 5, nullptr },
    DriveCase { "stairs_down_odometry_over", 1, 45, nullptr, kDriveRate, nullptr, "stairs_down_approach" },
    // One cell at the stairwell's corner (x 1.99, y 0.71), in view at 1.7 m, in one frame.
    DriveCase { "stairs_down_odometry_under", 2, 60, nullptr, kDriveRate, nullptr, "stairs_down_approach" },
    DriveCase { "stairs_down_d4xx", 1, 65, nullptr },
    // The stairwell's corners: ring cells outside its sides (y +-0.71, x 2.05-2.09).
    DriveCase { "stairs_down_tof", 2, 85, nullptr }, DriveCase { "turn_beside_drop", 1, 25, nullptr },
    // The truth's ring cells along the edge (y -0.60 on a cell border). Without the growth of remembered
    // hazards (FLOOR_MAP_NO_GROWTH=1): 2 deep, 123 cells in the worst frame, the edge behind the chair.
    DriveCase { "drop_beside_odometry", 1, 70, nullptr },
    // The person crossing in view with the robot standing (a scene of its own, not a file: see above).
    DriveCase { "person_crossing_in_view", 2, 30, nullptr, kRate,
                personCrossingIsClearedWhereItWasAndKeptWhereItStands }
  };
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Library, FloorMapDrives, ::testing::ValuesIn(test::sweepCases("drives", driveCases())),
                         [](const ::testing::TestParamInfo<DriveCase>& info) { return std::string(info.param.file); });

}  // namespace
}  // namespace floor_features
