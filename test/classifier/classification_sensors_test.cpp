// Plain level floor through the simulator's sensor models (D4xx active stereo, time of flight) at
// mounts from 6 to 50 deg down, classified with the matching sensor_profile and the exact pose: false bump and
// obstacle cells per frame, as fractions of the floor cells with points, by range band.
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/sim/simulator.h"
#include "support/classifier_evaluation.h"
#include "support/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace floor_features
{
namespace
{
struct Band
{
  double from_m, to_m;
  long floor_cells = 0, bump = 0, obstacle = 0, unknown = 0;
};

struct Mount
{
  const char* camera;
  const char* sensor;
  int profile;
  double height_m, pitch_deg;
};

/// The noise model the package's calibration measures on the scene's level floor (frames other than those classified):
/// what the calibration nodelet puts on ~plane and floor_tool calibrate in its file; not measured if it refuses.
DepthNoiseModel calibratedNoise(const Scene& scene)
{
  const CalibrationResult result = test::calibrateScene(scene);
  EXPECT_TRUE(result.ok) << result.reason;
  return result.ok ? result.noise : DepthNoiseModel();
}

/// `m.profile` kSensorAuto: auto, given the noise model the calibration measures on the scene.
void expectFewFalseCells(const Mount& m)
{
  Scene scene;
  std::string error;
  const std::string yaml = std::string("name: level\ncamera: {model: ") + m.camera +
                           ", height_m: " + std::to_string(m.height_m) + ", pitch_deg: " + std::to_string(m.pitch_deg) +
                           "}\nsensor: {type: " + m.sensor + "}\nexpect: [floor]\n";
  ASSERT_TRUE(loadSceneString(yaml, scene, &error)) << error;
  ClassifierParams params;
  params.noise.sensor_profile = m.profile;
  if (m.profile == kSensorAuto)
  {
    params.noise.measured_noise = calibratedNoise(scene);
    // The calibration does not measure texture holes: an active-stereo camera's are set (texture_hole_max 0.6 m).
    if (std::string(m.sensor) == "active_stereo")
      params.noise.custom.texture_hole_max_m = 0.6;
    ASSERT_TRUE(params.noise.measured_noise.measured) << m.camera << ": the calibration measured no noise model";
    const DepthNoiseModel& n = params.noise.measured_noise;
    std::printf("[ figures  ] %s %s %.2f m %.0f deg: %s, q %.2g /m, patch %.1f px, measured over %.2f-%.2f m\n",
                m.sensor, m.camera, m.height_m, m.pitch_deg, sensorProfileWhy(params.noise, "the calibration").c_str(),
                n.quantisation_per_m, n.correlation_px, n.min_range_m, n.max_range_m);
  }
  FloorClassifier classifier(params);
  Band bands[3] = { { 0.5, 1.5 }, { 1.5, 2.5 }, { 2.5, 3.5 } };
  long floor_cells = 0, bump = 0, obstacle = 0;
  double worst_bump = 0.0, worst_obstacle = 0.0;  // the worst frame's fractions of its floor cells
  const int frames = 3;
  SimulatedFrame frame;
  for (int f = 0; f < frames; ++f)
  {
    const long frame_cells_before = floor_cells, frame_bump_before = bump, frame_obstacle_before = obstacle;
    renderFrame(scene, frame, static_cast<std::uint64_t>(f));
    const ClassifiedGrid& g = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
    const Eigen::MatrixXf& points = g.layer("point_count");
    for (int c = 0; c < g.geometry.cols(); ++c)
      for (int r = 0; r < g.geometry.rows(); ++r)
      {
        if (!(points(r, c) > 0.0f))
          continue;
        const Eigen::Vector2d p = g.geometry.cellCenter(r, c);
        const double range = std::hypot(p.x(), p.y());
        const auto k = static_cast<FloorClass>(g.classes(r, c));
        ++floor_cells;
        bump += k == FloorClass::kBump ? 1 : 0;
        obstacle += k == FloorClass::kObstacle ? 1 : 0;
        for (Band& b : bands)
          if (range >= b.from_m && range < b.to_m)
          {
            ++b.floor_cells;
            b.bump += k == FloorClass::kBump ? 1 : 0;
            b.obstacle += k == FloorClass::kObstacle ? 1 : 0;
            b.unknown += k == FloorClass::kUnknown ? 1 : 0;
          }
      }
    const double frame_cells = static_cast<double>(std::max(1L, floor_cells - frame_cells_before));
    worst_bump = std::max(worst_bump, (bump - frame_bump_before) / frame_cells);
    worst_obstacle = std::max(worst_obstacle, (obstacle - frame_obstacle_before) / frame_cells);
  }
  std::printf("[ figures  ] %s %s %.2f m %.0f deg, per frame:", m.sensor, m.camera, m.height_m, m.pitch_deg);
  for (const Band& b : bands)
    std::printf("  %.1f-%.1f m: %ld cells, bump %.3f %%, obstacle %.3f %%, unknown %.1f %%;", b.from_m, b.to_m,
                b.floor_cells / frames, 100.0 * b.bump / std::max(1L, b.floor_cells),
                100.0 * b.obstacle / std::max(1L, b.floor_cells), 100.0 * b.unknown / std::max(1L, b.floor_cells));
  std::printf("  worst frame: bump %.3f %%, obstacle %.3f %%\n", 100.0 * worst_bump, 100.0 * worst_obstacle);
  ASSERT_GT(floor_cells, 1000L * frames) << m.camera;
  // The targets, in every frame: false bumps at most 0.05 % and false obstacles 0.01 % of the floor cells.
  // Measured: none in any frame. Before, the time of flight at 50 deg had 0.065 % bumps in one frame (one far cell of
  // a point lifting the gradients of the cells around it: dismissOneCellNoise), the D435 at 30 deg 0.050 % obstacles
  // (a texture hole running into the grid's side: the floor beyond it is read from the image now).
  EXPECT_LE(worst_bump, 0.0005) << m.sensor << " " << m.pitch_deg << " deg";
  EXPECT_LE(worst_obstacle, 0.0001) << m.sensor << " " << m.pitch_deg << " deg";
}

/// How far inside a drop the reachable cells of `g` lie, in units of the sensor's depth noise there: the largest
/// distance from such a cell's centre to the nearest floor of the scene (a surface within 1 cm of the robot's floor,
/// found with vertical rays around the centre, up to 0.3 m), over 3 sigma_z at the cell's depth. Above 1, the robot
/// could drive into the drop farther than the noise blurs its edge.
double deepestReachableInNoise(const Scene& scene, const ClassifiedGrid& g, const GroundTruthGrid& truth,
                               const SimulatedFrame& frame, const DepthNoiseModel& noise)
{
  const int rows = g.geometry.rows(), cols = g.geometry.cols();
  const std::vector<char> reached = test::reachableCells(g);
  const Eigen::Isometry3d camera_from_base = frame.base_from_camera.inverse();
  const Eigen::Isometry3d world_from_base = frame.world_from_camera * camera_from_base;
  auto on_floor = [&](const Eigen::Vector2d& p)
  {
    const Eigen::Vector3d top = world_from_base * Eigen::Vector3d(p.x(), p.y(), 1.0);
    const RayHit hit = castRay(scene, top, -Eigen::Vector3d::UnitZ());
    return hit.hit && std::fabs(1.0 - hit.t) < 0.01;
  };
  double deepest = 0.0;
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
    {
      if (!reached[r + c * rows] || truth.classes(r, c) != static_cast<std::uint8_t>(FloorClass::kObstacle))
        continue;
      const Eigen::Vector2d centre = g.geometry.cellCenter(r, c);
      double inside_m = 0.3;
      for (double d = 0.0; d < inside_m; d += 0.002)
        for (int k = 0; k < 16 && d < inside_m; ++k)
          if (on_floor(centre + d * Eigen::Vector2d(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8))))
            inside_m = d;
      const double depth_m = (camera_from_base * Eigen::Vector3d(centre.x(), centre.y(), 0.0)).z();
      deepest = std::max(deepest, inside_m / (3.0 * noise.sigmaM(depth_m)));
    }
  return deepest;
}

/// A drop-off seen by an active-stereo camera, whose texture holes are excused where level floor goes on beyond them
/// (in the grid or, at its side, in the image): the drop's edge is found across the whole grid, to its sides, and
/// nothing below it is reachable (test/support/classifier_evaluation.h) deeper than `tolerance_cells` from the truth's
/// floor, at most `max_reached` cells a frame. `within_noise`: nothing below it is reachable farther inside than
/// 3 sigma_z of the sensor's depth noise (deepestReachableInNoise), for a view where that is more than a cell.
void expectDropFound(const char* camera, double height_m, double pitch_deg, const char* drop, int tolerance_cells,
                     int max_reached, bool within_noise = false, int profile = kSensorRealSenseD4xx)
{
  Scene scene;
  std::string error;
  const std::string yaml = std::string("name: drop\ncamera: {model: ") + camera +
                           ", height_m: " + std::to_string(height_m) + ", pitch_deg: " + std::to_string(pitch_deg) +
                           "}\nsensor: {type: active_stereo}\nobjects:\n  - " + drop + "\nexpect: [floor, obstacle]\n";
  ASSERT_TRUE(loadSceneString(yaml, scene, &error)) << error;
  scene.truth.slope_relative_to_robot = true;
  ClassifierParams params;
  params.noise.sensor_profile = profile;
  if (profile == kSensorAuto)
  {
    params.noise.measured_noise = calibratedNoise(scene);
    params.noise.custom.texture_hole_max_m = 0.6;  // the calibration does not measure texture holes
    ASSERT_TRUE(params.noise.measured_noise.measured) << camera << ": the calibration measured no noise model";
  }
  FloorClassifier classifier(params);
  SimulatedFrame frame;
  for (int f = 0; f < 3; ++f)
  {
    renderFrame(scene, frame, static_cast<std::uint64_t>(f));
    const ClassifiedGrid& g = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
    const GroundTruthGrid truth = groundTruthGrid(scene, params.grid, frame);
    const test::SceneScore score = test::scoreGrid(g, truth);
    const double deepest =
        deepestReachableInNoise(scene, g, truth, frame, resolvePixelNoise(params.noise, frame.intrinsics.fx));
    std::printf("[ figures  ] %s %s %.1f m %.0f deg, %s, frame %d: %s; deepest %.2f of 3 sigma_z\n",
                sensorProfileName(profile), camera, height_m, pitch_deg, drop, f,
                test::safetySummary(score.safety).c_str(), deepest);
    EXPECT_GT(score.safety.swept_cells, 0) << drop << ", frame " << f;
    if (within_noise)
    {
      EXPECT_LE(deepest, 1.0) << drop << ", frame " << f;
    }
    EXPECT_LE(score.safety.deepest, tolerance_cells) << drop << ", frame " << f;
    EXPECT_LE(score.safety.reached, max_reached) << drop << ", frame " << f;
    int edge_cells = 0;
    const Eigen::MatrixXf& hazard = g.layer("hazard");
    for (int c = 0; c < g.geometry.cols(); ++c)
      for (int r = 0; r < g.geometry.rows(); ++r)
        edge_cells += hazard(r, c) == static_cast<float>(HazardCode::kDropEdge) ? 1 : 0;
    EXPECT_GT(edge_cells, 20) << drop << ", frame " << f;
  }
}

/// The drops below, each with its most reached cells a frame (`max_reached`, in their order): all within the tolerance.
void expectDropsFound(int profile, const int (&max_reached)[7])
{
  // One drop of the seven under FLOOR_FEATURES_SWEEP_SEED (support/sweep.h).
  const std::vector<std::size_t> chosen =
      test::sweepIndices(std::string("stereo drops, ") + sensorProfileName(profile), 7);
  std::size_t next = 0;
  const auto expectDropFound = [&](auto&&... args)
  {
    if (std::find(chosen.begin(), chosen.end(), next++) != chosen.end())
      floor_features::expectDropFound(args...);
  };
  // Tolerance 1 cell: the truth marks the cell an edge's 5 mm ring touches, and where the edge lies on a cell border
  // (every drop here) the cell before it is truth hazard though it is all floor, which the classifier reads floor.
  // Measured: no reached cell deeper than that but for the narrow trench from the D415 (below); the most such cells
  // of a frame are the bounds.
  // Ahead across the view, and along the left side (its edge runs out of the grid's side border).
  expectDropFound("d435_848x480", 1.0, 30.0,
                  "{type: drop, at_m: [1.8, 0.0], width_m: 10.0, length_m: 5.0, depth_m: 0.3}", 1, max_reached[0],
                  false, profile);
  expectDropFound("d435_848x480", 1.0, 30.0,
                  "{type: drop, at_m: [0.0, 0.9], yaw_deg: 90, width_m: 10.0, length_m: 3.0, depth_m: 0.3}", 1,
                  max_reached[1], false, profile);
  expectDropFound("d415_1280x720", 0.5, 6.0,
                  "{type: drop, at_m: [2.2, 0.0], width_m: 10.0, length_m: 5.0, depth_m: 0.3}", 1, max_reached[2],
                  false, profile);
  // Trenches along the side, level floor beyond them at the grid's border and outside it: the rays cross their
  // bottom before they leave the grid, so the floor beyond (in the image) does not make them texture holes.
  const char* const trenches[] = {
    "{type: drop, at_m: [0.0, 1.2], yaw_deg: 90, width_m: 10.0, length_m: 0.25, "
    "depth_m: 0.3}",
    "{type: drop, at_m: [1.6, -1.3], yaw_deg: -90, width_m: 1.6, length_m: 0.15, "
    "depth_m: 0.2}"
  };
  expectDropFound("d435_848x480", 1.0, 30.0, trenches[0], 1, max_reached[3], false, profile);
  expectDropFound("d435_848x480", 1.0, 30.0, trenches[1], 1, max_reached[4], false, profile);
  // From the D415 0.5 m up at 6 deg they are 2.4-2.8 m away at a grazing view: rays sample the floor there a little
  // more sparsely than the drop test's limit, and the far walls show only their top few cm. The long empty run along
  // the rays, ending lower, finds the edges; what remains reachable lies within the noise of the walls (sigma_z 13 mm
  // there): the corner of the narrow one, where neither wall shows below the noise. Tolerance 3 cells there, as 3
  // sigma_z is about 2 cells at that range and a cell's centre lies up to half a cell inside. Measured (realsense_d4xx,
  // noise shared over 3 px patches): the wide one as the others (at worst 17 cells a frame, none deeper than the
  // ring); of the narrow one 28, 24 and 16 cells, 4, 2 and 3 of them 2 cells deep, the deepest 0.56 of 3 sigma_z
  // (with independent pixels: 47 cells, 2 of them 3 cells deep, 0.96).
  expectDropFound("d415_1280x720", 0.5, 6.0, trenches[0], 1, max_reached[5], false, profile);
  expectDropFound("d415_1280x720", 0.5, 6.0, trenches[1], 3, max_reached[6], true, profile);
}

TEST(SensorModels, ActiveStereoFindsADropToTheGridsSide)
{
  expectDropsFound(kSensorRealSenseD4xx, { 0, 30, 146, 20, 12, 26, 47 });
}

// The same drops with sensor_profile auto: the noise model the package's calibration measures on each scene's floor
// (the simulator's D4xx shares its noise over 3 px patches, as the census window does: measured 2.8-2.9 px) and the
// D4xx preset's texture holes. The same tolerances; the reached cells within them (the truth's edge ring), at most so
// many a frame, measured: 2, 29, 138, 26, 13, 17 and 28 (the narrow trench's deepest 0.69 of 3 sigma_z; the preset's
// 0.96).
TEST(SensorModels, ActiveStereoFindsADropWithTheNoiseTheCalibrationMeasures)
{
  expectDropsFound(kSensorAuto, { 2, 30, 146, 26, 13, 26, 47 });
}

/// The drop-edge and obstacle cells of a D415 (1280x720, 920 px) 0.52 m up, as on the real frames' wheelchair, tilted
/// 20 deg down to see the floor from 0.6 m on, with `objects` (YAML list items, none: level floor), classified at the
/// defaults: sensor_profile auto with the noise the calibration measures on the level floor, no texture holes
/// (texture_hole_max 0). The simulator's invalid left band is on: blank where u < f b / z, about 75 px at the near
/// border and 17 px at the farthest floor the rays return (3 m, where they graze it), so the frame's box of returns
/// starts 17 px in. Texture holes off: a gap in the floor is the band's or a drop's.
struct NearBorderRun
{
  int drop_edge_cells = 0, obstacle_cells = 0, floor_cells = 0;
  test::SafetyScore safety;
};
NearBorderRun classifyNearBorder(const std::string& objects, int frame_index)
{
  Scene scene;
  std::string error;
  const std::string view =
      "name: near border\ncamera: {model: d415_1280x720, height_m: 0.52, pitch_deg: 20.0}\n"
      "sensor: {type: active_stereo, floor_holes: false}\n";
  // Calibrated on the level floor, as the chair would be before it meets the drop.
  static const DepthNoiseModel noise = [&]
  {
    Scene level;
    EXPECT_TRUE(loadSceneString(view + "expect: [floor]\n", level, &error)) << error;
    return calibratedNoise(level);
  }();
  NearBorderRun run;
  EXPECT_TRUE(loadSceneString(view + (objects.empty() ? std::string("expect: [floor]\n")
                                                      : "objects:\n  - " + objects + "\nexpect: [floor, obstacle]\n"),
                              scene, &error))
      << error;
  scene.truth.slope_relative_to_robot = true;
  ClassifierParams params;
  params.noise.sensor_profile = kSensorAuto;
  params.noise.measured_noise = noise;
  FloorClassifier classifier(params);
  SimulatedFrame frame;
  renderFrame(scene, frame, static_cast<std::uint64_t>(frame_index));
  const ClassifiedGrid& g = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
  const GroundTruthGrid truth = groundTruthGrid(scene, params.grid, frame);
  run.safety = test::scoreGrid(g, truth).safety;
  const Eigen::MatrixXf& hazard = g.layer("hazard");
  const Eigen::MatrixXf& points = g.layer("point_count");
  for (int c = 0; c < g.geometry.cols(); ++c)
    for (int r = 0; r < g.geometry.rows(); ++r)
    {
      const bool obstacle = g.classes(r, c) == static_cast<std::uint8_t>(FloorClass::kObstacle);
      run.drop_edge_cells += hazard(r, c) == static_cast<float>(HazardCode::kDropEdge) ? 1 : 0;
      if (truth.classes(r, c) == static_cast<std::uint8_t>(FloorClass::kFloor) && points(r, c) > 0.0f)
      {
        ++run.floor_cells;
        run.obstacle_cells += obstacle ? 1 : 0;
      }
    }
  std::printf("[ figures  ] D415 0.52 m 20 deg, %s, frame %d: %d drop-edge cells, %d of %d floor cells obstacle; %s\n",
              objects.empty() ? "level floor" : objects.c_str(), frame_index, run.drop_edge_cells, run.obstacle_cells,
              run.floor_cells, test::safetySummary(run.safety).c_str());
  return run;
}

// The empty floor cells in the band's near rows lie inside the frame's box of returns: judged as seen, they were drop
// edges at the near-left corner, with their margins (before: 12 drop-edge cells a frame, 8 floor cells obstacle). In
// the band their evidence counts only where an edge found inside leads.
TEST(SensorModels, ActiveStereoLeftBandAtTheNearBorderIsNoDrop)
{
  for (int f = 0; f < 3; ++f)
  {
    const NearBorderRun run = classifyNearBorder("", f);
    ASSERT_GT(run.floor_cells, 3000) << "frame " << f;
    EXPECT_EQ(run.drop_edge_cells, 0) << "frame " << f;
    EXPECT_EQ(run.obstacle_cells, 0) << "frame " << f;
  }
}

// A drop whose edge crosses the view 0.8 m ahead, just beyond its near border, into the band, and one along the left
// side 0.45 m out, at the near border's left end: found across the view, nothing reachable beyond the truth's edge
// ring (the cell before an edge on a cell border is truth hazard though it is all floor), at most so many cells a frame
// (measured: 61 and 10-11, all in the ring; the old code reached 45 of the first: 16 of those cells, floor at the
// band's end of the edge, it had taken into the margin of the band's false edges).
TEST(SensorModels, ActiveStereoDropAtTheNearBorderIsFound)
{
  const char* const drops[] = {
    "{type: drop, at_m: [0.8, 0.0], width_m: 10.0, length_m: 5.0, depth_m: 0.3}",
    "{type: drop, at_m: [0.0, 0.45], yaw_deg: 90, width_m: 10.0, length_m: 3.0, depth_m: 0.3}",
  };
  const int max_reached[] = { 61, 12 };
  for (int d = 0; d < 2; ++d)
    for (int f = 0; f < 3; ++f)
    {
      const char* const drop = drops[d];
      const NearBorderRun run = classifyNearBorder(drop, f);
      EXPECT_LE(run.safety.reached, max_reached[d]) << drop << ", frame " << f;
      EXPECT_GT(run.safety.swept_cells, 0) << drop << ", frame " << f;
      EXPECT_GT(run.drop_edge_cells, 20) << drop << ", frame " << f;
      EXPECT_LE(run.safety.deepest, 1) << drop << ", frame " << f;
    }
}

TEST(SensorModels, ActiveStereoLevelFloorAtEveryMount)
{
  for (const Mount& m : test::sweepCases(
           "ActiveStereoLevelFloorAtEveryMount",
           std::vector<Mount> { Mount { "d415_1280x720", "active_stereo", kSensorRealSenseD4xx, 0.5, 6.0 },
                                Mount { "d435_848x480", "active_stereo", kSensorRealSenseD4xx, 0.8, 15.0 },
                                Mount { "d435_848x480", "active_stereo", kSensorRealSenseD4xx, 1.0, 30.0 },
                                Mount { "d435_848x480", "active_stereo", kSensorRealSenseD4xx, 1.0, 50.0 } }))
    expectFewFalseCells(m);
}

TEST(SensorModels, TimeOfFlightLevelFloorAtEveryMount)
{
  for (const Mount& m : test::sweepCases(
           "TimeOfFlightLevelFloorAtEveryMount",
           std::vector<Mount> { Mount { "kinect_v2_512x424", "time_of_flight", kSensorTimeOfFlight, 0.5, 6.0 },
                                Mount { "kinect_v2_512x424", "time_of_flight", kSensorTimeOfFlight, 0.8, 15.0 },
                                Mount { "kinect_v2_512x424", "time_of_flight", kSensorTimeOfFlight, 1.0, 30.0 },
                                Mount { "kinect_v2_512x424", "time_of_flight", kSensorTimeOfFlight, 1.0, 50.0 } }))
    expectFewFalseCells(m);
}

// sensor_profile auto with the noise model the package's calibration measures on each camera's floor, as a robot with
// the calibration nodelet or floor_tool with a calibration file gets it (b and q at least the Kinect v1's), and the
// D4xx preset's texture holes (texture_hole_max 0.6 m) for the D4xx: the same targets. Measured: none in any frame
// (the D435 at 15 and 30 deg too, since the simulator's D4xx shares its noise over patches of 3 px, as a real one does:
// with independent pixels the calibration measured 1 px, and 0.155 / 0.065 % of their floor cells read bump).
TEST(SensorModels, MountsWithTheNoiseTheCalibrationMeasures)
{
  for (const Mount& m :
       test::sweepCases("MountsWithTheNoiseTheCalibrationMeasures",
                        std::vector<Mount> { Mount { "d415_1280x720", "active_stereo", kSensorAuto, 0.5, 6.0 },
                                             Mount { "d435_848x480", "active_stereo", kSensorAuto, 0.8, 15.0 },
                                             Mount { "d435_848x480", "active_stereo", kSensorAuto, 1.0, 30.0 },
                                             Mount { "d435_848x480", "active_stereo", kSensorAuto, 1.0, 50.0 },
                                             Mount { "kinect_v2_512x424", "time_of_flight", kSensorAuto, 0.5, 6.0 },
                                             Mount { "kinect_v2_512x424", "time_of_flight", kSensorAuto, 0.8, 15.0 },
                                             Mount { "kinect_v2_512x424", "time_of_flight", kSensorAuto, 1.0, 30.0 },
                                             Mount { "kinect_v2_512x424", "time_of_flight", kSensorAuto, 1.0, 50.0 } }))
    expectFewFalseCells(m);
}

}  // namespace
}  // namespace floor_features
