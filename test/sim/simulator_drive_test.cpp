// Tests of the simulator's drives: trajectories, moving objects, odometry errors, the drive scenes and
// the SEQUENCE.csv writer.
#include "floor_features/calibration/calibration.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/sim/simulator.h"
#include "support/sweep.h"
#include "support/tool_path.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
const std::string kDrives = std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/drives/";

/// A scratch directory of this process (tests of other checkouts may run beside it).
std::string scratchDir(const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

Scene loadOrDie(const std::string& yaml)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneString(yaml, scene, &error)) << error;
  return scene;
}

std::string refusal(const std::string& yaml)
{
  Scene scene;
  std::string error;
  EXPECT_FALSE(loadSceneString(yaml, scene, &error)) << yaml;
  return error;
}

void expectPose(const PlanarPose& pose, double x_m, double y_m, double yaw_rad, const std::string& what)
{
  EXPECT_NEAR(pose.x_m, x_m, 1e-12) << what;
  EXPECT_NEAR(pose.y_m, y_m, 1e-12) << what;
  EXPECT_NEAR(pose.yaw_rad, yaw_rad, 1e-12) << what;
}

/// Height of the surface below the world point (x, y) in the scene, NaN where there is none.
double surfaceZ(const Scene& scene, double x_m, double y_m)
{
  const RayHit hit = castRay(scene, Eigen::Vector3d(x_m, y_m, 10.0), -Eigen::Vector3d::UnitZ());
  return hit.hit ? 10.0 - hit.t : std::nan("");
}

// Starts at (1, 2) facing +y; stop 1 s, 1 m forward at 0.5 m/s, 90 deg left at 45 deg/s, 0.5 m backwards.
const char* kSquareDrive = R"(
name: square_drive
robot: {x_m: 1.0, y_m: 2.0, yaw_deg: 90}
trajectory:
  - {stop: {seconds: 1.0}}
  - {drive: {speed_mps: 0.5, distance_m: 1.0}}
  - {turn: {rate_deg_s: 45, angle_deg: 90}}
  - {drive: {speed_mps: -0.25, seconds: 2.0}}
)";

TEST(SimulatorDrive, TrajectoryPosesStraightStopTurnAreExact)
{
  const Scene scene = loadOrDie(kSquareDrive);
  ASSERT_EQ(scene.trajectory.size(), 4u);
  EXPECT_NEAR(trajectoryDuration(scene), 7.0, 1e-12);
  EXPECT_TRUE(scene.moves());
  expectPose(trueOdometry(scene, -1.0), 0, 0, 0, "before the start");
  expectPose(trueOdometry(scene, 0.5), 0, 0, 0, "standing");
  expectPose(trueOdometry(scene, 2.0), 0.5, 0, 0, "half way along the first drive");
  expectPose(trueOdometry(scene, 3.0), 1.0, 0, 0, "end of the drive");
  expectPose(trueOdometry(scene, 4.0), 1.0, 0, 45 * kDeg, "half the turn");
  expectPose(trueOdometry(scene, 5.0), 1.0, 0, 90 * kDeg, "end of the turn");
  expectPose(trueOdometry(scene, 7.0), 1.0, -0.5, 90 * kDeg, "backwards along +y of odom");
  expectPose(trueOdometry(scene, 100.0), 1.0, -0.5, 90 * kDeg, "after the end");
  // In the world the start faces +y: odom's x is the world's y.
  expectPose(trajectoryPose(scene, 0.0), 1.0, 2.0, 90 * kDeg, "world start");
  expectPose(trajectoryPose(scene, 3.0), 1.0, 3.0, 90 * kDeg, "world after the drive");
  expectPose(trajectoryPose(scene, 7.0), 1.5, 3.0, 180 * kDeg, "world at the end");
  // Exact odometry by default.
  EXPECT_TRUE(scene.odometry.exact());
  for (double t : { 0.0, 2.0, 4.5, 7.0 })
  {
    const PlanarPose r = reportedOdometry(scene, t);
    expectPose(r, trueOdometry(scene, t).x_m, trueOdometry(scene, t).y_m, trueOdometry(scene, t).yaw_rad, "reported");
  }

  // sceneAt puts base_footprint there, on the floor, and the camera with it.
  Scene at;
  std::string error;
  ASSERT_TRUE(sceneAt(scene, 7.0, at, &error)) << error;
  EXPECT_TRUE(at.trajectory.empty());
  EXPECT_TRUE(at.world_from_base.translation().isApprox(Eigen::Vector3d(1.5, 3.0, 0.0), 1e-9));
  EXPECT_TRUE(at.world_from_base.linear().col(0).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-9));
  EXPECT_TRUE(at.world_from_camera.isApprox(at.world_from_base * at.base_from_camera, 1e-12));
  // odom = the world at the start pose: odom pose composed with worldFromOdom is the world pose.
  const PlanarPose odom = trueOdometry(scene, 7.0);
  const Eigen::Vector3d in_world = worldFromOdom(scene) * Eigen::Vector3d(odom.x_m, odom.y_m, 0.0);
  EXPECT_TRUE(in_world.isApprox(Eigen::Vector3d(1.5, 3.0, 0.0), 1e-9));
}

TEST(SimulatorDrive, TurnWithSecondsAndRightTurns)
{
  const Scene scene = loadOrDie(R"(
name: turns
trajectory:
  - {turn: {rate_deg_s: 30, angle_deg: -60}}
  - {turn: {rate_deg_s: -10, seconds: 3}}
)");
  EXPECT_NEAR(trajectoryDuration(scene), 5.0, 1e-12);
  expectPose(trueOdometry(scene, 2.0), 0, 0, -60 * kDeg, "right turn by angle");
  expectPose(trueOdometry(scene, 5.0), 0, 0, -90 * kDeg, "right turn by seconds");
}

TEST(SimulatorDrive, BadTrajectoriesAreRefused)
{
  EXPECT_NE(refusal("name: x\ntrajectory: [{drive: {speed_mps: 0.5, distance_m: 1, seconds: 2}}]").find("exactly one"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\ntrajectory: [{drive: {speed_mps: 0, seconds: 2}}]").find("speed_mps"), std::string::npos);
  EXPECT_NE(refusal("name: x\ntrajectory: [{turn: {rate_deg_s: -30, angle_deg: 90}}]").find("rate_deg_s"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\ntrajectory: [{jump: {seconds: 1}}]").find("unknown step"), std::string::npos);
  EXPECT_NE(refusal("name: x\ntrajectory: [{stop: {seconds: 1, speed_mps: 2}}]").find("unknown key"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\ntrajectory: [{stop: {seconds: 1}, drive: {speed_mps: 1, seconds: 1}}]").find("one of"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\ntrajectory: {stop: {seconds: 1}}").find("list"), std::string::npos);
  EXPECT_NE(refusal("name: x\ntrajectory: [{drive: {speed_mps: 0.001, distance_m: 1}}]").find("600 s"),
            std::string::npos);
  // Driving over the edge of a drop: the robot would have no floor.
  const std::string off_the_edge = refusal(R"(
name: x
objects: [{type: drop, at_m: [1.0, 0.0], depth_m: 0.4}]
trajectory: [{drive: {speed_mps: 0.5, distance_m: 1.5}}]
)");
  EXPECT_NE(off_the_edge.find("trajectory: at t = 2"), std::string::npos) << off_the_edge;
  EXPECT_NE(off_the_edge.find("more than a bump"), std::string::npos) << off_the_edge;
  // Onto a 30 mm board too; over a 20 mm cable is fine (a bump), and so is a ramp.
  refusal(
      "name: x\nobjects: [{type: box, at_m: [1, 0], size_m: [0.5, 2, 0.03]}]\n"
      "trajectory: [{drive: {speed_mps: 0.5, distance_m: 1.5}}]");
  loadOrDie(
      "name: x\nobjects: [{type: cable, from_m: [1, -1], to_m: [1, 1], radius_m: 0.01}]\n"
      "trajectory: [{drive: {speed_mps: 0.5, distance_m: 1.5}}]");
  loadOrDie(
      "name: x\nobjects: [{type: ramp, at_m: [0.5, 0], slope_deg: 6, length_m: 2}]\n"
      "trajectory: [{drive: {speed_mps: 0.5, distance_m: 2.0}}]");
  EXPECT_NE(refusal("name: x\nobjects: [{type: box, at_m: [1, 0], size_m: [1, 1, 1], start_s: 1}]").find("velocity"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\nobjects: [{type: box, at_m: [1, 0], size_m: [1, 1, 1], velocity_mps: [1, 0], start_s: 2, "
                    "stop_s: 1}]")
                .find("start_s < stop_s"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\nodometry: {drift_per_m: 0.9}").find("odometry"), std::string::npos);
  EXPECT_NE(refusal("name: x\nodometry: {drift: 0.1}").find("unknown key"), std::string::npos);
}

TEST(SimulatorDrive, MovingObjectsMoveBetweenStartAndStop)
{
  // A 0.5 m high box walks from y = 1 to y = -1 at 1 m/s between t = 0.5 and 2.5 s; a cable lies still.
  const Scene scene = loadOrDie(R"(
name: walker
objects:
  - {type: box, name: walker, at_m: [2.0, 1.0], size_m: [0.4, 0.4, 0.5], velocity_mps: [0.0, -1.0], start_s: 0.5,
     stop_s: 2.5}
  - {type: cable, name: still, from_m: [1.0, -1.0], to_m: [1.0, 1.0], radius_m: 0.01}
)");
  ASSERT_EQ(scene.motions.size(), 1u);
  EXPECT_EQ(scene.motions[0].object, 0);
  EXPECT_TRUE(scene.motions[0].displacementM(0.2).isZero());
  EXPECT_TRUE(scene.motions[0].displacementM(1.5).isApprox(Eigen::Vector2d(0, -1)));
  EXPECT_TRUE(scene.motions[0].displacementM(9.0).isApprox(Eigen::Vector2d(0, -2)));
  const std::array<std::pair<double, double>, 4> time_and_y {
    { { 0.0, 1.0 }, { 0.5, 1.0 }, { 1.5, 0.0 }, { 3.0, -1.0 } }
  };
  for (const auto& [t, y] : time_and_y)
  {
    Scene at;
    std::string error;
    ASSERT_TRUE(sceneAt(scene, t, at, &error)) << error;
    EXPECT_NEAR(surfaceZ(at, 2.0, y), 0.5, 1e-9) << "the box's top at t = " << t;
    EXPECT_NEAR(surfaceZ(at, 2.0, y + 0.3), 0.0, 1e-9) << "floor beside it at t = " << t;
    EXPECT_NEAR(surfaceZ(at, 2.0, y - 0.3), 0.0, 1e-9) << "floor beside it at t = " << t;
    EXPECT_NEAR(surfaceZ(at, 1.0, 0.0), 0.02, 1e-9) << "the cable stays at t = " << t;
    // The bounding sphere moves with it: rays are rejected by it first.
    EXPECT_NEAR(at.solids[0].bound_centre.y(), y, 1e-9);
  }
  EXPECT_NEAR(surfaceZ(scene, 2.0, 1.0), 0.5, 1e-9) << "the loaded scene is the scene at t = 0";
}

TEST(SimulatorDrive, MovingObjectNeverLiftsTheRobot)
{
  // A 0.3 m block slides under the robot's origin (it cannot really, but the robot must stay on the floor).
  const Scene scene = loadOrDie(R"(
name: slider
objects:
  - {type: box, at_m: [1.0, 0.0], size_m: [0.4, 0.4, 0.3], velocity_mps: [-1.0, 0.0], start_s: 0, stop_s: 1}
)");
  Scene at;
  ASSERT_TRUE(sceneAt(scene, 1.0, at));
  EXPECT_NEAR(surfaceZ(at, 0.0, 0.0), 0.3, 1e-9);
  EXPECT_NEAR(at.world_from_base.translation().z(), 0.0, 1e-12);
}

TEST(SimulatorDrive, OdometryDriftAndNoise)
{
  const std::string drive = R"(
name: drift
trajectory:
  - {drive: {speed_mps: 0.5, distance_m: 1.0}}
  - {turn: {rate_deg_s: 45, angle_deg: 90}}
)";
  // Scale errors: 10 % more distance, 10 % more turn.
  Scene scaled = loadOrDie(drive + "odometry: {drift_per_m: 0.1, yaw_drift_per_rad: 0.1}\n");
  EXPECT_FALSE(scaled.odometry.exact());
  expectPose(reportedOdometry(scaled, 2.0), 1.1, 0.0, 0.0, "10 % long");
  expectPose(reportedOdometry(scaled, 4.0), 1.1, 0.0, 99 * kDeg, "10 % over-turned");
  expectPose(trueOdometry(scaled, 4.0), 1.0, 0.0, 90 * kDeg, "the truth is unchanged");

  // Heading drift per metre: a straight metre becomes an arc of 1 m with 0.2 rad of turn (radius 5 m).
  Scene curving = loadOrDie(drive + "odometry: {yaw_drift_deg_per_m: 11.459155902616464}\n");
  const double c = 0.2;
  const PlanarPose arc = reportedOdometry(curving, 2.0);
  EXPECT_NEAR(arc.x_m, std::sin(c) / c, 1e-9);
  EXPECT_NEAR(arc.y_m, (1.0 - std::cos(c)) / c, 1e-9);
  EXPECT_NEAR(arc.yaw_rad, c, 1e-9);
  EXPECT_NEAR(reportedOdometry(curving, 4.0).yaw_rad, c + 90 * kDeg, 1e-9) << "turning in place adds no drift";

  // White noise: a pure function of the time, zero mean, the given spread, not integrated.
  Scene noisy = loadOrDie(drive + "odometry: {noise_m: 0.01, yaw_noise_deg: 1.0, seed: 7}\n");
  EXPECT_EQ(reportedOdometry(noisy, 1.25).x_m, reportedOdometry(noisy, 1.25).x_m);
  double sum = 0.0, sum_sq = 0.0, yaw_sq = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i)
  {
    const double t = 3.0 + i * 1e-3;  // turning in place at x = 1: the noise is all there is off x = 1
    const PlanarPose p = reportedOdometry(noisy, t);
    const double e = p.x_m - 1.0;
    sum += e;
    sum_sq += e * e;
    yaw_sq += std::pow(p.yaw_rad - trueOdometry(noisy, t).yaw_rad, 2);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.01, 0.001);
  EXPECT_NEAR(std::sqrt(yaw_sq / n), 1.0 * kDeg, 0.1 * kDeg);
  Scene reseeded = loadOrDie(drive + "odometry: {noise_m: 0.01, seed: 8}\n");
  EXPECT_NE(reportedOdometry(noisy, 1.25).x_m, reportedOdometry(reseeded, 1.25).x_m);
}

Scene loadDrive(const std::string& name)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneFile(kDrives + name + ".yaml", scene, &error)) << error;
  return scene;
}

TEST(SimulatorDrive, DriveScenesLoadWithTheirDurationsAndKeyPositions)
{
  // Stairs down: 0.5 s standing, 1.65 m at 0.5 m/s, 1 s standing; the edge ends 0.35 m ahead.
  const Scene stairs = loadDrive("stairs_down_approach");
  EXPECT_NEAR(trajectoryDuration(stairs), 4.8, 1e-9);
  const PlanarPose end = trajectoryPose(stairs, 4.8);
  EXPECT_NEAR(end.x_m, 1.65, 1e-9);
  EXPECT_NEAR(surfaceZ(stairs, end.x_m + 0.34, 0.0), 0.0, 1e-9) << "floor up to the edge";
  EXPECT_LT(surfaceZ(stairs, end.x_m + 0.36, 0.0), -0.1) << "the first step down beyond it";
  EXPECT_NEAR(trueOdometry(stairs, 1.0).x_m, 0.25, 1e-9) << "driving at 0.5 m/s";

  // Person crossing: walks at 1 m/s across the path, 1.5-2 m ahead, and stops beside it.
  const Scene person = loadDrive("person_crossing");
  EXPECT_NEAR(trajectoryDuration(person), 4.5, 1e-9);
  ASSERT_EQ(person.motions.size(), 1u);
  EXPECT_NEAR(person.motions[0].velocity_mps.norm(), 1.0, 1e-12);
  Scene at;
  // It is on the path (y = 0) at t = 2.5 s, while the robot is at x = 0.4 m: 1.6 m ahead.
  ASSERT_TRUE(sceneAt(person, 2.5, at));
  EXPECT_NEAR(surfaceZ(at, 2.0, 0.0), 1.7, 1e-9);
  EXPECT_NEAR(2.0 - trajectoryPose(person, 2.5).x_m, 1.6, 1e-9);
  ASSERT_TRUE(sceneAt(person, 4.5, at));
  EXPECT_NEAR(surfaceZ(at, 2.0, 0.0), 0.0, 1e-9) << "the path is free at the end";
  EXPECT_NEAR(surfaceZ(at, 2.0, -0.9), 1.7, 1e-9) << "it stands beside the path";
  EXPECT_NEAR(2.0 - trajectoryPose(person, 4.5).x_m, 1.5, 1e-9);

  const Scene level = loadDrive("level_floor_drive");
  EXPECT_NEAR(trajectoryDuration(level), 3.0, 1e-9);
  EXPECT_NEAR(trueOdometry(level, 3.0).x_m, 1.5, 1e-9);

  const Scene turn = loadDrive("turn_in_place");
  EXPECT_NEAR(trajectoryDuration(turn), 4.0, 1e-9);
  expectPose(trueOdometry(turn, 4.0), 0, 0, 90 * kDeg, "turned left in place");
}

TEST(SimulatorDrive, DriveScenesShowTheirClassesAtTheStartAndTheEnd)
{
  for (const char* name :
       test::sweepCases("drive scenes' classes", std::vector<const char*> { "stairs_down_approach", "person_crossing",
                                                                            "level_floor_drive", "turn_in_place" }))
  {
    const Scene scene = loadDrive(name);
    EXPECT_FALSE(scene.description.empty()) << name;
    // The person walks into view later: the start shows what may not be there, the end what must.
    for (double t : { 0.0, trajectoryDuration(scene) })
    {
      const bool end = t > 0.0;
      Scene at;
      ASSERT_TRUE(sceneAt(scene, t, at)) << name;
      SimulatedFrame frame;
      renderFrame(at, frame);
      const GroundTruthGrid truth = groundTruthGrid(at, GridGeometry(), frame);
      std::array<int, kNumFloorClasses> counts {};
      for (int c = 0; c < truth.visible_classes.cols(); ++c)
        for (int r = 0; r < truth.visible_classes.rows(); ++r)
          ++counts[truth.visible_classes(r, c)];
      const bool must_show = end || std::string(name) != "person_crossing";
      for (FloorClass expected : scene.expected_classes)
        EXPECT_TRUE(!must_show || counts[static_cast<int>(expected)] > 0)
            << name << " at " << t << " s: no " << floorClassName(expected);
      for (FloorClass forbidden : scene.forbidden_classes)
        EXPECT_EQ(counts[static_cast<int>(forbidden)], 0) << name << " at " << t << " s: " << floorClassName(forbidden);
    }
  }
}

TEST(SimulatorDrive, RenderingADriveIsDeterministicPerFrameIndex)
{
  const Scene scene = loadDrive("person_crossing");
  Scene at;
  ASSERT_TRUE(sceneAt(scene, 2.0, at));
  SimulatedFrame a, b, c;
  renderFrame(at, a, 60);
  renderFrame(at, b, 60);
  renderFrame(at, c, 61);
  EXPECT_EQ(a.depth.data, b.depth.data);
  EXPECT_NE(a.depth.data, c.depth.data) << "the noise changes from frame to frame";
}

std::vector<std::vector<std::string>> readCsv(const std::string& path)
{
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    std::string cell;
    while (std::getline(cells_in, cell, ','))
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(SimulatorDrive, WriterProducesASequenceWhoseRowsMatchThePoses)
{
  // A small camera, a short drive and a turn, drifting odometry: 0.4 s at 10 Hz = 5 frames.
  Scene scene = loadOrDie(R"(
name: tiny_drive
camera: {model: qvga_320x240}
objects: [{type: box, at_m: [1.6, 0.0], size_m: [0.3, 0.3, 0.3], velocity_mps: [0.0, 0.5]}]
trajectory:
  - {drive: {speed_mps: 0.5, seconds: 0.2}}
  - {turn: {rate_deg_s: 90, seconds: 0.2}}
odometry: {drift_per_m: 0.05, yaw_drift_per_rad: 0.02}
)");
  const std::string dir = scratchDir("floor_features_drive_test");
  DriveRecordingOptions options;
  options.rate_hz = 10.0;
  EXPECT_EQ(options.frameCount(scene), 5);
  int frames = 0;
  std::string error;
  ASSERT_TRUE(writeDriveSequence(scene, options, dir, &error, &frames)) << error;
  EXPECT_EQ(frames, 5);

  const auto rows = readCsv(dir + "/SEQUENCE.csv");
  const auto truth_rows = readCsv(dir + "/TRUTH.csv");
  ASSERT_EQ(rows.size(), 6u);
  ASSERT_EQ(truth_rows.size(), 6u);
  EXPECT_EQ(rows[0], (std::vector<std::string> { "file", "stamp", "x", "y", "yaw" }));
  for (int i = 0; i < frames; ++i)
  {
    const std::vector<std::string>& row = rows[i + 1];
    ASSERT_EQ(row.size(), 5u);
    const double t = i / 10.0;
    EXPECT_NEAR(std::stod(row[1]), t, 1e-9);
    const PlanarPose reported = reportedOdometry(scene, t);
    EXPECT_NEAR(std::stod(row[2]), reported.x_m, 1e-8) << i;
    EXPECT_NEAR(std::stod(row[3]), reported.y_m, 1e-8) << i;
    EXPECT_NEAR(std::stod(row[4]), reported.yaw_rad, 1e-8) << i;
    const PlanarPose truth = trueOdometry(scene, t);
    EXPECT_NEAR(std::stod(truth_rows[i + 1][2]), truth.x_m, 1e-8) << i;
    EXPECT_NEAR(std::stod(truth_rows[i + 1][4]), truth.yaw_rad, 1e-8) << i;
    // The PNG is the frame rendered at that time with that frame index.
    DepthImage16 depth;
    ASSERT_TRUE(readDepthImage(dir + "/" + row[0], depth, &error)) << error;
    Scene at;
    ASSERT_TRUE(sceneAt(scene, t, at));
    SimulatedFrame frame;
    renderFrame(at, frame, static_cast<std::uint64_t>(i));
    EXPECT_EQ(depth.width, 320);
    EXPECT_EQ(depth.data, frame.depth.data) << row[0];
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + row[0].substr(0, 11) + "truth.yaml")) << row[0];
  }
  // The drift shows: 0.1 m driven is reported as 0.105 m, 90 deg/s x 0.2 s as 18.36 deg.
  EXPECT_NEAR(std::stod(rows[5][2]), 0.105, 1e-8);
  EXPECT_NEAR(std::stod(rows[5][4]), 18.36 * kDeg, 1e-8);
  EXPECT_NEAR(std::stod(truth_rows[5][2]), 0.1, 1e-8);

  CalibrationResult calibration;
  ASSERT_TRUE(loadCalibrationFile(dir + "/calibration.json", calibration, &error)) << error;
  EXPECT_TRUE(calibration.ok);
  EXPECT_TRUE(calibration.plane.normal.isApprox(scene.floorPlane().normal, 1e-12));
  EXPECT_NEAR(calibration.plane.d, 1.0, 1e-12);
  std::ifstream intrinsics(dir + "/intrinsics.txt");
  std::string line;
  std::getline(intrinsics, line);
  EXPECT_EQ(line, "262.5,262.5,159.5,119.5");
  EXPECT_TRUE(std::filesystem::exists(dir + "/truth_odom.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/truth_odom.png"));
  std::filesystem::remove_all(dir);
}

TEST(SimulatorDrive, OdomTruthShowsTheMovedObjectAtTheLastFrame)
{
  // The box moves 1 m to the left over the recording; the odom truth has it where it ends, in odom.
  Scene scene = loadOrDie(R"(
name: odom_truth
camera: {model: qvga_320x240}
robot: {x_m: 5.0, y_m: -2.0, yaw_deg: 90}
objects: [{type: box, at_m: [5.0, 0.0], size_m: [0.4, 0.4, 0.5], velocity_mps: [-1.0, 0.0]}]
trajectory: [{stop: {seconds: 1.0}}]
)");
  const std::string dir = scratchDir("floor_features_drive_truth_test");
  DriveRecordingOptions options;
  options.rate_hz = 2.0;
  options.frame_truth = false;
  options.odom_truth_margin_m = 3.0;
  std::string error;
  ASSERT_TRUE(writeDriveSequence(scene, options, dir, &error)) << error;
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_0000_truth.yaml"));
  // Odom: x = the world's +y from (5, -2), y = the world's -x. The box ends at world (4, 0): odom (2, 1).
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> image;
  ASSERT_TRUE(readPng8(dir + "/truth_odom.png", width, height, channels, image, &error)) << error;
  ASSERT_EQ(channels, 1);
  EXPECT_EQ(width, 300);  // x and y: -3..3 m at 2 cm
  EXPECT_EQ(height, 300);
  const auto at = [&](double x_m, double y_m)
  {
    // map_server image: column along +x from the origin, row 0 at the +y edge.
    const int u = static_cast<int>((x_m + 3.0) / 0.02);
    const int v = static_cast<int>((3.0 - y_m) / 0.02);
    return image[static_cast<std::size_t>(v) * width + u];
  };
  EXPECT_EQ(at(2.0, 1.0), static_cast<std::uint8_t>(FloorClass::kObstacle));
  EXPECT_EQ(at(2.0, 0.0), static_cast<std::uint8_t>(FloorClass::kFloor)) << "where it stood at the start";
  EXPECT_EQ(at(0.0, 0.0), static_cast<std::uint8_t>(FloorClass::kFloor));
  std::filesystem::remove_all(dir);
}

TEST(SimulatorDrive, FloorSimDriveWritesASequence)
{
  const std::string dir = scratchDir("floor_features_floor_sim_drive");
  const std::string tool = test::toolPath("FLOOR_SIM_PATH", FLOOR_SIM_PATH);
  const std::string log = dir + ".log";
  // level_floor_drive: 3 s at 2 Hz = 7 frames, t = 0 .. 3 s, 1.5 m.
  ASSERT_EQ(std::system((tool + " drive " + kDrives + "level_floor_drive.yaml --out " + dir +
                         " --rate 2 --no-truth --ideal > " + log + " 2>&1")
                            .c_str()),
            0);
  const auto rows = readCsv(dir + "/SEQUENCE.csv");
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows[7][0], "frame_0006_depth.png");
  EXPECT_NEAR(std::stod(rows[7][1]), 3.0, 1e-9);
  EXPECT_NEAR(std::stod(rows[7][2]), 1.5, 1e-9);
  EXPECT_TRUE(std::filesystem::exists(dir + "/frame_0006_depth.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_0006_truth.yaml"));
  // --seconds sets the length; a still scene needs it.
  ASSERT_EQ(std::system((tool + " drive " + kDrives + "level_floor_drive.yaml --out " + dir +
                         " --rate 2 --seconds 1 --no-truth > " + log + " 2>&1")
                            .c_str()),
            0);
  EXPECT_EQ(readCsv(dir + "/SEQUENCE.csv").size(), 4u);
  EXPECT_NE(std::system((tool + " drive " + FLOOR_FEATURES_SOURCE_DIR + "/src/sim/scenes/level_floor.yaml --out " +
                         dir + " > " + log + " 2>&1")
                            .c_str()),
            0);
  std::ifstream why(log);
  std::stringstream text;
  text << why.rdbuf();
  EXPECT_NE(text.str().find("no trajectory"), std::string::npos) << text.str();
  std::filesystem::remove_all(dir);
  std::filesystem::remove(log);
}

}  // namespace
}  // namespace floor_features
