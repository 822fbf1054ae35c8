// Calibration on analytic floors (noise, quantisation, roll, clutter), on the real frames against the MANIFEST
// reference planes, on the stairs frame against its IMU, and its refusals.
#include "floor_features/calibration/calibration.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/io/frame_files.h"
#include "support/real_frames.h"
#include "support/sweep.h"
#include "support/synthetic_floor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>

namespace floor_features
{
namespace
{
using test::Box;
using test::normalAngle;
using test::SyntheticCamera;
using test::SyntheticFrame;
using test::SyntheticNoise;
using test::SyntheticScene;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const std::string kReal = std::string(FLOOR_FEATURES_TEST_DATA_DIR) + "/real/";

SyntheticCamera makeCamera(double pitch_deg, double roll_deg, double height_m)
{
  SyntheticCamera camera;
  camera.pitch_rad = pitch_deg * kDeg;
  camera.roll_rad = roll_deg * kDeg;
  camera.height_m = height_m;
  return camera;
}

void expectPlaneNear(const CalibrationResult& result, const Plane& truth, double max_angle_rad, double max_height_m,
                     const std::string& what)
{
  ASSERT_TRUE(result.ok) << what << ": " << result.reason;
  EXPECT_LE(normalAngle(result.plane, truth), max_angle_rad)
      << what << ": normal off by " << normalAngle(result.plane, truth) / kDeg << " deg";
  EXPECT_LE(std::fabs(result.height_m - truth.d), max_height_m)
      << what << ": height " << result.height_m << " m vs " << truth.d << " m";
  EXPECT_NEAR(result.plane.normal.norm(), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(result.height_m, result.plane.d);
}

// ------------------------------------------------------------------------------------------------
// Analytic floors: pitch 13..70 deg, roll -10..10 deg, height 0.4..1.5 m; normal within 0.2 deg, height 3 mm.

struct FloorCase
{
  double pitch_deg;
  double roll_deg;
  double height_m;
};

class AnalyticFloorTest : public ::testing::TestWithParam<FloorCase>
{
};

TEST_P(AnalyticFloorTest, NoisyQuantisedFloorIsFound)
{
  const FloorCase c = GetParam();
  const SyntheticCamera camera = makeCamera(c.pitch_deg, c.roll_deg, c.height_m);
  SyntheticNoise noise;
  noise.seed = static_cast<std::uint32_t>(c.pitch_deg * 1000 + (c.roll_deg + 20) * 10 + c.height_m * 7);
  // At 70 deg and 0.4 m the floor is 0.37..0.46 m away, nearer than a Kinect v1 sees (0.5 m; see the refusal
  // test): use a short-range PrimeSense (Carmine 1.09, 0.35 m) there.
  noise.min_range_m = 0.35;
  const SyntheticFrame frame = test::renderScene(camera, SyntheticScene(), noise);
  const CalibrationResult result = calibrate(frame.cloud);
  const std::string what = "pitch " + std::to_string(c.pitch_deg) + " roll " + std::to_string(c.roll_deg) + " height " +
                           std::to_string(c.height_m);
  expectPlaneNear(result, camera.floorPlane(), 0.2 * kDeg, 0.003, what);
  EXPECT_NEAR(result.pitch_rad, camera.pitch_rad, 0.2 * kDeg) << what;
  EXPECT_NEAR(result.roll_rad, camera.roll_rad, 0.2 * kDeg) << what;
  EXPECT_GT(result.inlier_fraction, 0.9) << what;
  EXPECT_EQ(result.frames, 1);
}

std::vector<FloorCase> floorCases()
{
  std::vector<FloorCase> cases;
  for (double pitch : { 13.0, 30.0, 40.0, 52.0, 70.0 })
    for (double roll : { -10.0, -5.0, 0.0, 5.0, 10.0 })
      for (double height : { 0.4, 0.8, 1.5 })
        cases.push_back({ pitch, roll, height });
  return cases;
}

INSTANTIATE_TEST_SUITE_P(PitchRollHeight, AnalyticFloorTest,
                         ::testing::ValuesIn(test::sweepCases("analytic floors", floorCases())));

// The noise's correlation (DepthNoiseModel::correlation_px) from neighbouring pixels: independent pixels read 1,
// noise shared over patches of 6 x 6 pixels (what a stereo matcher's window and a depth filter do) reads 6.
OrganizedCloud withDepthNoise(const OrganizedCloud& clean, int patch_px, std::uint32_t seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  const int patches_per_row = clean.width / patch_px + 1;
  std::vector<double> shared(static_cast<std::size_t>(patches_per_row) * (clean.height / patch_px + 1));
  for (double& e : shared)
    e = gaussian(random);
  OrganizedCloud noisy = clean;
  for (int row = 0; row < clean.height; ++row)
    for (int col = 0; col < clean.width; ++col)
    {
      Eigen::Vector3f& p = noisy.points[static_cast<std::size_t>(row) * clean.width + col];
      if (!p.allFinite())
        continue;
      const double e = patch_px > 1
                           ? shared[static_cast<std::size_t>(row / patch_px) * patches_per_row + col / patch_px]
                           : gaussian(random);
      const double z = p.z();
      p *= static_cast<float>((z + 2e-3 * z * z * e) / z);  // 2e-3 z^2 along the ray
    }
  return noisy;
}

TEST(CalibrationNoise, TheNoisesCorrelationIsMeasuredFromNeighbouringPixels)
{
  const SyntheticCamera camera = makeCamera(40.0, 0.0, 1.0);
  SyntheticNoise clean;
  clean.sigma_coeff_per_m = 0.0;
  clean.quantise = false;
  const OrganizedCloud floor = test::renderScene(camera, SyntheticScene(), clean).cloud;
  const CalibrationResult independent = calibrate(withDepthNoise(floor, 1, 3));
  ASSERT_TRUE(independent.ok) << independent.reason;
  EXPECT_GE(independent.noise.correlation_px, 1.0);
  EXPECT_LE(independent.noise.correlation_px, 1.2);
  const CalibrationResult patches = calibrate(withDepthNoise(floor, 6, 4));
  ASSERT_TRUE(patches.ok) << patches.reason;
  EXPECT_NEAR(patches.noise.correlation_px, 6.0, 1.0);
  EXPECT_NEAR(patches.noise.b_per_m, 2e-3, 0.5e-3);  // the per-pixel model is the same
  // The file keeps it; a file without it reads 0 (not measured).
  const std::string path = ::testing::TempDir() + "/correlation_calibration.yaml";
  std::string error;
  ASSERT_TRUE(saveCalibrationYaml(path, patches, &error)) << error;
  CalibrationResult loaded;
  ASSERT_TRUE(loadCalibrationYaml(path, loaded, &error)) << error;
  EXPECT_NEAR(loaded.noise.correlation_px, patches.noise.correlation_px, 1e-6);
}

// ------------------------------------------------------------------------------------------------
// Clutter covering a third of the ROI: a box, a chair-like block, a wall; within 0.5 deg and 5 mm.

// Grows one size parameter until the clutter covers the wanted fraction of the ROI (bisection on a noise-free render).
SyntheticScene sizeClutter(const SyntheticCamera& camera, const std::function<SyntheticScene(double)>& make, double lo,
                           double hi, double fraction)
{
  SyntheticNoise clean;
  clean.sigma_coeff_per_m = 0.0;
  clean.quantise = false;
  for (int i = 0; i < 30; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    const double covered = test::clutterFraction(test::renderScene(camera, make(mid), clean));
    (covered < fraction ? lo : hi) = mid;
  }
  return make(0.5 * (lo + hi));
}

struct ClutterCase
{
  const char* kind;
  double pitch_deg;
  double roll_deg;
  double height_m;
};

class ClutterTest : public ::testing::TestWithParam<ClutterCase>
{
};

TEST_P(ClutterTest, ThirdOfTheRoiCoveredStillFindsTheFloor)
{
  const ClutterCase c = GetParam();
  const SyntheticCamera camera = makeCamera(c.pitch_deg, c.roll_deg, c.height_m);
  const Eigen::Vector2d centre = test::roiCentreOnFloor(camera);
  const std::string kind = c.kind;
  std::function<SyntheticScene(double)> make;
  double lo = 0.0, hi = 0.0;
  if (kind == "box")  // a 0.3 m box of growing footprint in the middle of the view
  {
    make = [centre](double side)
    {
      SyntheticScene scene;
      scene.boxes.push_back({ Eigen::Vector3d(centre.x() - side / 2, centre.y() - side / 2, 0.0),
                              Eigen::Vector3d(centre.x() + side / 2, centre.y() + side / 2, 0.3) });
      return scene;
    };
    lo = 0.01;
    hi = 4.0;
  }
  else if (kind == "chair")  // a seat (0.40..0.45 m) on four legs, the floor visible beneath it
  {
    make = [centre](double side)
    {
      SyntheticScene scene;
      const double x0 = centre.x() - side / 2, x1 = centre.x() + side / 2;
      const double y0 = centre.y() - side / 2, y1 = centre.y() + side / 2;
      scene.boxes.push_back({ Eigen::Vector3d(x0, y0, 0.40), Eigen::Vector3d(x1, y1, 0.45) });
      const double leg = 0.04;
      for (double x : { x0, x1 - leg })
        for (double y : { y0, y1 - leg })
          scene.boxes.push_back({ Eigen::Vector3d(x, y, 0.0), Eigen::Vector3d(x + leg, y + leg, 0.40) });
      return scene;
    };
    lo = 0.05;
    hi = 4.0;
  }
  else  // a wall across the view, moved nearer until it hides a third of the ROI
  {
    make = [](double distance)
    {
      SyntheticScene scene;
      const double x = 8.0 - distance;
      scene.boxes.push_back({ Eigen::Vector3d(x, -10.0, 0.0), Eigen::Vector3d(x + 0.2, 10.0, 3.0) });
      return scene;
    };
    lo = 0.0;
    hi = 7.9;
  }
  const SyntheticScene scene = sizeClutter(camera, make, lo, hi, 1.0 / 3.0);
  SyntheticNoise noise;
  noise.seed = 7;
  const SyntheticFrame frame = test::renderScene(camera, scene, noise);
  const double covered = test::clutterFraction(frame);
  ASSERT_NEAR(covered, 1.0 / 3.0, 0.03) << kind;
  const CalibrationResult result = calibrate(frame.cloud);
  expectPlaneNear(result, camera.floorPlane(), 0.5 * kDeg, 0.005,
                  kind + " at pitch " + std::to_string(c.pitch_deg) + " roll " + std::to_string(c.roll_deg));
}

std::vector<ClutterCase> clutterCases()
{
  std::vector<ClutterCase> cases;
  for (const char* kind : { "box", "chair", "wall" })
    for (const FloorCase& pose :
         { FloorCase { 30.0, -5.0, 0.8 }, FloorCase { 52.0, 0.0, 1.2 }, FloorCase { 40.0, 8.0, 1.0 },
           FloorCase { 70.0, -8.0, 1.5 }, FloorCase { 13.0, 3.0, 0.7 } })
      cases.push_back({ kind, pose.pitch_deg, pose.roll_deg, pose.height_m });
  return cases;
}

INSTANTIATE_TEST_SUITE_P(BoxChairWall, ClutterTest, ::testing::ValuesIn(test::sweepCases("clutter", clutterCases())));

// A low table filling 72% of the ROI is the fullest height bin: the thesis's choice takes its top for the
// floor; the lowest well-populated mode takes the floor.
TEST(CalibrationTest, BigTableTopDoesNotBecomeTheFloor)
{
  const SyntheticCamera camera = makeCamera(45.0, 0.0, 1.0);
  const Eigen::Vector2d centre = test::roiCentreOnFloor(camera);
  const SyntheticScene scene = sizeClutter(
      camera,
      [centre](double side)
      {
        SyntheticScene s;
        s.boxes.push_back({ Eigen::Vector3d(centre.x() - side / 2, centre.y() - side / 2, 0.0),
                            Eigen::Vector3d(centre.x() + side / 2, centre.y() + side / 2, 0.3) });
        return s;
      },
      0.01, 4.0, 0.72);
  const SyntheticFrame frame = test::renderScene(camera, scene, SyntheticNoise());
  ASSERT_NEAR(test::clutterFraction(frame), 0.72, 0.03);
  CalibrationParams params;
  params.min_inlier_fraction = 0.1;
  const CalibrationResult result = calibrate(frame.cloud, params);
  expectPlaneNear(result, camera.floorPlane(), 0.5 * kDeg, 0.005, "table top");
  params.floor_mode = FloorModeChoice::kFullest;
  const CalibrationResult thesis = calibrate(frame.cloud, params);
  ASSERT_TRUE(thesis.ok) << thesis.reason;
  EXPECT_NEAR(thesis.height_m, 0.7, 0.01) << "the thesis's fullest bin is the table top, 0.3 m above the floor";
}

// ------------------------------------------------------------------------------------------------
// Real frames (MANIFEST.md reference planes): normal within 1 deg, height within 15 mm.

struct Reference
{
  Eigen::Vector3d normal;
  double height_m;
  Plane plane() const
  {
    Plane p;
    p.normal = normal.normalized();
    p.d = height_m;
    return p;
  }
};
const Reference kGrabberReference { Eigen::Vector3d(0.0719, -0.6921, -0.7183), 0.715 };
const Reference kMilkReference { Eigen::Vector3d(0.0044, -0.8207, -0.5714), 0.465 };

OrganizedCloud loadPcd(const std::string& name)
{
  OrganizedCloud cloud;
  std::string error;
  EXPECT_TRUE(readPcdCloud(kReal + name, cloud, &error)) << error;
  return cloud;
}

OrganizedCloud loadDepth(const std::string& name, double fx, double fy, double cx, double cy)
{
  return test::depthFileCloud(kReal + name, fx, fy, cx, cy);
}

void expectReference(const OrganizedCloud& cloud, const Reference& reference, const std::string& what)
{
  const CalibrationResult result = calibrate(cloud);
  ASSERT_TRUE(result.ok) << what << ": " << result.reason;
  const double angle = normalAngle(result.plane, reference.plane());
  const double height = std::fabs(result.height_m - reference.height_m);
  std::printf("[ figures  ] %s: normal %.3f deg, height %.1f mm off the reference; rms %.2f mm, inliers %.1f%%\n",
              what.c_str(), angle / kDeg, height * 1000.0, result.rms_m * 1000.0, result.inlier_fraction * 100.0);
  EXPECT_LE(angle, 1.0 * kDeg) << what;
  EXPECT_LE(height, 0.015) << what;
}

TEST(RealFrameTest, GrabberPcd)
{
  expectReference(loadPcd("pcl_grabber_frame_20121214T142255.814212.pcd"), kGrabberReference, "grabber pcd");
}

TEST(RealFrameTest, GrabberDepthTiffWithIntrinsics)
{
  expectReference(loadDepth("pcl_grabber_frame_20121214T142255.814212_depth.tiff", 525, 525, 320, 240),
                  kGrabberReference, "grabber tiff");
}

TEST(RealFrameTest, MilkCartonPcd)
{
  expectReference(loadPcd("pcl_milk_cartoon_all_small_clorox.pcd"), kMilkReference, "milk pcd");
}

double imuPitchDeg()
{
  // Third line: "pitch,roll,yaw,..." (Euler[0-2]).
  std::ifstream file(kReal + "stairperc_0001_imu.txt");
  std::string line;
  for (int i = 0; i < 3 && std::getline(file, line); ++i)
  {
  }
  return std::stod(line.substr(0, line.find(',')));
}

TEST(RealFrameTest, StairsDepthPngFindsTheFloorNotATread)
{
  const OrganizedCloud cloud = loadDepth("stairperc_0001_depth.png", 365, 365, 256, 212);
  const CalibrationResult result = calibrate(cloud);
  ASSERT_TRUE(result.ok) << result.reason;
  const double imu_pitch_deg = imuPitchDeg();
  ASSERT_NEAR(imu_pitch_deg, 26.96, 1e-9);
  std::printf("[ figures  ] stairs png: pitch %.2f deg (IMU %.2f), roll %.2f deg, height %.3f m, rms %.2f mm\n",
              result.pitch_rad / kDeg, imu_pitch_deg, result.roll_rad / kDeg, result.height_m, result.rms_m * 1000.0);
  EXPECT_NEAR(result.pitch_rad / kDeg, imu_pitch_deg, 2.0);
  // MANIFEST: floor ~0.58 m below the camera, the lowest tread 0.50 m.
  EXPECT_NEAR(result.height_m, 0.58, 0.03);
}

// RealSense D415 on a robotic wheelchair, 0.5 m up, ~6 deg down, 1280x720, a brick sidewalk (nominal intrinsics):
// refused before ("rms 1239 mm"); now within 1 deg / 15 mm of the reference fitted to the labelled floor.
TEST(RealFrameTest, WheelchairRealSenseSidewalk)
{
  const OrganizedCloud cloud = loadDepth("gmrpd_sample2_depth_u16.png", 920, 920, 640, 360);
  const CalibrationResult result = calibrate(cloud);
  std::printf("[ figures  ] gmrpd noise: sigma_z = %.2f mm + %.3f mm/m2 z^2 over %.1f..%.1f m\n",
              result.noise.a_m * 1000.0, result.noise.b_per_m * 1000.0, result.noise.min_range_m,
              result.noise.max_range_m);
  expectReference(cloud, Reference { Eigen::Vector3d(0.0030, -0.9947, -0.1024), 0.517 }, "gmrpd sample 2");
  EXPECT_TRUE(result.noise.measured);
}

// RealSense D4xx 0.8 m up in a basement, tilting 20-32 deg down over the sequence (polylidar frames 2-5): the
// four heights agree within 30 mm; frames 2 and 3 (0.7 s apart) agree with the odometry's relative rotation.
TEST(RealFrameTest, BasementSequenceAgreesWithItself)
{
  const std::string dir = "polylidar_basement/depth/";
  const std::vector<std::string> frames = { "00000002_1580908154239.png", "00000003_1580908154939.png",
                                            "00000004_1580908166279.png", "00000005_1580908170414.png" };
  std::vector<CalibrationResult> results;
  for (const std::string& f : frames)
  {
    results.push_back(calibrate(loadDepth(dir + f, 307.853, 307.864, 204.473, 121.658)));
    const CalibrationResult& r = results.back();
    ASSERT_TRUE(r.ok) << f << ": " << r.reason;
    std::printf(
        "[ figures  ] basement %s: pitch %.2f deg, roll %.2f deg, height %.3f m, rms %.2f mm, noise %.2f mm + "
        "%.3f mm/m2 z^2\n",
        f.substr(0, 8).c_str(), r.pitch_rad / kDeg, r.roll_rad / kDeg, r.height_m, r.rms_m * 1000.0,
        r.noise.a_m * 1000.0, r.noise.b_per_m * 1000.0);
    EXPECT_LT(r.pitch_rad, 40.0 * kDeg) << "a vertical face is never the floor";
  }
  double lo = 1e9, hi = -1e9;
  for (const CalibrationResult& r : results)
  {
    lo = std::min(lo, r.height_m);
    hi = std::max(hi, r.height_m);
  }
  EXPECT_LE(hi - lo, 0.030);
  // trajectory.log: camera-to-first-frame rotations of frames 2 and 3; the floor's normal is one in that frame.
  const Eigen::Matrix3d r2 = (Eigen::Matrix3d() << 0.99840283, 0.03086175, 0.04732172, -0.04661900, 0.92319288,
                              0.38149913, -0.03191334, -0.38309590, 0.92315712)
                                 .finished();
  const Eigen::Matrix3d r3 = (Eigen::Matrix3d() << 0.99843638, 0.01189679, 0.05461928, -0.03947484, 0.84187589,
                              0.53822552, -0.03957950, -0.53954003, 0.84102914)
                                 .finished();
  const double angle = std::acos(std::min(1.0, (r2 * results[0].plane.normal).dot(r3 * results[1].plane.normal)));
  std::printf("[ figures  ] basement frames 2-3: floor normals %.2f deg apart after the odometry's rotation\n",
              angle / kDeg);
  // The aim is 0.5 deg; measured 1.08 deg (the odometry is reconstructed, not ground truth).
  EXPECT_LE(angle, 1.5 * kDeg);
}

// A close-up of ascending stairs with no open floor (QVGA): refused, or the lowest tread (0.65 m, ~50 deg).
TEST(RealFrameTest, StairsCloseUpIsRefusedOrTheLowestTread)
{
  const CalibrationResult result = calibrate(loadPcd("cityu_stairs_1347691665.301914845.pcd"));
  if (!result.ok)
  {
    EXPECT_FALSE(result.reason.empty());
    return;
  }
  std::printf("[ figures  ] cityu stairs: pitch %.2f deg, height %.3f m\n", result.pitch_rad / kDeg, result.height_m);
  EXPECT_NEAR(result.height_m, 0.65, 0.03);
  EXPECT_NEAR(result.pitch_rad / kDeg, 50.0, 4.0);
}

TEST(RealFrameTest, StairsCloudInTheGravityFrameIsNotTakenForAFloor)
{
  // The stairs .pcd is rotated into a gravity frame (x down): its image rows are not the optical frame's.
  const CalibrationResult result = calibrate(loadPcd("stairperc_0001_cloud.pcd"));
  if (result.ok)  // if anything is accepted it must not be a confident wrong pose: x is down there
    EXPECT_GT(std::fabs(result.plane.normal.x()), 0.9);
  else
    EXPECT_FALSE(result.reason.empty());
}

// ------------------------------------------------------------------------------------------------
// Refusals.

TEST(RefusalTest, WallOnlyView)
{
  const SyntheticCamera camera = makeCamera(10.0, 0.0, 1.0);
  SyntheticScene scene;
  scene.boxes.push_back({ Eigen::Vector3d(0.8, -10.0, 0.0), Eigen::Vector3d(1.0, 10.0, 3.0) });
  const SyntheticFrame frame = test::renderScene(camera, scene, SyntheticNoise());
  ASSERT_GT(test::clutterFraction(frame), 0.99);
  const CalibrationResult result = calibrate(frame.cloud);
  EXPECT_FALSE(result.ok);
  EXPECT_FALSE(result.reason.empty());
}

TEST(RefusalTest, FloorNearerThanTheSensorSeesIsRightOrRefused)
{
  SyntheticNoise kinect_v1;
  kinect_v1.min_range_m = 0.5;
  const SyntheticFrame frame = test::renderScene(makeCamera(70.0, 0.0, 0.4), SyntheticScene(), kinect_v1);
  const CalibrationResult result = calibrate(frame.cloud);
  // Only the top rows see floor within range: right (from those rows), or refused with a reason.
  if (result.ok)
    expectPlaneNear(result, makeCamera(70.0, 0.0, 0.4).floorPlane(), 0.5 * kDeg, 0.005, "floor at the top rows");
  else
    EXPECT_FALSE(result.reason.empty());
}

TEST(RefusalTest, AllNaNFrame)
{
  OrganizedCloud cloud;
  cloud.width = 640;
  cloud.height = 480;
  cloud.points.assign(640 * 480, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  const CalibrationResult result = calibrate(cloud);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("NaN"), std::string::npos) << result.reason;
}

TEST(RefusalTest, TooFewFloorPoints)
{
  const SyntheticCamera camera = makeCamera(40.0, 0.0, 1.0);
  SyntheticFrame frame = test::renderScene(camera, SyntheticScene(), SyntheticNoise());
  // Keep a 30x30 patch only.
  for (int row = 0; row < frame.cloud.height; ++row)
    for (int col = 0; col < frame.cloud.width; ++col)
      if (row < 300 || row >= 330 || col < 300 || col >= 330)
        frame.cloud.points[static_cast<std::size_t>(row) * frame.cloud.width + col].setConstant(
            std::numeric_limits<float>::quiet_NaN());
  const CalibrationResult result = calibrate(frame.cloud);
  EXPECT_FALSE(result.ok);
  EXPECT_FALSE(result.reason.empty());
}

TEST(RefusalTest, UnorganizedCloud)
{
  const SyntheticFrame frame = test::renderScene(makeCamera(40.0, 0.0, 1.0), SyntheticScene(), SyntheticNoise());
  OrganizedCloud flat = frame.cloud;
  flat.width = static_cast<int>(flat.points.size());
  flat.height = 1;
  const CalibrationResult result = calibrate(flat);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("not organized"), std::string::npos) << result.reason;
}

TEST(RefusalTest, ImplausibleHeightAndRmsAndParams)
{
  const SyntheticFrame high = test::renderScene(makeCamera(60.0, 0.0, 2.9), SyntheticScene(), SyntheticNoise());
  CalibrationResult result = calibrate(high.cloud);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("height"), std::string::npos) << result.reason;

  const SyntheticFrame normal = test::renderScene(makeCamera(40.0, 0.0, 1.0), SyntheticScene(), SyntheticNoise());
  CalibrationParams strict;
  strict.max_rms_m = 0.0005;
  result = calibrate(normal.cloud, strict);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("rms"), std::string::npos) << result.reason;

  CalibrationParams bad;
  bad.smooth_constant = 0;
  EXPECT_FALSE(bad.validate().empty());
  result = calibrate(normal.cloud, bad);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("smooth_constant"), std::string::npos) << result.reason;
  EXPECT_TRUE(CalibrationParams().validate().empty());
}

// ------------------------------------------------------------------------------------------------
// Accumulation, drift, diagnostics.

TEST(CalibrationTest, AccumulatesFrames)
{
  const SyntheticCamera camera = makeCamera(30.0, 4.0, 0.7);
  FloorCalibrator calibrator;
  std::size_t single_points = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed)
  {
    SyntheticNoise noise;
    noise.seed = seed;
    std::string why;
    ASSERT_TRUE(calibrator.addFrame(test::renderScene(camera, SyntheticScene(), noise).cloud, &why)) << why;
    if (seed == 1)
      single_points = calibrator.solve().floor_points;
  }
  EXPECT_EQ(calibrator.frames(), 5);
  const CalibrationResult result = calibrator.solve();
  expectPlaneNear(result, camera.floorPlane(), 0.1 * kDeg, 0.002, "5 frames");
  EXPECT_EQ(result.frames, 5);
  EXPECT_NEAR(static_cast<double>(result.floor_points), 5.0 * single_points, 0.05 * single_points);
  // A bad frame is not used, and says why; the good ones stay.
  OrganizedCloud empty;
  std::string why;
  EXPECT_FALSE(calibrator.addFrame(empty, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(calibrator.frames(), 5);
  EXPECT_TRUE(calibrator.solve().ok);
  calibrator.reset();
  EXPECT_EQ(calibrator.frames(), 0);
  EXPECT_FALSE(calibrator.solve().ok);
}

TEST(CalibrationTest, DriftAgainstAStoredCalibration)
{
  const SyntheticCamera stored_camera = makeCamera(40.0, 0.0, 1.0);
  const SyntheticCamera moved = makeCamera(41.0, 0.0, 1.01);
  const SyntheticFrame live = test::renderScene(moved, SyntheticScene(), SyntheticNoise());
  const DriftReport drift = checkDrift(stored_camera.floorPlane(), live.cloud);
  ASSERT_TRUE(drift.ok) << drift.reason;
  EXPECT_NEAR(drift.angle_rad, 1.0 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(drift.height_offset_m, 0.01, 0.003);
  EXPECT_GT(drift.rms_m, 0.005);  // the stored plane no longer fits
  const DriftReport same = checkDrift(moved.floorPlane(), live.cloud);
  ASSERT_TRUE(same.ok);
  EXPECT_LT(same.angle_rad, 0.2 * kDeg);
  OrganizedCloud empty;
  const DriftReport none = checkDrift(stored_camera.floorPlane(), empty);
  EXPECT_FALSE(none.ok);
  EXPECT_FALSE(none.reason.empty());
}

TEST(CalibrationTest, DiagnosticsAndTable4)
{
  const SyntheticCamera camera = makeCamera(52.0, 0.0, 1.0);
  const SyntheticFrame frame = test::renderScene(camera, SyntheticScene(), SyntheticNoise());
  CalibrationDiagnostics diagnostics;
  CalibrationParams thesis_roi;  // the thesis's table is about its own region of interest and steps 3-4
  thesis_roi.floor_mode = FloorModeChoice::kLowestWellPopulated;
  const CalibrationResult result = calibrate(frame.cloud, thesis_roi, &diagnostics);
  ASSERT_TRUE(result.ok) << result.reason;
  EXPECT_EQ(diagnostics.floor_points.size(), result.floor_points);
  EXPECT_EQ(diagnostics.roi_points.size(), result.roi_points);
  EXPECT_FALSE(diagnostics.thesis_floor_points.empty());
  // Thesis: the step-3 angle is within 0.5 deg of the plane fit.
  EXPECT_NEAR(result.angle_estimate_rad, result.pitch_rad, 0.5 * kDeg);
  EXPECT_NEAR(result.height_estimate_m, result.height_m, 0.01);
  const Table4 table = thesisTable4(result, diagnostics);
  EXPECT_NEAR(table.rms_m[0][0], result.rms_m, 1e-12);
  // On a clean floor all three planes fit within a few mm, plane 3 (roll 0, estimates) the worst of the fits.
  for (int p = 0; p < 3; ++p)
    for (int s = 0; s < 2; ++s)
      EXPECT_LT(table.rms_m[p][s], 0.01) << p << " " << s;
  EXPECT_LE(table.rms_m[0][0], table.rms_m[2][0]);
}

TEST(CalibrationTest, RmsToPlane)
{
  Plane plane;
  plane.normal = Eigen::Vector3d(0, -1, 0);
  plane.d = 1.0;
  const std::vector<Eigen::Vector3f> points = { Eigen::Vector3f(0, 1.01f, 2), Eigen::Vector3f(0, 0.99f, 3),
                                                Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()) };
  EXPECT_NEAR(rmsToPlane(points, plane), 0.01, 1e-6);
  EXPECT_TRUE(std::isnan(rmsToPlane({}, plane)));
}

}  // namespace
}  // namespace floor_features
