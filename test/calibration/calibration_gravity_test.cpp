// Calibration with gravity: pitch and roll from an accelerometer at rest, the height from the floor, the
// floor plane and gravity cross-checked; the simulator's IMU; the real stairs frame with its IMU reading.
#include "floor_features/calibration/calibration.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/sim/simulator.h"
#include "support/real_frames.h"
#include "support/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace floor_features
{
namespace
{
constexpr double kDeg = 3.14159265358979323846 / 180.0;
const std::string kScenes = std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/";
const std::string kReal = std::string(FLOOR_FEATURES_TEST_DATA_DIR) + "/real/";

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::acos(std::max(-1.0, std::min(1.0, a.normalized().dot(b.normalized())))) / kDeg;
}

Scene loadScene(const std::string& name)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneFile(kScenes + name, scene, &error)) << name << ": " << error;
  return scene;
}

SimulatedFrame render(const Scene& scene, std::uint64_t frame_index = 0)
{
  SimulatedFrame frame;
  renderFrame(scene, frame, frame_index);
  return frame;
}

// ---- The simulator's IMU ---------------------------------------------------------------------------------

TEST(SimulatedImuTest, ReadsTheCamerasUpAndTheRobotsTiltOnARamp)
{
  const Scene level = loadScene("level_floor.yaml");
  // Exact IMU in the camera on level floor: "up" is the floor's normal, at g.
  const Eigen::Vector3d up = imuUpOptical(level);
  EXPECT_NEAR(up.norm(), 9.80665, 1e-9);
  EXPECT_LT(angleDeg(up, level.floorPlane().normal), 1e-6);
  EXPECT_EQ(render(level).imu_up_optical, up);
  // On the 6 deg ramp (figs. 61, 62) the floor under the robot is the ramp, gravity is the world's up.
  for (const char* name : { "fig61_on_ramp_looking_down.yaml", "fig62_on_ramp_looking_up.yaml" })
  {
    const Scene on_ramp = loadScene(name);
    const Eigen::Vector3d g = imuUpOptical(on_ramp);
    EXPECT_NEAR(angleDeg(g, on_ramp.floorPlane().normal), 6.0, 0.01) << name;
    EXPECT_LT(angleDeg(g, on_ramp.worldFloorPlane().normal), 1e-6) << name;
  }
}

TEST(SimulatedImuTest, ADriveReadsTheRobotsTiltAtEachFrame)
{
  // Fig. 62 driven uphill at 0.5 m/s: on the ramp at t = 0 (6 deg), on the landing at the top from x = 1.2 m.
  Scene scene = loadScene("fig62_on_ramp_looking_up.yaml");
  TrajectorySegment drive;
  drive.kind = TrajectorySegment::Kind::kDrive;
  drive.speed_mps = 0.5;
  drive.duration_s = 4.0;
  scene.trajectory.push_back(drive);
  for (const double t_s : { 0.0, 4.0 })
  {
    Scene at;
    std::string error;
    ASSERT_TRUE(sceneAt(scene, t_s, at, &error)) << error;
    const double tilt_deg = angleDeg(imuUpOptical(at), at.floorPlane().normal);
    EXPECT_NEAR(tilt_deg, t_s == 0.0 ? 6.0 : 0.0, 0.01) << "t = " << t_s << " s";
    EXPECT_LT(angleDeg(imuUpOptical(at), at.worldFloorPlane().normal), 1e-6);
  }
}

TEST(SimulatedImuTest, BiasTiltsTheReadingAsAPitchAndRoll)
{
  Scene scene = loadScene("level_floor.yaml");
  scene.imu.bias_rad = Eigen::Vector2d(1.0 * kDeg, 0.0);
  Plane reading;
  reading.normal = imuUpOptical(scene).normalized();
  EXPECT_NEAR(pitchFromPlane(reading) / kDeg, 41.0, 1e-6);
  scene.imu.bias_rad = Eigen::Vector2d(0.0, 2.0 * kDeg);
  reading.normal = imuUpOptical(scene).normalized();
  EXPECT_NEAR(pitchFromPlane(reading) / kDeg, 40.0, 1e-6);
  EXPECT_NEAR(rollFromPlane(reading) / kDeg, 2.0, 1e-6);
}

TEST(SimulatedImuTest, NoiseIsPerFrameAndDeterministic)
{
  Scene scene = loadScene("level_floor.yaml");
  scene.imu.noise_rad = 0.5 * kDeg;
  double sum_sq = 0.0;
  const int frames = 400;
  for (int i = 0; i < frames; ++i)
  {
    const double a = angleDeg(imuUpOptical(scene, i), scene.floorPlane().normal);
    sum_sq += a * a;
  }
  // Two axes of 0.5 deg each: the tilt's rms is 0.5 * sqrt(2) = 0.71 deg (400 samples: within 10 %).
  EXPECT_NEAR(std::sqrt(sum_sq / frames), 0.5 * std::sqrt(2.0), 0.07);
  EXPECT_EQ(imuUpOptical(scene, 3), imuUpOptical(scene, 3));
  EXPECT_NE(imuUpOptical(scene, 3), imuUpOptical(scene, 4));
}

TEST(SimulatedImuTest, SceneYamlIsCheckedAndLoaded)
{
  const Scene knocked = loadScene("imu/knocked_camera.yaml");
  EXPECT_EQ(knocked.imu.mount, ImuModel::Mount::kBase);
  EXPECT_NEAR(knocked.imu.knock_rad.x() / kDeg, 3.0, 1e-9);
  // Through the measured mount (40 deg) the reading says 40 deg; the floor says 43.
  Plane reading;
  reading.normal = imuUpOptical(knocked).normalized();
  EXPECT_NEAR(pitchFromPlane(reading) / kDeg, 40.0, 1e-6);
  ImuModel bad;
  bad.knock_rad.x() = 0.05;  // a knock with the camera's own accelerometer is meaningless
  EXPECT_FALSE(bad.validate().empty());
  bad = ImuModel();
  bad.noise_rad = -0.01;
  EXPECT_FALSE(bad.validate().empty());
  const std::string dir = testing::TempDir() + "imu_scene_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/typo.yaml") << "name: typo\ndescription: x\nimu: {noise_dg: 1}\n";
  Scene scene;
  std::string error;
  EXPECT_FALSE(loadSceneFile(dir + "/typo.yaml", scene, &error));
  EXPECT_NE(error.find("noise_dg"), std::string::npos) << error;
  std::filesystem::remove_all(dir);
}

// ---- Calibration with gravity ----------------------------------------------------------------------------

TEST(CalibrationGravityTest, LevelFloorGivesTheSamePlaneAndAZeroAngle)
{
  const Scene scene = loadScene("level_floor.yaml");
  const SimulatedFrame frame = render(scene);
  const CalibrationResult without = calibrate(frame.cloud);
  const CalibrationResult with = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
  ASSERT_TRUE(without.ok) << without.reason;
  ASSERT_TRUE(with.ok) << with.reason;
  EXPECT_FALSE(without.gravity_used);
  EXPECT_TRUE(with.gravity_used);
  std::printf("[ figures  ] level floor: fit %.3f deg off gravity; height %.4f m (fit %.4f m, truth %.4f m)\n",
              with.gravity_angle_rad / kDeg, with.height_m, without.height_m, scene.floorPlane().d);
  EXPECT_LT(with.gravity_angle_rad, 0.2 * kDeg);
  EXPECT_LT(angleDeg(with.plane.normal, scene.floorPlane().normal), 1e-6);  // exact IMU: exact pitch and roll
  EXPECT_LT(angleDeg(with.plane.normal, without.plane.normal), 0.2);
  EXPECT_NEAR(with.height_m, without.height_m, 0.001);
  EXPECT_NEAR(with.height_m, scene.floorPlane().d, 0.005);
  EXPECT_EQ(with.floor_fit_plane.normal, without.plane.normal);
  EXPECT_DOUBLE_EQ(with.floor_fit_plane.d, without.plane.d);
  EXPECT_DOUBLE_EQ(with.rms_m, without.rms_m);
}

TEST(CalibrationGravityTest, GravityAnyScaleSameResult)
{
  const SimulatedFrame frame = render(loadScene("level_floor.yaml"));
  const CalibrationResult g = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
  const CalibrationResult unit = calibrateWithGravity(frame.cloud, frame.imu_up_optical.normalized() * 1000.0);
  ASSERT_TRUE(g.ok && unit.ok);
  EXPECT_NEAR(g.plane.d, unit.plane.d, 1e-12);
  EXPECT_LT(angleDeg(g.plane.normal, unit.plane.normal), 1e-9);
}

TEST(CalibrationGravityTest, RobotOnARampIsRefusedNamingTheDisagreement)
{
  for (const char* name : test::sweepCases(
           "robot on a ramp",
           std::vector<const char*> { "fig61_on_ramp_looking_down.yaml", "fig62_on_ramp_looking_up.yaml" }))
  {
    const Scene scene = loadScene(name);
    const SimulatedFrame frame = render(scene);
    const CalibrationResult without = calibrate(frame.cloud);
    const CalibrationResult with = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
    std::printf(
        "[ figures  ] %s: without gravity %s (pitch %.2f deg, floor under the robot: %.2f deg); with: "
        "%.2f deg off gravity, %s\n",
        name, without.ok ? "accepted" : "refused", without.pitch_rad / kDeg, scene.camera.pitch_rad / kDeg,
        with.gravity_angle_rad / kDeg, with.ok ? "accepted" : "refused");
    // Without gravity the ramp under the robot passes for a floor: nothing else can tell.
    ASSERT_TRUE(without.ok) << name << ": " << without.reason;
    EXPECT_FALSE(with.ok) << name;
    EXPECT_NEAR(with.gravity_angle_rad / kDeg, 6.0, 0.5) << name;
    EXPECT_NE(with.reason.find("off gravity"), std::string::npos) << with.reason;
    EXPECT_NE(with.reason.find("not level"), std::string::npos) << with.reason;
  }
}

TEST(CalibrationGravityTest, CrossSlopeIsRefused)
{
  const Scene scene = loadScene("imu/cross_slope.yaml");
  const SimulatedFrame frame = render(scene);
  const CalibrationResult without = calibrate(frame.cloud);
  const CalibrationResult with = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
  std::printf("[ figures  ] cross slope 4 deg: without gravity roll %.2f deg; with: %.2f deg off gravity (%s)\n",
              without.roll_rad / kDeg, with.gravity_angle_rad / kDeg, with.ok ? "accepted" : "refused");
  ASSERT_TRUE(without.ok) << without.reason;
  EXPECT_FALSE(with.ok);
  EXPECT_NEAR(with.gravity_angle_rad / kDeg, 4.0, 0.5);
}

TEST(CalibrationGravityTest, KnockedCameraWithARobotImuIsRefusedWithItsOwnAccepted)
{
  Scene scene = loadScene("imu/knocked_camera.yaml");
  const SimulatedFrame frame = render(scene);
  const CalibrationResult robot_imu = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
  std::printf("[ figures  ] knocked 3 deg, IMU on the robot: %.2f deg off gravity (%s)\n",
              robot_imu.gravity_angle_rad / kDeg, robot_imu.ok ? "accepted" : "refused");
  EXPECT_FALSE(robot_imu.ok);
  EXPECT_NEAR(robot_imu.gravity_angle_rad / kDeg, 3.0, 0.3);
  scene.imu = ImuModel();  // the camera's own accelerometer: knocked with it
  const CalibrationResult own = calibrateWithGravity(frame.cloud, imuUpOptical(scene));
  ASSERT_TRUE(own.ok) << own.reason;
  EXPECT_NEAR(own.pitch_rad / kDeg, 43.0, 1e-6);
  EXPECT_NEAR(own.height_m, 1.0, 0.005);
}

TEST(CalibrationGravityTest, NoiseAndBiasWithinTheLimitAreAcceptedBeyondRefused)
{
  const Scene scene = loadScene("imu/level_floor_imu.yaml");
  const double bias_deg = scene.imu.bias_rad.norm() / kDeg;  // 0.71 deg
  double worst_deg = 0.0;
  for (std::uint64_t i = 0; i < 5; ++i)
  {
    const SimulatedFrame frame = render(scene, i);
    const CalibrationResult result = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
    ASSERT_TRUE(result.ok) << "frame " << i << ": " << result.reason;
    worst_deg = std::max(worst_deg, result.gravity_angle_rad / kDeg);
    // Pitch and roll are the reading's: the truth plus the reading's error, no more.
    EXPECT_NEAR(angleDeg(result.plane.normal, scene.floorPlane().normal),
                angleDeg(frame.imu_up_optical, scene.floorPlane().normal), 1e-6);
    EXPECT_NEAR(result.height_m, 1.0, 0.005);
  }
  std::printf("[ figures  ] IMU bias %.2f deg + noise 0.2 deg: worst %.2f deg off gravity in 5 frames\n", bias_deg,
              worst_deg);
  EXPECT_GT(worst_deg, 0.3);  // the error is seen
  // A bias beyond the limit is refused.
  Scene biased = scene;
  biased.imu.bias_rad = Eigen::Vector2d(2.5 * kDeg, 0.0);
  biased.imu.noise_rad = 0.0;
  const SimulatedFrame frame = render(biased);
  const CalibrationResult refused = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
  EXPECT_FALSE(refused.ok);
  EXPECT_NEAR(refused.gravity_angle_rad / kDeg, 2.5, 0.2);
  // And accepted when the limit is raised (the parameter is what decides).
  CalibrationParams loose;
  loose.max_gravity_disagreement_rad = 3.0 * kDeg;
  EXPECT_TRUE(calibrateWithGravity(frame.cloud, frame.imu_up_optical, loose).ok);
}

// The simulated mounts (src/sim/scenes/sensors: D415 0.5 m up at 6 deg, ToF 0.3 m up and level, D435 0.8 m up at
// 5 deg behind boxes) with an exact IMU: the calibration's error against the truth with and without gravity. With
// gravity pitch and roll are exact, the height is the fit's below the camera; the floor must agree with gravity.
TEST(CalibrationGravityTest, SimulatedMountsWithAndWithoutGravity)
{
  for (const char* name : test::sweepCases(
           "mounts with gravity",
           std::vector<const char*> { "sensors/low_mount_level_floor.yaml", "sensors/horizontal_mount_tof.yaml",
                                      "sensors/cluttered_boxes_front.yaml", "level_floor.yaml" }))
  {
    const Scene scene = loadScene(name);
    const SimulatedFrame frame = render(scene);
    const CalibrationResult without = calibrate(frame.cloud);
    const CalibrationResult with = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
    ASSERT_TRUE(without.ok) << name << ": " << without.reason;
    ASSERT_TRUE(with.ok) << name << ": " << with.reason;
    const Plane truth = scene.floorPlane();
    const double without_deg = angleDeg(without.plane.normal, truth.normal);
    const double with_deg = angleDeg(with.plane.normal, truth.normal);
    std::printf(
        "[ figures  ] %s: normal error %.3f deg without gravity, %.3f with; height error %.1f / %.1f mm; "
        "fit %.3f deg off gravity\n",
        name, without_deg, with_deg, (without.height_m - truth.d) * 1000.0, (with.height_m - truth.d) * 1000.0,
        with.gravity_angle_rad / kDeg);
    EXPECT_LT(with_deg, 1e-6) << name;
    EXPECT_NEAR(with.gravity_angle_rad / kDeg, without_deg, 1e-6) << name;  // exact IMU: the angle is the fit's error
    EXPECT_LE(std::fabs(with.height_m - truth.d), std::fabs(without.height_m - truth.d) + 0.001) << name;
  }
}

TEST(CalibrationGravityTest, DownOrZeroGravityIsRefusedWithAHint)
{
  const SimulatedFrame frame = render(loadScene("level_floor.yaml"));
  const CalibrationResult down = calibrateWithGravity(frame.cloud, -frame.imu_up_optical);
  EXPECT_FALSE(down.ok);
  EXPECT_NE(down.reason.find("'down'"), std::string::npos) << down.reason;
  const CalibrationResult zero = calibrateWithGravity(frame.cloud, Eigen::Vector3d::Zero());
  EXPECT_FALSE(zero.ok);
  EXPECT_NE(zero.reason.find("zero"), std::string::npos) << zero.reason;
}

TEST(CalibrationGravityTest, ParamsValidateTheLimit)
{
  CalibrationParams params;
  EXPECT_TRUE(params.validate().empty());
  params.max_gravity_disagreement_rad = 0.0;
  EXPECT_NE(params.validate().find("max_gravity_disagreement_rad"), std::string::npos);
}

TEST(CalibrationGravityTest, AccumulatedFramesAndResetKeepGravity)
{
  const Scene scene = loadScene("fig62_on_ramp_looking_up.yaml");
  FloorCalibrator calibrator;
  calibrator.setGravity(imuUpOptical(scene));
  for (std::uint64_t i = 0; i < 2; ++i)
    ASSERT_TRUE(calibrator.addFrame(render(scene, i).cloud));
  EXPECT_FALSE(calibrator.solve().ok);
  calibrator.reset();
  EXPECT_TRUE(calibrator.hasGravity());
  calibrator.clearGravity();
  ASSERT_TRUE(calibrator.addFrame(render(scene).cloud));
  const CalibrationResult result = calibrator.solve();
  EXPECT_TRUE(result.ok) << result.reason;
  EXPECT_FALSE(result.gravity_used);
}

TEST(CalibrationGravityTest, FilesKeepTheAngleAndOldFilesLoad)
{
  const Scene scene = loadScene("imu/level_floor_imu.yaml");
  const SimulatedFrame frame = render(scene);
  const CalibrationResult result = calibrateWithGravity(frame.cloud, frame.imu_up_optical);
  ASSERT_TRUE(result.ok) << result.reason;
  const std::string json = calibrationToJson(result);
  EXPECT_NE(json.find("\"gravity_angle_deg\""), std::string::npos);
  const std::string dir = testing::TempDir() + "imu_files_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/c.json") << json;
  std::string error;
  ASSERT_TRUE(saveCalibrationYaml(dir + "/c.yaml", result, &error)) << error;
  for (const char* file : { "/c.json", "/c.yaml" })
  {
    CalibrationResult loaded;
    ASSERT_TRUE(loadCalibrationFile(dir + file, loaded, &error)) << file << ": " << error;
    EXPECT_TRUE(loaded.gravity_used) << file;
    EXPECT_NEAR(loaded.gravity_angle_rad, result.gravity_angle_rad, 1e-6) << file;
    EXPECT_LT(angleDeg(loaded.floor_fit_plane.normal, result.floor_fit_plane.normal), 1e-4) << file;
  }
  // Without gravity no key is written and a file without them loads as before.
  const CalibrationResult plain = calibrate(frame.cloud);
  EXPECT_EQ(calibrationToJson(plain).find("gravity"), std::string::npos);
  std::ofstream(dir + "/old.json") << calibrationToJson(plain);
  CalibrationResult loaded;
  ASSERT_TRUE(loadCalibrationFile(dir + "/old.json", loaded, &error)) << error;
  EXPECT_FALSE(loaded.gravity_used);
  std::filesystem::remove_all(dir);
}

// ---- The real stairs frame (stair-perception 0001, Kinect v2 with an IMU) ---------------------------------

struct ImuEuler
{
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};

ImuEuler readStairsImu()
{
  // Third line: "pitch,roll,yaw,acc x,y,z,...": Euler[0-2] in degrees.
  std::ifstream file(kReal + "stairperc_0001_imu.txt");
  std::string line;
  for (int i = 0; i < 3 && std::getline(file, line); ++i)
  {
  }
  std::istringstream fields(line);
  std::string pitch, roll;
  std::getline(fields, pitch, ',');
  std::getline(fields, roll, ',');
  return { std::stod(pitch), std::stod(roll) };
}

OrganizedCloud stairsDepthCloud(double f_px, double cx_px, double cy_px)
{
  return test::depthFileCloud(kReal + "stairperc_0001_depth.png", f_px, f_px, cx_px, cy_px);
}

// The raw 512x424 depth (unregistered, camera frame; intrinsics not shipped, typical Kinect v2 ones assumed) with
// its IMU's pitch and roll as "up" (the IMU taken as aligned with the camera, as stair-perception does when it
// levels the cloud with them). Measured: the floor is 2.57 deg off the IMU (fit pitch 27.47, roll -2.71 deg; IMU
// 26.96, 0.12 deg), so the 2 deg default refuses it. The roll part holds for any plausible intrinsics (fx 361-367,
// cx 250-262 px: roll -2.66..-2.84 deg; the pitch moves with them, 26.3-28.7 deg): the IMU is not level with the
// camera about the optical axis, or the floor slopes 2.7 deg sideways (more than the 1.2 deg a level floor has).
TEST(RealStairsGravityTest, DepthPngIsRefusedAgainstItsImuForTheRoll)
{
  const ImuEuler imu = readStairsImu();
  ASSERT_NEAR(imu.pitch_deg, 26.96, 1e-9);
  ASSERT_NEAR(imu.roll_deg, 0.12, 1e-9);
  const Eigen::Vector3d up = planeFromPose(1.0, imu.pitch_deg * kDeg, imu.roll_deg * kDeg).normal;
  const OrganizedCloud nominal = stairsDepthCloud(365.0, 256.0, 212.0);
  const CalibrationResult without = calibrate(nominal);
  ASSERT_TRUE(without.ok) << without.reason;
  const CalibrationResult with = calibrateWithGravity(nominal, up);
  std::printf(
      "[ figures  ] stairs png (fx 365, cx 256, cy 212 assumed): floor fit pitch %.2f roll %.2f deg, IMU "
      "pitch %.2f roll %.2f deg: %.2f deg apart (%s)\n",
      without.pitch_rad / kDeg, without.roll_rad / kDeg, imu.pitch_deg, imu.roll_deg, with.gravity_angle_rad / kDeg,
      with.ok ? "accepted" : with.reason.c_str());
  EXPECT_NEAR(with.gravity_angle_rad / kDeg, angleDeg(without.plane.normal, up), 1e-6);
  EXPECT_FALSE(with.ok);
  EXPECT_GT(with.gravity_angle_rad, CalibrationParams().max_gravity_disagreement_rad);
  EXPECT_NE(with.reason.find("off gravity"), std::string::npos) << with.reason;
  // Not an artefact of the assumed intrinsics: the roll disagreement exceeds the limit for all of them.
  for (const auto& [f_px, cx_px] : test::sweepCases(
           "stairs intrinsics", std::vector<std::pair<double, double>> {
                                    { 361.0, 250.0 }, { 361.0, 262.0 }, { 367.0, 250.0 }, { 367.0, 262.0 } }))
  {
    const CalibrationResult fit = calibrate(stairsDepthCloud(f_px, cx_px, 212.0));
    ASSERT_TRUE(fit.ok) << fit.reason;
    EXPECT_GT(std::fabs(fit.roll_rad / kDeg - imu.roll_deg), 2.0) << "fx " << f_px << " cx " << cx_px;
  }
  // With the limit raised the calibration takes the IMU's pitch and roll and the floor's height.
  CalibrationParams trusting;
  trusting.max_gravity_disagreement_rad = 5.0 * kDeg;
  const CalibrationResult trusted = calibrateWithGravity(nominal, up, trusting);
  ASSERT_TRUE(trusted.ok) << trusted.reason;
  EXPECT_NEAR(trusted.pitch_rad / kDeg, imu.pitch_deg, 1e-6);
  EXPECT_NEAR(trusted.roll_rad / kDeg, imu.roll_deg, 1e-6);
  EXPECT_NEAR(trusted.height_m, without.height_m, 0.005);
}

// The .pcd beside it was levelled by stair-perception with the same IMU reading (x down, y forward, z lateral) and
// the authors' own intrinsics: in it gravity is -x exactly. Turned to optical axes (x = z, y = x, z = y: a level
// camera), its floor is as far off gravity as the depth PNG's: an independent route to the same disagreement.
TEST(RealStairsGravityTest, LevelledCloudShowsTheSameDisagreement)
{
  OrganizedCloud levelled;
  std::string error;
  ASSERT_TRUE(readPcdCloud(kReal + "stairperc_0001_cloud.pcd", levelled, &error)) << error;
  OrganizedCloud optical = levelled;
  for (Eigen::Vector3f& p : optical.points)
    p = (!p.allFinite() || p.isZero()) ? Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN())
                                       : Eigen::Vector3f(p.z(), p.x(), p.y());
  const Eigen::Vector3d up(0.0, -1.0, 0.0);
  const CalibrationResult result = calibrateWithGravity(optical, up);
  std::printf(
      "[ figures  ] stairs pcd (levelled by its IMU): floor fit pitch %.2f roll %.2f deg, %.2f deg off "
      "gravity, height %.3f m\n",
      pitchFromPlane(result.floor_fit_plane) / kDeg, rollFromPlane(result.floor_fit_plane) / kDeg,
      result.gravity_angle_rad / kDeg, result.floor_fit_plane.d);
  ASSERT_TRUE(result.gravity_used);
  EXPECT_FALSE(result.ok);
  EXPECT_GT(result.gravity_angle_rad, CalibrationParams().max_gravity_disagreement_rad);
  EXPECT_GT(std::fabs(rollFromPlane(result.floor_fit_plane)), 2.0 * kDeg);  // the roll again (its sign: z's side)
  EXPECT_NEAR(result.floor_fit_plane.d, 0.58, 0.03);                        // MANIFEST: floor ~0.58 m below
}

}  // namespace
}  // namespace floor_features
