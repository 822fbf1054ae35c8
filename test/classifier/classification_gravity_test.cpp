// Classification against gravity: robotTilt's conventions, then the robot standing on a ramp (thesis
// figs. 61, 62) and on cross slopes, calibrated on level floor first as a robot would be, classified with the IMU
// (slopes against gravity, the grid in base_footprint) and without it. Prints the class tables and the slope errors the
// report quotes: build/catkin/devel/lib/floor_features/classification_gravity_test
// --gtest_filter='OnRamp*:CrossSlope*'.
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/robot_tilt.h"
#include "floor_features/sim/simulator.h"
#include "support/classifier_evaluation.h"
#include "support/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr int kFrames = 3;
const std::string kScenes = std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/";

// ---- robotTilt ------------------------------------------------------------------------------------------------

/// "Up" in the optical frame of a camera mounted by base_from_camera on a robot tilted by level_from_base.
Eigen::Vector3d upOptical(const Eigen::Isometry3d& base_from_camera, const Eigen::Matrix3d& level_from_base)
{
  return base_from_camera.linear().transpose() * level_from_base.transpose() * Eigen::Vector3d::UnitZ();
}

Eigen::Isometry3d mount(double pitch_deg, double roll_deg, double yaw_deg = 0.0)
{
  MountOffsets offsets;
  offsets.camera_yaw_rad = yaw_deg * kDeg;
  return baseFromCamera(planeFromPose(1.0, pitch_deg * kDeg, roll_deg * kDeg), offsets);
}

TEST(RobotTiltTest, NoseUpAndLeftSideUpArePositive)
{
  const Eigen::Isometry3d base_from_camera = mount(40.0, 0.0);
  // Nose up by 6 deg: base x points above the horizontal, so "up" leans toward +x in base.
  const Eigen::Vector3d nose_up_base(std::sin(6.0 * kDeg), 0.0, std::cos(6.0 * kDeg));
  RobotTilt tilt = robotTilt(base_from_camera, base_from_camera.linear().transpose() * nose_up_base * 9.8);
  EXPECT_NEAR(tilt.pitch_rad / kDeg, 6.0, 1e-9);
  EXPECT_NEAR(tilt.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(tilt.angle_rad / kDeg, 6.0, 1e-9);
  // The robot's nose, level_from_base * x, then points up.
  EXPECT_GT((tilt.level_from_base.linear() * Eigen::Vector3d::UnitX()).z(), 0.1);
  // Left side up by 4 deg: "up" leans toward +y.
  const Eigen::Vector3d left_up_base(0.0, std::sin(4.0 * kDeg), std::cos(4.0 * kDeg));
  tilt = robotTilt(base_from_camera, base_from_camera.linear().transpose() * left_up_base);
  EXPECT_NEAR(tilt.roll_rad / kDeg, 4.0, 1e-9);
  EXPECT_NEAR(tilt.pitch_rad, 0.0, 1e-12);
  EXPECT_GT((tilt.level_from_base.linear() * Eigen::Vector3d::UnitY()).z(), 0.05);
}

TEST(RobotTiltTest, AKnownTiltComesBackWithItsHeadingAndNoTranslation)
{
  for (const Eigen::Isometry3d& base_from_camera : { mount(40.0, 0.0), mount(25.0, -3.0, 30.0), mount(0.0, 2.0) })
    for (const double pitch_deg : { -8.0, 0.0, 3.0, 6.0 })
      for (const double roll_deg : { -7.0, 0.0, 4.0 })
      {
        const Eigen::Matrix3d level_from_base = (Eigen::AngleAxisd(-pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                                                 Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()))
                                                    .toRotationMatrix();
        const RobotTilt tilt = robotTilt(base_from_camera, 3.0 * upOptical(base_from_camera, level_from_base));
        EXPECT_NEAR(tilt.pitch_rad / kDeg, pitch_deg, 1e-9);
        EXPECT_NEAR(tilt.roll_rad / kDeg, roll_deg, 1e-9);
        EXPECT_NEAR(std::cos(tilt.angle_rad), std::cos(pitch_deg * kDeg) * std::cos(roll_deg * kDeg), 1e-12);
        EXPECT_TRUE(tilt.level_from_base.linear().isApprox(level_from_base, 1e-12));
        EXPECT_TRUE(tilt.level_from_base.translation().isZero(0.0));
        // "Up" now is the level frame's z, and the heading is kept: base x stays in the level frame's x-z plane.
        const Eigen::Vector3d up_level =
            tilt.level_from_base.linear() * base_from_camera.linear() * upOptical(base_from_camera, level_from_base);
        EXPECT_LT((up_level - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
        const Eigen::Vector3d nose_level = tilt.level_from_base.linear() * Eigen::Vector3d::UnitX();
        EXPECT_NEAR(nose_level.y(), 0.0, 1e-12);
        EXPECT_GT(nose_level.x(), 0.0);
      }
}

TEST(RobotTiltTest, ZeroReferenceIsBaseZ)
{
  const Eigen::Isometry3d base_from_camera = mount(40.0, 1.0);
  const Eigen::Vector3d level_up = upOptical(base_from_camera, Eigen::Matrix3d::Identity());
  const RobotTilt level = robotTilt(base_from_camera, level_up);
  EXPECT_NEAR(level.angle_rad, 0.0, 1e-9);
  EXPECT_TRUE(level.level_from_base.isApprox(Eigen::Isometry3d::Identity(), 1e-9));
  // The reference base z itself (a calibration with gravity: its plane's normal) is the same as none.
  const Eigen::Vector3d tilted = upOptical(base_from_camera, Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).matrix());
  const RobotTilt none = robotTilt(base_from_camera, tilted);
  const RobotTilt plane_normal = robotTilt(base_from_camera, tilted, 2.0 * level_up);
  EXPECT_NEAR(none.pitch_rad, plane_normal.pitch_rad, 1e-12);
  EXPECT_NEAR(none.roll_rad, plane_normal.roll_rad, 1e-12);
  EXPECT_NEAR(none.pitch_rad, -0.1, 1e-12);  // a rotation about +y is nose down (REP 103)
}

TEST(RobotTiltTest, AReferenceOppositeToBaseZStillCancels)
{
  // An accelerometer mounted upside down read "down" on level floor: the reading the same later is level.
  const Eigen::Isometry3d base_from_camera = mount(40.0, 1.0);
  const Eigen::Vector3d level_up = upOptical(base_from_camera, Eigen::Matrix3d::Identity());
  const RobotTilt tilt = robotTilt(base_from_camera, -level_up, -level_up);
  EXPECT_NEAR(tilt.angle_rad, 0.0, 1e-9);
  EXPECT_TRUE(tilt.level_from_base.isApprox(Eigen::Isometry3d::Identity(), 1e-9));
}

TEST(RobotTiltTest, ABiasCancelsWhenTheReferenceCarriesIt)
{
  const Eigen::Isometry3d base_from_camera = mount(40.0, 0.0);
  // The accelerometer reads "up" turned by a fixed 0.7 deg (bias, mount), on level floor and on a 6 deg ramp.
  const Eigen::Matrix3d bias = Eigen::AngleAxisd(0.7 * kDeg, Eigen::Vector3d(1.0, 0.3, -0.5).normalized()).matrix();
  const Eigen::Matrix3d on_ramp = Eigen::AngleAxisd(-6.0 * kDeg, Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Vector3d reference = bias * upOptical(base_from_camera, Eigen::Matrix3d::Identity());
  const Eigen::Vector3d now = bias * upOptical(base_from_camera, on_ramp);
  const RobotTilt without = robotTilt(base_from_camera, now);
  const RobotTilt with = robotTilt(base_from_camera, now, reference);
  std::printf("[ figures  ] 0.7 deg bias: tilt error %.3f deg without the reference, %.4f deg with it\n",
              std::hypot(without.pitch_rad / kDeg - 6.0, without.roll_rad / kDeg),
              std::hypot(with.pitch_rad / kDeg - 6.0, with.roll_rad / kDeg));
  EXPECT_GT(std::hypot(without.pitch_rad / kDeg - 6.0, without.roll_rad / kDeg), 0.3);
  // To first order in the bias: its product with the tilt is left (0.7 deg x 6 deg ~ 0.01 deg).
  EXPECT_NEAR(with.pitch_rad / kDeg, 6.0, 0.02);
  EXPECT_NEAR(with.roll_rad / kDeg, 0.0, 0.02);
}

TEST(RobotTiltTest, BadReadingsGiveNoTilt)
{
  const Eigen::Isometry3d base_from_camera = mount(40.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const RobotTilt& tilt :
       { robotTilt(base_from_camera, Eigen::Vector3d::Zero()), robotTilt(base_from_camera, Eigen::Vector3d(nan, 1, 0)),
         robotTilt(base_from_camera, Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(nan, 0, 0)) })
  {
    EXPECT_TRUE(std::isnan(tilt.pitch_rad) && std::isnan(tilt.roll_rad) && std::isnan(tilt.angle_rad));
    EXPECT_TRUE(tilt.level_from_base.isApprox(Eigen::Isometry3d::Identity(), 0.0));
  }
}

// ---- The robot on ramps and cross slopes, with and without the IMU ------------------------------------------

Scene loadScene(const std::string& name)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneFile(kScenes + name, scene, &error)) << name << ": " << error;
  return scene;
}

/// The scene's robot, camera and IMU on plain level floor: where it was calibrated.
Scene levelTwin(const Scene& scene)
{
  Scene level = scene;
  level.solids.clear();
  level.cuts.clear();
  level.robot = RobotPose();
  std::string error;
  EXPECT_TRUE(level.finalize(&error)) << error;
  return level;
}

/// What a robot keeps from its calibration on level floor: the camera's pose, and the IMU's reading then (the
/// mean over the calibration's frames, as a robot at rest averages it).
struct LevelCalibration
{
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Vector3d up_optical_reference = Eigen::Vector3d::Zero();
};

/// The floor fit and the IMU's mean reading beside it (its error then cancels), or with_gravity a calibration that
/// takes pitch and roll from that reading (its error is then in the plane, and the plane's normal is the reference).
LevelCalibration calibrateOnLevelFloor(const Scene& scene, bool with_gravity)
{
  const Scene level = levelTwin(scene);
  FloorCalibrator calibrator;
  LevelCalibration out;
  SimulatedFrame frame;
  for (int f = 0; f < kFrames; ++f)
  {
    renderFrame(level, frame, 100 + f);  // other noise than the frames classified
    EXPECT_TRUE(calibrator.addFrame(frame.cloud));
    out.up_optical_reference += frame.imu_up_optical / kFrames;
  }
  if (with_gravity)
    calibrator.setGravity(out.up_optical_reference);
  const CalibrationResult result = calibrator.solve();
  EXPECT_TRUE(result.ok) << result.reason;
  EXPECT_EQ(result.gravity_used, with_gravity);
  out.base_from_camera = result.baseFromCamera();
  if (with_gravity)
    out.up_optical_reference = result.plane.normal;
  return out;
}

/// The slope of the scene's ramp against the world's level floor [rad] (its one sloped top face).
double trueRampSlopeRad(const Scene& scene)
{
  for (const Primitive& solid : scene.solids)
    for (const Eigen::Vector4d& plane : solid.planes)
      if (plane.z() > std::cos(20.0 * kDeg) && plane.z() < 1.0 - 1e-9)
        return std::acos(plane.z());
  ADD_FAILURE() << scene.name << " has no ramp";
  return 0.0;
}

/// Every truth cell within `half` cells (a square) of (r, c) is ramp: the floor-only mean there sees the ramp only.
bool onlyRampWithin(const ClassMatrix& truth, int r, int c, int half)
{
  for (int cc = std::max(0, c - half); cc <= std::min<int>(truth.cols() - 1, c + half); ++cc)
    for (int rr = std::max(0, r - half); rr <= std::min<int>(truth.rows() - 1, r + half); ++rr)
      if (truth(rr, cc) != static_cast<std::uint8_t>(FloorClass::kRamp))
        return false;
  return true;
}

struct GravityRun
{
  test::SceneScore score;                   ///< the frames summed
  int frames = 0;                           ///< frames classified: kFrames, one under the sanitizers (sweep.h)
  std::vector<float> ramp_slope_error_deg;  ///< per cell: truth and prediction ramp, within 3 m
  /// ... of those, the cells whose smoothing window holds ramp only (no edge or kink within half of it)
  std::vector<float> interior_slope_error_deg;
  /// Mean of (cos, sin) of the uphill direction (ramp_direction) of the predicted ramp cells within 3 m.
  Eigen::Vector2d mean_uphill = Eigen::Vector2d::Zero();
  double pitch_deg = 0.0, roll_deg = 0.0;                ///< the tilt of the last frame (with the IMU)
  int cross_slope_cells = 0;                             ///< hazard kCrossSlope, within 3 m
  int ramp_within_3m = 0;                                ///< truth ramp cells within 3 m ...
  int ramp_as_drivable = 0, ramp_as_cross_obstacle = 0;  ///< ... predicted floor or ramp / obstacle for the cross slope
};

/// Classifies kFrames frames (a sweep: one under the sanitizers) of `scene` at 2 cm after the level calibration,
/// against gravity (with_imu: robotTilt of the frame's IMU reading against the calibration's) or as without an IMU, and
/// scores them against the world's truth.
GravityRun classifyOnSlope(const Scene& scene, bool with_imu, bool calibrated_with_gravity = false)
{
  const LevelCalibration calibration = calibrateOnLevelFloor(scene, calibrated_with_gravity);
  ClassifierParams params;
  params.grid.resolution_m = 0.02;
  FloorClassifier classifier(params);
  const double truth_slope_rad = trueRampSlopeRad(scene);
  const int half_window =
      static_cast<int>(std::lround(0.5 * params.thesis.smoothing_window_m / params.grid.resolution_m));
  GravityRun run;
  run.score.scene = scene.name + (!with_imu                 ? " (no IMU)"
                                  : calibrated_with_gravity ? " (IMU, calibrated with it)"
                                                            : " (IMU)");
  SimulatedFrame frame;
  for (const std::size_t f : test::sweepIndices("classified frames", kFrames))
  {
    ++run.frames;
    renderFrame(scene, frame, static_cast<std::uint64_t>(f));
    RobotTilt tilt;
    if (with_imu)
    {
      tilt = robotTilt(calibration.base_from_camera, frame.imu_up_optical, calibration.up_optical_reference);
      run.pitch_deg = tilt.pitch_rad / kDeg;
      run.roll_deg = tilt.roll_rad / kDeg;
    }
    const ClassifiedGrid& grid = classifier.classify(frame.depth.view(), frame.intrinsics, calibration.base_from_camera,
                                                     with_imu ? &tilt : nullptr);
    EXPECT_EQ(grid.against_gravity, with_imu);
    // The truth of the world (slopes against gravity) in base_footprint, where the grid lies either way.
    const GroundTruthGrid truth = groundTruthGrid(scene, params.grid, frame);
    test::addScore(run.score, test::scoreGrid(grid, truth));
    const Eigen::MatrixXf& ramp_slope = grid.layers[layers::kRampSlope];
    const Eigen::MatrixXf& hazard = grid.layers[layers::kHazard];
    for (int c = 0; c < grid.classes.cols(); ++c)
      for (int r = 0; r < grid.classes.rows(); ++r)
      {
        if (!truth.visible(r, c) || params.grid.cellCenter(r, c).norm() > 3.0)
          continue;
        const auto predicted = static_cast<FloorClass>(grid.classes(r, c));
        const bool cross = hazard(r, c) == static_cast<float>(HazardCode::kCrossSlope);
        run.cross_slope_cells += cross ? 1 : 0;
        if (static_cast<FloorClass>(truth.classes(r, c)) != FloorClass::kRamp)
          continue;
        ++run.ramp_within_3m;
        run.ramp_as_drivable += predicted == FloorClass::kFloor || predicted == FloorClass::kRamp ? 1 : 0;
        run.ramp_as_cross_obstacle += predicted == FloorClass::kObstacle && cross ? 1 : 0;
        if (predicted != FloorClass::kRamp)
          continue;
        const float uphill = grid.layers[layers::kRampDirection](r, c);
        run.mean_uphill += Eigen::Vector2d(std::cos(uphill), std::sin(uphill));
        const auto error_deg = static_cast<float>((ramp_slope(r, c) - truth_slope_rad) / kDeg);
        run.ramp_slope_error_deg.push_back(error_deg);
        if (onlyRampWithin(truth.classes, r, c, half_window))
          run.interior_slope_error_deg.push_back(error_deg);
      }
  }
  if (!run.ramp_slope_error_deg.empty())
    run.mean_uphill /= static_cast<double>(run.ramp_slope_error_deg.size());
  return run;
}

double median(std::vector<float> values)
{
  if (values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double meanAbs(const std::vector<float>& values)
{
  double sum = 0.0;
  for (float v : values)
    sum += std::fabs(v);
  return values.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / values.size();
}

void printRuns(const char* title, const std::vector<GravityRun>& runs)
{
  std::printf(
      "\n%s\n| scene | tilt pitch/roll [deg] | floor R<=3m | ramp R<=3m | bump R<=3m | obstacle R<=3m | "
      "unknown R<=3m | ramp slope error median / mean abs [deg] | ... where the mean sees ramp only (cells) |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      title);
  for (const GravityRun& run : runs)
  {
    const auto& w = run.score.within_3m;
    auto recall = [](const test::ClassScore& c)
    {
      char buf[32];
      if (c.truth == 0)
        std::snprintf(buf, sizeof buf, "- (%d pred)", c.predicted);
      else
        std::snprintf(buf, sizeof buf, "%.3f (%d)", c.recall(), c.truth);
      return std::string(buf);
    };
    std::printf("| %s | %.2f / %.2f | %s | %s | %s | %s | %s | %+.2f / %.2f | %+.2f / %.2f (%zu) |\n",
                run.score.scene.c_str(), run.pitch_deg, run.roll_deg, recall(w[1]).c_str(), recall(w[2]).c_str(),
                recall(w[3]).c_str(), recall(w[4]).c_str(), recall(w[0]).c_str(), median(run.ramp_slope_error_deg),
                meanAbs(run.ramp_slope_error_deg), median(run.interior_slope_error_deg),
                meanAbs(run.interior_slope_error_deg), run.interior_slope_error_deg.size());
  }
  std::fflush(stdout);
}

// Figs. 61, 62 with the IMU of imu/level_floor_imu (0.5 deg bias, 0.2 deg noise per frame): against gravity the ramp
// under the robot is ramp at its true slope and the level floor ahead is floor; without the IMU it is the other way
// round (the ramp under the robot reads as level floor, the level floor ahead as a ramp).
TEST(OnRampGravityTest, FloorAndRampAgainstGravity)
{
  struct OnRamp
  {
    const char* file;
    double uphill_ahead;  ///< +1: the robot faces uphill (fig. 62), -1: downhill (fig. 61)
  };
  const std::vector<OnRamp> cases = test::sweepCases(
      "on-ramp scenes",
      std::vector<OnRamp> { { "imu/on_ramp_down_imu.yaml", -1.0 }, { "imu/on_ramp_up_imu.yaml", 1.0 } });
  std::vector<GravityRun> with, without, gravity_calibrated;
  for (const OnRamp& c : cases)
  {
    const Scene scene = loadScene(c.file);
    with.push_back(classifyOnSlope(scene, true));
    without.push_back(classifyOnSlope(scene, false));
    gravity_calibrated.push_back(classifyOnSlope(scene, true, true));
  }
  printRuns("On-ramp scenes with the IMU, 2 cm cells, 3 frames, against the world's truth (recall, truth cells):",
            with);
  printRuns("... the same without the IMU (slopes relative to the floor under the robot):", without);
  printRuns("... with the IMU, calibrated with gravity (the reading's 0.7 deg error in the plane):",
            gravity_calibrated);
  // Calibrated with gravity the IMU's error stays in the plane (within the 2 deg the calibration accepts): the slopes
  // move by it (measured: interior +0.39 / -0.39 deg) and the ramp's blurred border with them (ramp recall fig. 61
  // 0.988, fig. 62 0.855). A floor-fit calibration with the reading kept as the reference cancels it (above).
  for (const GravityRun& run : gravity_calibrated)
  {
    EXPECT_GE(run.score.within_3m[1].recall(), 0.9) << run.score.scene;
    EXPECT_GE(run.score.within_3m[2].recall(), 0.8) << run.score.scene;
    EXPECT_LT(run.score.within_3m[3].predicted, 0.005 * run.score.visible) << run.score.scene;  // no false bumps
    EXPECT_LT(std::fabs(median(run.ramp_slope_error_deg)), 1.0) << run.score.scene;
  }
  for (std::size_t i = 0; i < with.size(); ++i)
  {
    const GravityRun& run = with[i];
    const std::string& name = run.score.scene;
    EXPECT_GE(run.score.within_3m[1].recall(), 0.9) << name;
    EXPECT_GE(run.score.within_3m[2].recall(), 0.9) << name;
    EXPECT_GT(run.score.within_3m[2].truth, 1000 * run.frames / kFrames)
        << name;  // the ramp under the robot is in view
    // The ramp's slope against gravity: the median of its cells, and where the 0.6 m mean sees the ramp only (the
    // blurred band at the kink to the level floor reads between the two slopes, as the thesis's filter does) every
    // cell, on average.
    EXPECT_LT(std::fabs(median(run.ramp_slope_error_deg)), 0.5) << name;
    EXPECT_GT(run.interior_slope_error_deg.size(), 500u * run.frames / kFrames) << name;
    EXPECT_LT(meanAbs(run.interior_slope_error_deg), 0.5) << name;
    EXPECT_NEAR(std::fabs(run.pitch_deg), 6.0, 0.5) << name;
    // Uphill: ahead on fig. 62 (the robot faces uphill), behind on fig. 61.
    EXPECT_GT(cases[i].uphill_ahead * run.mean_uphill.x(), 0.95) << name;
    EXPECT_EQ(run.cross_slope_cells, 0) << name;
    std::printf("%s safety: %s\n", name.c_str(), test::safetySummary(run.score.safety).c_str());
    EXPECT_LE(run.score.safety.deepest, 0) << name;
    EXPECT_LE(run.score.safety.worst_frame_reached, 0) << name;
    EXPECT_GT(run.score.safety.swept_cells, 0) << name;
    EXPECT_LT(run.score.within_3m[3].predicted, 0.005 * run.score.visible) << name;  // no bump in the scenes
    // Without the IMU the robot's own ramp passes for floor: the reason for the IMU.
    EXPECT_LT(without[i].score.within_3m[2].recall(), 0.5) << without[i].score.scene;
    if (cases[i].uphill_ahead < 0.0)
    {
      EXPECT_GT(run.pitch_deg, -6.5) << name;  // facing downhill: nose down
      EXPECT_LT(run.pitch_deg, 0.0) << name;
    }
    else
    {
      EXPECT_GT(run.pitch_deg, 0.0) << name;  // facing uphill: nose up
    }
  }
}

// Across the robot's heading: a 7 deg cross slope is beyond max_cross_slope (5 deg) and an obstacle; the 4 deg one
// (imu/cross_slope) stays floor or ramp. Both with the camera's own exact accelerometer.
TEST(CrossSlopeGravityTest, BeyondTheLimitIsAnObstacleBelowItDrivable)
{
  const GravityRun steep = classifyOnSlope(loadScene("imu/cross_slope_7deg.yaml"), true);
  const GravityRun gentle = classifyOnSlope(loadScene("imu/cross_slope.yaml"), true);
  printRuns("Cross slopes with the IMU, 2 cm cells, 3 frames:", { steep, gentle });
  for (const GravityRun* run : { &steep, &gentle })
    std::printf("%s: truth ramp cells within 3 m %d: drivable %.3f, obstacle for the cross slope %.3f\n",
                run->score.scene.c_str(), run->ramp_within_3m, double(run->ramp_as_drivable) / run->ramp_within_3m,
                double(run->ramp_as_cross_obstacle) / run->ramp_within_3m);
  ASSERT_GT(steep.ramp_within_3m, 1000 * steep.frames / kFrames);
  ASSERT_GT(gentle.ramp_within_3m, 1000 * gentle.frames / kFrames);
  EXPECT_NEAR(steep.roll_deg, 7.0, 0.1);  // left side up
  EXPECT_NEAR(gentle.roll_deg, 4.0, 0.1);
  EXPECT_GE(steep.ramp_as_cross_obstacle, 0.9 * steep.ramp_within_3m);
  EXPECT_GE(gentle.ramp_as_drivable, 0.9 * gentle.ramp_within_3m);
  EXPECT_EQ(gentle.cross_slope_cells, 0);
  EXPECT_GT(gentle.mean_uphill.y(), 0.95);  // rising to the robot's left
  // The 4 deg ramp's slope, against gravity, is its own.
  EXPECT_LT(std::fabs(median(gentle.ramp_slope_error_deg)), 0.5);
}

// The cross slope is across the grid's x: the same 7 deg ramp rising ahead (along the heading) is a drivable ramp.
TEST(CrossSlopeGravityTest, TheSameSlopeAlongTheHeadingIsARamp)
{
  Scene scene = loadScene("imu/cross_slope_7deg.yaml");
  for (Primitive& solid : scene.solids)
    for (Eigen::Vector4d& plane : solid.planes)
      plane.head<2>() = Eigen::Vector2d(-plane.y(), plane.x());  // turned 90 deg about the world's z (origin)
  for (Primitive& solid : scene.solids)
    solid.bound_centre.head<2>() = Eigen::Vector2d(-solid.bound_centre.y(), solid.bound_centre.x());
  std::string error;
  ASSERT_TRUE(scene.finalize(&error)) << error;
  const GravityRun along = classifyOnSlope(scene, true);
  printRuns("The 7 deg ramp turned to rise along the heading:", { along });
  EXPECT_NEAR(along.pitch_deg, -7.0, 0.1);  // rising toward -x, behind: nose down
  EXPECT_EQ(along.cross_slope_cells, 0);
  EXPECT_GE(along.score.within_3m[2].recall(), 0.9);
}

}  // namespace
}  // namespace floor_features
