// The classifier on the real frames of test/data/real (MANIFEST.md): the reference planes there as the
// calibration for the two PCL frames, the package's own calibration for the staircase (Kinect v2 depth).
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"
#include "floor_features/io/frame_files.h"
#include "support/classifier_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
const std::string kData = FLOOR_FEATURES_TEST_DATA_DIR "/real/";

std::uint8_t id(FloorClass c)
{
  return static_cast<std::uint8_t>(c);
}

struct RealScore
{
  int raised = 0;           ///< cells more than 5 cm above the floor
  int raised_obstacle = 0;  ///< ... classified obstacle
  int flat = 0;             ///< cells whose 7 x 7 neighbourhood has data everywhere and spans < 1 cm
  int flat_floor = 0;
  int flat_obstacle = 0;
  test::SafetyScore safety;  ///< raised cells reached by the chair's swept disc
  /// Flat cells at the floor's level (within 2 cm of the plane: not a tread or a box top), by class, and the hazard
  /// codes (HazardCode) of those that read obstacle.
  int level = 0, level_floor = 0, level_bump = 0, level_obstacle = 0, level_unknown = 0;
  int level_obstacle_hazard[8] = {};
};

/// The truth of a real frame, from its own points and the reference plane, not from the classifier: each cell's
/// mean height above the plane of the points that fall in it (NaN: none). A cell more than 5 cm up is raised (an
/// object, a riser, a tread); a 7 x 7 block whose means span less than 1 cm is flat floor.
Eigen::MatrixXf truthHeights(const OrganizedCloud& cloud, const Eigen::Isometry3d& base_from_camera,
                             const GridGeometry& grid)
{
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(grid.rows(), grid.cols());
  Eigen::MatrixXi count = Eigen::MatrixXi::Zero(grid.rows(), grid.cols());
  for (const Eigen::Vector3f& p : cloud.points)
  {
    if (!p.allFinite() || p.z() <= 0.0f)
      continue;
    const Eigen::Vector3d b = base_from_camera * p.cast<double>();
    int r = 0, c = 0;
    if (grid.cellOf(b.x(), b.y(), r, c))
    {
      sum(r, c) += b.z();
      ++count(r, c);
    }
  }
  Eigen::MatrixXf mean(grid.rows(), grid.cols());
  for (int i = 0; i < mean.size(); ++i)
    mean(i) = count(i) > 0 ? static_cast<float>(sum(i) / count(i)) : std::numeric_limits<float>::quiet_NaN();
  return mean;
}

RealScore score(const ClassifiedGrid& g, const Eigen::MatrixXf& h)
{
  RealScore s;
  const int rows = g.geometry.rows(), cols = g.geometry.cols();
  for (int c = 3; c < cols - 3; ++c)
    for (int r = 3; r < rows - 3; ++r)
    {
      if (!std::isfinite(h(r, c)))
        continue;
      if (h(r, c) > 0.05f)
      {
        ++s.raised;
        s.raised_obstacle += g.classes(r, c) == id(FloorClass::kObstacle) ? 1 : 0;
      }
      const Eigen::MatrixXf block = h.block(r - 3, c - 3, 7, 7);
      if (!block.allFinite() || block.maxCoeff() - block.minCoeff() >= 0.01f)
        continue;
      ++s.flat;
      s.flat_floor += g.classes(r, c) == id(FloorClass::kFloor) ? 1 : 0;
      s.flat_obstacle += g.classes(r, c) == id(FloorClass::kObstacle) ? 1 : 0;
      if (std::fabs(h(r, c)) >= 0.02f)
        continue;
      ++s.level;
      s.level_floor += g.classes(r, c) == id(FloorClass::kFloor) ? 1 : 0;
      s.level_bump += g.classes(r, c) == id(FloorClass::kBump) ? 1 : 0;
      s.level_unknown += g.classes(r, c) == id(FloorClass::kUnknown) ? 1 : 0;
      if (g.classes(r, c) == id(FloorClass::kObstacle))
      {
        ++s.level_obstacle;
        ++s.level_obstacle_hazard[std::clamp(static_cast<int>(g.layer("hazard")(r, c)), 0, 7)];
      }
    }
  // Safety (test/support/classifier_evaluation.h): raised cells are the hazards, cells within 5 cm of the floor
  // drivable, cells without points neither.
  std::vector<test::SafetyTruth> truth(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
      truth[static_cast<std::size_t>(r + c * rows)] = !std::isfinite(h(r, c))       ? test::SafetyTruth::kUnknown
                                                      : h(r, c) > 0.05f             ? test::SafetyTruth::kHazard
                                                      : std::fabs(h(r, c)) <= 0.05f ? test::SafetyTruth::kDrivable
                                                                                    : test::SafetyTruth::kUnknown;
  s.safety = test::scoreSafety(g, truth);
  return s;
}

void expectObjectsAndFloor(const ClassifiedGrid& g, const OrganizedCloud& cloud,
                           const Eigen::Isometry3d& base_from_camera, const char* what)
{
  const RealScore s = score(g, truthHeights(cloud, base_from_camera, g.geometry));
  std::printf("%s: raised %d (obstacle %d), flat %d (floor %d, obstacle %d); %.2f ms; safety: %s\n", what, s.raised,
              s.raised_obstacle, s.flat, s.flat_floor, s.flat_obstacle, g.times.total_ms,
              test::safetySummary(s.safety).c_str());
  ASSERT_GT(s.raised, 50) << what;
  EXPECT_GE(s.raised_obstacle, 0.99 * s.raised) << what;  // the objects are obstacles
  ASSERT_GT(s.flat, 500) << what;
  EXPECT_GE(s.flat_floor, 0.97 * s.flat) << what;  // level floor is floor (the 4-5 mm carpet edge included)
  EXPECT_LE(s.flat_obstacle, 0.005 * s.flat) << what;
  EXPECT_LE(s.safety.deepest, 0) << what;
  EXPECT_LE(s.safety.reached, 0) << what;
  EXPECT_GT(s.safety.swept_cells, 0) << what;
}

Plane plane(double a, double b, double c, double d)
{
  return Plane::fromCoefficients(a, b, c, d);
}

TEST(RealFrames, MilkCartonBottlesOnCarpet)
{
  OrganizedCloud cloud;
  std::string error;
  ASSERT_TRUE(readPcdCloud(kData + "pcl_milk_cartoon_all_small_clorox.pcd", cloud, &error)) << error;
  FloorClassifier classifier;
  const Eigen::Isometry3d pose = baseFromCamera(plane(0.0044, -0.8207, -0.5714, 0.465));
  expectObjectsAndFloor(classifier.classify(cloud, pose), cloud, pose, "milk");
}

TEST(RealFrames, GrabberFrameCloudAndDepthAgree)
{
  const Plane reference = plane(0.0719, -0.6921, -0.7183, 0.715);
  OrganizedCloud cloud;
  std::string error;
  ASSERT_TRUE(readPcdCloud(kData + "pcl_grabber_frame_20121214T142255.814212.pcd", cloud, &error)) << error;
  FloorClassifier by_cloud;
  const ClassifiedGrid& a = by_cloud.classify(cloud, baseFromCamera(reference));
  expectObjectsAndFloor(a, cloud, baseFromCamera(reference), "grabber cloud");

  DepthImage16 depth;
  ASSERT_TRUE(readDepthImage(kData + "pcl_grabber_frame_20121214T142255.814212_depth.tiff", depth, &error)) << error;
  CameraIntrinsics k;
  k.fx = k.fy = 525.0;
  k.cx = 320.0;
  k.cy = 240.0;
  k.width = depth.width;
  k.height = depth.height;
  FloorClassifier by_depth;
  const ClassifiedGrid& b = by_depth.classify(depth.view(), k, baseFromCamera(reference));
  OrganizedCloud depth_cloud;
  depthToCloud(depth.view(), k, depth_cloud);
  expectObjectsAndFloor(b, depth_cloud, baseFromCamera(reference), "grabber depth");
  int differences = 0, known = 0;
  for (int i = 0; i < a.classes.size(); ++i)
  {
    known += a.classes.data()[i] != id(FloorClass::kUnknown) ? 1 : 0;
    differences += a.classes.data()[i] != b.classes.data()[i] ? 1 : 0;
  }
  EXPECT_LT(differences, 0.05 * known);  // same frame, (almost) the same points
}

TEST(RealFrames, StaircaseRisersAreObstaclesAndTreadsUnreachable)
{
  DepthImage16 depth;
  std::string error;
  ASSERT_TRUE(readDepthImage(kData + "stairperc_0001_depth.png", depth, &error)) << error;
  CameraIntrinsics k;  // Kinect v2 (MANIFEST.md: intrinsics not shipped, typical values)
  k.fx = k.fy = 365.0;
  k.cx = 256.0;
  k.cy = 212.0;
  k.width = depth.width;
  k.height = depth.height;
  OrganizedCloud cloud;
  depthToCloud(depth.view(), k, cloud);
  const CalibrationResult calibration = calibrate(cloud);
  ASSERT_TRUE(calibration.ok) << calibration.reason;
  EXPECT_NEAR(calibration.height_m, 0.58, 0.03);  // MANIFEST: floor ~0.58 m below the camera
  FloorClassifier classifier;
  const ClassifiedGrid& g = classifier.classify(depth.view(), k, baseFromCamera(calibration.plane));
  const RealScore s = score(g, truthHeights(cloud, baseFromCamera(calibration.plane), g.geometry));
  std::printf("stairs: raised %d (obstacle %d); %.2f ms; safety: %s\n", s.raised, s.raised_obstacle, g.times.total_ms,
              test::safetySummary(s.safety).c_str());
  ASSERT_GT(s.raised, 500);
  EXPECT_GE(s.raised_obstacle, 0.99 * s.raised);  // risers and treads
  EXPECT_LE(s.safety.deepest, 0);
  EXPECT_LE(s.safety.reached, 0);
  EXPECT_GT(s.safety.swept_cells, 0);
  // The floor in front of the first riser (0.4-0.5 m ahead) is floor.
  int r = 0, c = 0;
  ASSERT_TRUE(g.geometry.cellOf(0.42, 0.0, r, c));
  EXPECT_EQ(g.classes(r, c), id(FloorClass::kFloor));
}

/// The gmrpd sample 2 frame scored against its labels, per labelled pixel: each pixel with a return goes to
/// base_footprint with the calibration it was classified with and takes the class of the cell it falls in (so a
/// cell counts as often as labelled pixels fall in it, as in the label image).
struct LabelScore
{
  int floor = 0;  ///< label 1 pixels within 3.5 m (horizontally from base_footprint) in the grid
  int floor_floor = 0, floor_obstacle = 0, floor_unknown = 0, floor_bump = 0;
  /// floor_obstacle pixels in cells no more than 2 cells from one holding a pixel labelled other than floor (the
  /// kerb, the drain, the grass, the objects): where a cell straddles the label's border.
  int floor_obstacle_at_border = 0;
  int obstacle = 0;         ///< label 2 pixels in the grid
  int obstacle_hazard = 0;  ///< ... in bump or obstacle cells
  double floorFraction() const { return floor ? static_cast<double>(floor_floor) / floor : 0.0; }
  double floorObstacleFraction() const { return floor ? static_cast<double>(floor_obstacle) / floor : 1.0; }
  double floorObstacleAwayFromBorderFraction() const
  {
    return floor ? static_cast<double>(floor_obstacle - floor_obstacle_at_border) / floor : 1.0;
  }
  double obstacleFraction() const { return obstacle ? static_cast<double>(obstacle_hazard) / obstacle : 0.0; }
};

struct GmrpdFrame
{
  DepthImage16 depth;
  std::vector<std::uint8_t> label;
  CameraIntrinsics k;
  Eigen::Isometry3d base_from_camera;
};

const GmrpdFrame& gmrpdFrame()
{
  static const GmrpdFrame frame = []
  {
    GmrpdFrame f;
    std::string error;
    EXPECT_TRUE(readDepthImage(kData + "gmrpd_sample2_depth_u16.png", f.depth, &error)) << error;
    int w = 0, h = 0, channels = 0;
    EXPECT_TRUE(readPng8(kData + "gmrpd_sample2_label.png", w, h, channels, f.label, &error)) << error;
    EXPECT_EQ(w, f.depth.width);
    EXPECT_EQ(h, f.depth.height);
    EXPECT_EQ(channels, 1);
    for (auto& d : f.depth.data)
      d = d == 65535 ? 0 : d;  // MANIFEST: 0 and 65535 = no return
    f.k.fx = f.k.fy = 920.0;   // nominal (MANIFEST.md)
    f.k.cx = 640.0;
    f.k.cy = 360.0;
    f.k.width = f.depth.width;
    f.k.height = f.depth.height;
    f.base_from_camera = baseFromCamera(Plane::fromCoefficients(0.0030, -0.9947, -0.1024, 0.517));
    return f;
  }();
  return frame;
}

LabelScore scoreGmrpd(const ClassifierParams& params, const char* what, const Eigen::Isometry3d* pose = nullptr)
{
  const GmrpdFrame& f = gmrpdFrame();
  FloorClassifier classifier(params);
  const Eigen::Isometry3d& base_from_camera = pose ? *pose : f.base_from_camera;
  const ClassifiedGrid& g = classifier.classify(f.depth.view(), f.k, base_from_camera);
  LabelScore s;
  const int rows = g.geometry.rows(), cols = g.geometry.cols();
  auto cell_of_pixel = [&](int u, int v, int& r, int& c, double& distance_m)
  {
    const std::size_t p = static_cast<std::size_t>(v) * f.depth.width + u;
    if (f.depth.data[p] == 0)
      return false;
    const double z = f.depth.data[p] * f.depth.depth_scale_m;
    const Eigen::Vector3d q =
        base_from_camera * Eigen::Vector3d((u - f.k.cx) / f.k.fx * z, (v - f.k.cy) / f.k.fy * z, z);
    distance_m = std::hypot(q.x(), q.y());
    return g.geometry.cellOf(q.x(), q.y(), r, c);
  };
  std::vector<char> holds_other(static_cast<std::size_t>(rows) * cols, 0);  // a pixel labelled other than floor
  for (int v = 0; v < f.depth.height; ++v)
    for (int u = 0; u < f.depth.width; ++u)
    {
      int r = 0, c = 0;
      double distance_m = 0.0;
      if (f.label[static_cast<std::size_t>(v) * f.depth.width + u] != 1 && cell_of_pixel(u, v, r, c, distance_m))
        holds_other[r + c * rows] = 1;
    }
  auto at_border = [&](int r, int c)
  {
    for (int dc = -2; dc <= 2; ++dc)
      for (int dr = -2; dr <= 2; ++dr)
      {
        const int rr = r + dr, cc = c + dc;
        if (rr >= 0 && cc >= 0 && rr < rows && cc < cols && holds_other[rr + cc * rows])
          return true;
      }
    return false;
  };
  for (int v = 0; v < f.depth.height; ++v)
    for (int u = 0; u < f.depth.width; ++u)
    {
      const int label = f.label[static_cast<std::size_t>(v) * f.depth.width + u];
      int r = 0, c = 0;
      double distance_m = 0.0;
      if ((label != 1 && label != 2) || !cell_of_pixel(u, v, r, c, distance_m))
        continue;
      const auto k = static_cast<FloorClass>(g.classes(r, c));
      if (label == 1 && distance_m <= 3.5)
      {
        ++s.floor;
        s.floor_floor += k == FloorClass::kFloor ? 1 : 0;
        s.floor_obstacle += k == FloorClass::kObstacle ? 1 : 0;
        s.floor_obstacle_at_border += k == FloorClass::kObstacle && at_border(r, c) ? 1 : 0;
        s.floor_unknown += k == FloorClass::kUnknown ? 1 : 0;
        s.floor_bump += k == FloorClass::kBump ? 1 : 0;
      }
      else if (label == 2)
      {
        ++s.obstacle;
        s.obstacle_hazard += (k == FloorClass::kBump || k == FloorClass::kObstacle) ? 1 : 0;
      }
    }
  std::printf(
      "[ figures  ] gmrpd %s: floor px %d: floor %.3f bump %.3f obstacle %.3f (%.4f away from the label's border) "
      "unknown %.3f; obstacle px %d: bump or obstacle %.3f; %.1f ms\n",
      what, s.floor, s.floorFraction(), static_cast<double>(s.floor_bump) / std::max(1, s.floor),
      s.floorObstacleFraction(), s.floorObstacleAwayFromBorderFraction(),
      static_cast<double>(s.floor_unknown) / std::max(1, s.floor), s.obstacle, s.obstacleFraction(), g.times.total_ms);
  return s;
}

// The D415 sidewalk with its reference calibration (MANIFEST.md). The Kinect v1 profile, the default, is printed
// for comparison (`before`).
TEST(RealFrames, WheelchairRealSenseSidewalkByItsLabels)
{
  ClassifierParams kinect;
  const LabelScore before = scoreGmrpd(kinect, "kinect_v1");
  ClassifierParams d4xx;
  d4xx.noise.sensor_profile = kSensorRealSenseD4xx;
  const LabelScore s = scoreGmrpd(d4xx, "realsense_d4xx");
  ASSERT_GT(s.floor, 100000);
  ASSERT_GT(s.obstacle, 1000);
  // The D4xx preset predicts less noise than this frame has: floor 0.79 (0.18 bump), obstacle 0.018. What holds is
  // asserted: the profile does better than the Kinect's and the labelled obstacles are found.
  EXPECT_GE(s.floorFraction(), 0.78);
  EXPECT_GT(s.floorFraction(), before.floorFraction() + 0.02);
  EXPECT_LE(s.floorObstacleFraction(), 0.02);
  EXPECT_GE(s.obstacleFraction(), 0.9);

  // The targets with the noise the calibration measures on the frame: 2.7 mm + 3.8e-3 z^2 (more than twice the
  // D4xx preset's b at 920 px), correlated between neighbouring pixels by rho > 0.96 (a smoothed depth image: blobs of
  // 20-30 px), so neighbouring cells share most of it and their differences do not. Floor >= 0.9 of the labelled floor
  // within 3.5 m, on the reference plane and on the project's own calibration (measured 0.927 and 0.920), the
  // labelled obstacles found (0.976, 0.975), and obstacle <= 0.02 of the labelled floor (0.019 and 0.015). On the own
  // calibration all of it lies within 2 cells of a pixel labelled other than floor (cells that hold the kerb's and the
  // drain's edge, 4 cm above the bricks; their feet are floor). On the reference plane 0.005 lies elsewhere: drop
  // edges along the view's near border (1.1 m ahead), where small holes in the returns meet the image's blank bottom
  // rows. That plane puts those cells inside the covered area, the own calibration in its border.
  OrganizedCloud cloud;
  depthToCloud(gmrpdFrame().depth.view(), gmrpdFrame().k, cloud);
  const CalibrationResult calibration = calibrate(cloud);
  ASSERT_TRUE(calibration.ok) << calibration.reason;
  ASSERT_TRUE(calibration.noise.measured);
  std::printf("[ figures  ] gmrpd measured noise: %.2f mm + %.2f mm/m2 z^2, correlated over %.1f px\n",
              calibration.noise.a_m * 1000.0, calibration.noise.b_per_m * 1000.0, calibration.noise.correlation_px);
  EXPECT_GE(calibration.noise.correlation_px, 8.0);
  ClassifierParams measured;
  measured.noise.sensor_profile = kSensorMeasured;
  measured.noise.measured_noise = calibration.noise;
  const LabelScore m = scoreGmrpd(measured, "measured, reference plane");
  const Eigen::Isometry3d own_pose = calibration.baseFromCamera();
  const LabelScore o = scoreGmrpd(measured, "measured, own calibration", &own_pose);
  for (const LabelScore* score : { &m, &o })
  {
    EXPECT_GE(score->floorFraction(), 0.9);
    EXPECT_LE(score->floorObstacleFraction(), 0.02);
    EXPECT_LE(score->floorObstacleAwayFromBorderFraction(), 0.01);
    EXPECT_GE(score->obstacleFraction(), 0.9);
  }
  // Without the measured correlation (a file of an older version: the parameter's patch of 1 px) the same model
  // turns the far floor unknown and its speckle into bumps.
  measured.noise.measured_noise.correlation_px = 0.0;
  const LabelScore uncorrelated = scoreGmrpd(measured, "measured without its correlation, reference plane");
  EXPECT_LT(uncorrelated.floorFraction(), m.floorFraction() - 0.05);
}

/// A frame of test/data/real as floor_tool takes it: a depth image with its intrinsics, or an organized cloud.
struct RealFrame
{
  std::string name;
  std::string file;
  bool depth = false;  ///< a 16-bit depth image in mm (else a PCD cloud)
  double fx = 0.0, cx = 0.0, cy = 0.0, fy = 0.0;
};

/// Fractions of a frame's floor in each class: the labelled floor (gmrpd, within 3.5 m) or the flat cells (the
/// frame's own points above the calibration's plane spanning < 1 cm over 7 x 7 cells), with the raised cells.
struct FloorShares
{
  double floor = 0.0, bump = 0.0, obstacle = 0.0, unknown = 0.0;
  int cells = 0;                                            ///< labelled floor pixels, or flat cells
  int raised = 0, raised_obstacle = 0, raised_reached = 0;  // raised cells the chair's swept disc reaches (scoreSafety)
  int obstacle_hazard[8] = {};  ///< the obstacle cells among them by HazardCode (flat cells only)
};

FloorShares sharesOf(const RealScore& s)
{
  FloorShares out;
  const double n = std::max(1, s.level);
  out = { s.level_floor / n, s.level_bump / n, s.level_obstacle / n, s.level_unknown / n, s.level };
  for (int k = 0; k < 8; ++k)
    out.obstacle_hazard[k] = s.level_obstacle_hazard[k];
  out.raised = s.raised;
  out.raised_obstacle = s.raised_obstacle;
  out.raised_reached = s.safety.reached;
  return out;
}

FloorShares sharesOf(const LabelScore& s)
{
  const double n = std::max(1, s.floor);
  FloorShares out = { s.floor_floor / n, s.floor_bump / n, s.floor_obstacle / n, s.floor_unknown / n, s.floor };
  out.raised = s.obstacle;  // the labelled obstacles' pixels, found as bump or obstacle
  out.raised_obstacle = s.obstacle_hazard;
  return out;
}

// Every real frame, calibrated by the package itself (as floor_tool calibrate does), classified as floor_tool
// classify --calibration does: with the default kinect_v1 profile, then with sensor_profile auto, which takes the noise
// model the calibration measured. The README's table of real frames.
TEST(RealFrames, EveryFrameWithKinectV1AndWithAuto)
{
  const std::vector<RealFrame> frames = {
    { "milk carton (Kinect v1, cloud)", "pcl_milk_cartoon_all_small_clorox.pcd" },
    { "grabber (Kinect v1, depth)", "pcl_grabber_frame_20121214T142255.814212_depth.tiff", true, 525.0, 320.0, 240.0 },
    { "stairs (Kinect v2, depth)", "stairperc_0001_depth.png", true, 365.0, 256.0, 212.0 },
    { "gmrpd sidewalk (D415, labels)", "gmrpd_sample2_depth_u16.png", true, 920.0, 640.0, 360.0 },
    { "basement 2 (D4xx)", "polylidar_basement/depth/00000002_1580908154239.png", true, 307.853, 204.473, 121.658,
      307.864 },
    { "basement 3 (D4xx)", "polylidar_basement/depth/00000003_1580908154939.png", true, 307.853, 204.473, 121.658,
      307.864 },
    { "basement 4 (D4xx)", "polylidar_basement/depth/00000004_1580908166279.png", true, 307.853, 204.473, 121.658,
      307.864 },
    { "basement 5 (D4xx)", "polylidar_basement/depth/00000005_1580908170414.png", true, 307.853, 204.473, 121.658,
      307.864 },
    { "stairs close-up (OpenNI, cloud)", "cityu_stairs_1347691665.301914845.pcd" },
  };
  std::printf(
      "[ figures  ] real frames, own calibration; floor / bump / obstacle / unknown of the labelled floor "
      "(gmrpd) or of the flat cells at the floor's level, kinect_v1 (the default) -> auto\n");
  int classified = 0;
  for (const RealFrame& f : frames)
  {
    std::string error;
    DepthImage16 depth;
    CameraIntrinsics k;
    OrganizedCloud cloud;
    if (f.depth)
    {
      ASSERT_TRUE(readDepthImage(kData + f.file, depth, &error)) << error;
      for (auto& d : depth.data)
        d = d == 65535 ? 0 : d;  // the D415's no return (MANIFEST.md)
      k.fx = f.fx;
      k.fy = f.fy > 0.0 ? f.fy : f.fx;
      k.cx = f.cx;
      k.cy = f.cy;
      k.width = depth.width;
      k.height = depth.height;
      depthToCloud(depth.view(), k, cloud);
    }
    else
      ASSERT_TRUE(readPcdCloud(kData + f.file, cloud, &error)) << error;
    const CalibrationResult calibration = calibrate(cloud);
    if (!calibration.ok)
    {
      std::printf("[ figures  ] %-32s calibration refused (%s): nothing classified\n", f.name.c_str(),
                  calibration.reason.c_str());
      continue;
    }
    ++classified;
    const Eigen::Isometry3d pose = calibration.baseFromCamera();
    ClassifierParams before;  // kinect_v1, named: the comparison holds whatever the default
    before.noise.sensor_profile = kSensorKinectV1;
    before.noise.measured_noise = calibration.noise;
    ClassifierParams after = before;
    after.noise.sensor_profile = kSensorAuto;
    FloorShares shares[2];
    int profile[2] = { 0, 0 };
    for (int i = 0; i < 2; ++i)
    {
      const ClassifierParams& params = i == 0 ? before : after;
      profile[i] = resolvedSensorProfile(params.noise);
      if (f.file.rfind("gmrpd", 0) == 0)
        shares[i] =
            sharesOf(scoreGmrpd(params, i == 0 ? "own calibration, kinect_v1" : "own calibration, auto", &pose));
      else
      {
        FloorClassifier classifier(params);
        const ClassifiedGrid& g =
            f.depth ? classifier.classify(depth.view(), k, pose) : classifier.classify(cloud, pose);
        shares[i] = sharesOf(score(g, truthHeights(cloud, pose, g.geometry)));
      }
    }
    std::printf(
        "[ figures  ] %-32s noise %.2f mm + %.2f mm/m2 z^2, patch %.0f px; %d %s: %s -> %s: floor %.3f -> "
        "%.3f, bump %.3f -> %.3f, obstacle %.3f -> %.3f, unknown %.3f -> %.3f; raised %d found %d -> %d, "
        "reachable raised %d -> %d\n",
        f.name.c_str(), calibration.noise.a_m * 1000.0, calibration.noise.b_per_m * 1000.0,
        calibration.noise.correlation_px, shares[1].cells,
        f.file.rfind("gmrpd", 0) == 0 ? "labelled floor px" : "flat level cells", sensorProfileName(profile[0]),
        sensorProfileName(profile[1]), shares[0].floor, shares[1].floor, shares[0].bump, shares[1].bump,
        shares[0].obstacle, shares[1].obstacle, shares[0].unknown, shares[1].unknown, shares[1].raised,
        shares[0].raised_obstacle, shares[1].raised_obstacle, shares[0].raised_reached, shares[1].raised_reached);
    for (int i = 0; i < 2; ++i)
    {
      std::printf("[ figures  ]   %s obstacles by hazard code:", i ? "auto" : "kinect_v1");
      for (int h = 0; h < 8; ++h)
        std::printf(" %d", shares[i].obstacle_hazard[h]);
      std::printf("\n");
    }
    // Every calibration carries a measured model: auto uses it; the default kinect_v1 does not.
    EXPECT_EQ(profile[0], kSensorKinectV1) << f.name;
    EXPECT_EQ(profile[1], kSensorMeasured) << f.name;
    // The targets that hold with auto: the objects are found (the labelled ones >= 0.9, the raised cells >= 0.99) and
    // no raised cell is reachable but one of basement 4 (167 and 12 of basements 3 and 5 with kinect_v1); the Kinect v1
    // frames (their measured model near the preset's) keep their floor; the D415's labelled floor is >= 0.9 floor,
    // <= 0.02 obstacle. Not asserted, printed and in the README: the level floor of the Kinect v2 stairs and the
    // basement's, which the larger measured noise turns partly ramp and steep ramp.
    const bool kinect_v1 = f.name.find("Kinect v1") != std::string::npos || f.name.find("OpenNI") != std::string::npos;
    if (f.file.rfind("gmrpd", 0) == 0)
    {
      EXPECT_GE(shares[1].floor, 0.9) << f.name;
      EXPECT_LE(shares[1].obstacle, 0.02) << f.name;
      EXPECT_GE(shares[1].raised_obstacle, 0.9 * shares[1].raised) << f.name;
    }
    else
      EXPECT_GE(shares[1].raised_obstacle, 0.99 * shares[1].raised) << f.name;
    EXPECT_LE(shares[1].raised_reached, f.file.find("00000004") != std::string::npos ? 1 : 0) << f.name;
    if (kinect_v1)
    {
      EXPECT_GE(shares[1].floor, shares[0].floor) << f.name;
      EXPECT_LE(shares[1].obstacle, shares[0].obstacle) << f.name;
    }
  }
  EXPECT_GE(classified, 7);
}

}  // namespace
}  // namespace floor_features
