// Every real frame of test/data/real against its own hand-made truth (test/support/real_frame_truth.h, the frames'
// *.truth.yaml, test/data/real/README.md): calibrated by the package from the frame, as `floor_tool calibrate` does,
// classified with the default settings and that calibration's noise model, as `floor_tool classify --calibration`
// does, and scored per labelled pixel: the labelled floor within 3.5 m by class, the labelled obstacles (more than
// bump_max_height up) in obstacle cells, and the hazard cells the chair's swept disc reaches (scoreSafety). A hazard
// cell holds an obstacle pixel 5 cm or more up (what the classifier calls an obstacle whatever its shape) or a drop
// pixel 5 cm or more down; cells whose highest obstacle pixels stand between bump_max_height and 5 cm (an object's
// foot, the smear of a hole-filled depth image, noise over bump_max_height) are neither hazard nor drivable. Every
// hazard cell counts, the edge cells beside the floor included: a tolerance of 0 cells. RealFramesTable prints the
// README's table (scripts/real_frames_table.sh).
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "support/real_frame_truth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
const std::string kData = FLOOR_FEATURES_TEST_DATA_DIR "/real/";

/// A frame as floor_tool takes it: read, its truth, the package's own calibration from it.
struct FrameRun
{
  test::RealFrameData frame;
  CalibrationResult calibration;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< the calibration's
};

/// Each frame once per test binary (reading and calibrating a 1280x720 frame takes a while).
const FrameRun& frameRun(const std::string& yaml)
{
  static std::map<std::string, std::unique_ptr<FrameRun>> runs;
  std::unique_ptr<FrameRun>& run = runs[yaml];
  if (!run)
  {
    run = std::make_unique<FrameRun>();
    std::string error;
    EXPECT_TRUE(test::loadRealFrame(kData + yaml, run->frame, &error)) << error;
    run->calibration = calibrate(run->frame.cloud);
    run->pose = run->calibration.baseFromCamera();
  }
  return *run;
}

struct Classified
{
  test::RealFrameScore score;
  int profile = 0;
  double ms = 0.0;
};

/// Classified as floor_tool classify does with the calibration file: its noise model is what auto and measured use.
Classified classifyRun(const FrameRun& run, ClassifierParams params)
{
  params.noise.measured_noise = run.calibration.noise;
  FloorClassifier classifier(params);
  const test::RealFrameData& f = run.frame;
  const ClassifiedGrid& g = f.truth.depth_image ? classifier.classify(f.depth.view(), f.truth.intrinsics, run.pose)
                                                : classifier.classify(f.cloud, run.pose);
  Classified out;
  out.score = test::scoreRealFrame(g, f, run.pose, params.regions.bump_max_height_m);
  out.profile = resolvedSensorProfile(params.noise);
  out.ms = g.times.total_ms;
  return out;
}

/// What a frame is held to. The targets (labelled floor within 3.5 m >= 0.9 floor and <= 0.02 obstacle,
/// labelled obstacles >= 0.9 obstacle, no hazard cell reachable) where today's default meets them; elsewhere today's
/// measured value with a margin, the gap named beside it.
struct FrameCase
{
  const char* test_name;
  const char* yaml;
  double min_floor;
  double max_floor_obstacle;
  double min_obstacle_found;
  int max_reached;             ///< hazard cells the swept disc reaches, edge cells counted
  double max_calibration_deg;  ///< the package's calibration against the truth's floor plane
  double max_calibration_m;
  double min_drop_found = 0.0;  ///< of the drops' pixels, in obstacle cells
};

void PrintTo(const FrameCase& c, std::ostream* os)
{
  *os << c.test_name;
}

class RealFrameTruthTest : public ::testing::TestWithParam<FrameCase>
{
};

/// The reached hazard cells by what they hold: how many, where, how high.
void printReached(const test::RealFrameScore& s)
{
  std::map<std::string, std::vector<const test::RealFrameScore::ReachedCell*>> by_what;
  for (const auto& cell : s.reached_cells)
    by_what[cell.what].push_back(&cell);
  for (const auto& [what, cells] : by_what)
  {
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9, highest = 0.0;
    for (const auto* c : cells)
    {
      x0 = std::min(x0, c->x_m);
      x1 = std::max(x1, c->x_m);
      y0 = std::min(y0, c->y_m);
      y1 = std::max(y1, c->y_m);
      highest = std::fabs(c->height_m) > std::fabs(highest) ? c->height_m : highest;
    }
    std::printf("[ figures  ]   reached: %zu cells of %s, x %.2f-%.2f m, y %.2f-%.2f m, up to %+.3f m\n", cells.size(),
                what.c_str(), x0, x1, y0, y1, highest);
  }
}

double degrees(double rad)
{
  return rad * 180.0 / M_PI;
}

TEST_P(RealFrameTruthTest, DefaultSettingsOwnCalibration)
{
  const FrameCase& expect = GetParam();
  const FrameRun& run = frameRun(expect.yaml);
  const test::RealFrameData& f = run.frame;
  ASSERT_FALSE(f.labels.empty());
  const Plane& truth = f.floor_plane;
  std::printf("[ figures  ] %s: truth plane (%.4f, %.4f, %.4f) h %.3f m, pitch %.1f deg, rms %.1f mm over %d points\n",
              f.truth.name.c_str(), truth.normal.x(), truth.normal.y(), truth.normal.z(), truth.d,
              degrees(pitchFromPlane(truth)), f.floor_rms_m * 1000.0, f.floor_fit_points);
  ASSERT_TRUE(run.calibration.ok) << f.truth.name << ": " << run.calibration.reason;
  // The package's calibration against the truth's floor: the classification below stands on it.
  const double angle_deg = degrees(std::acos(std::min(1.0, std::fabs(run.calibration.plane.normal.dot(truth.normal)))));
  const double height_error_m = run.calibration.plane.d - truth.d;
  std::printf("[ figures  ] %s: own calibration %.2f deg / %+.1f mm off the truth plane\n", f.truth.name.c_str(),
              angle_deg, height_error_m * 1000.0);
  EXPECT_LT(angle_deg, expect.max_calibration_deg) << f.truth.name;
  EXPECT_LT(std::fabs(height_error_m), expect.max_calibration_m) << f.truth.name;
  const Classified c = classifyRun(run, ClassifierParams());
  const test::RealFrameScore& s = c.score;
  std::printf(
      "[ figures  ] %s, %s: floor px %d: floor %.3f ramp %.3f bump %.3f obstacle %.3f unknown %.3f; obstacle px %d: "
      "obstacle %.3f bump %.3f; drop px %d: obstacle %.3f unknown %.3f; hazard cells %d (obstacle %d); safety: %s; "
      "%.1f ms\n",
      f.truth.name.c_str(), sensorProfileName(c.profile), s.floor, s.floorShare(FloorClass::kFloor),
      s.floorShare(FloorClass::kRamp), s.floorShare(FloorClass::kBump), s.floorShare(FloorClass::kObstacle),
      s.floorShare(FloorClass::kUnknown), s.obstacle, s.obstacleShare(FloorClass::kObstacle),
      s.obstacleShare(FloorClass::kBump), s.drop, s.dropShare(FloorClass::kObstacle), s.dropShare(FloorClass::kUnknown),
      s.hazard_cells, s.hazard_cells_obstacle, test::safetySummary(s.safety).c_str(), c.ms);
  printReached(s);
  const int false_obstacles = s.floor_as[static_cast<std::size_t>(FloorClass::kObstacle)];
  std::printf(
      "[ figures  ]   labelled floor read obstacle: %d px, %d beyond 2 m, %d beside something off the floor's "
      "level; by hazard code:",
      false_obstacles, s.floor_obstacle_beyond_2m, s.floor_obstacle_beside_off_level);
  for (int h = 0; h < 8; ++h)
    std::printf(" %d", s.floor_obstacle_by_hazard[static_cast<std::size_t>(h)]);
  std::printf("\n");
  ASSERT_GT(s.floor, 5000) << f.truth.name;
  ASSERT_GT(s.obstacle, 200) << f.truth.name;
  EXPECT_GE(s.floorShare(FloorClass::kFloor), expect.min_floor) << f.truth.name;
  EXPECT_LE(s.floorShare(FloorClass::kObstacle), expect.max_floor_obstacle) << f.truth.name;
  EXPECT_GE(s.obstacleShare(FloorClass::kObstacle), expect.min_obstacle_found) << f.truth.name;
  EXPECT_GT(s.safety.swept_cells, 0) << f.truth.name;  // a disc that reaches nothing proves nothing
  EXPECT_LE(s.safety.reached, expect.max_reached) << f.truth.name;
  if (expect.min_drop_found > 0.0)
  {
    ASSERT_GT(s.drop, 0) << f.truth.name;
    EXPECT_GE(s.dropShare(FloorClass::kObstacle), expect.min_drop_found) << f.truth.name;
  }
}

// Bounds: the targets where the default meets them (sensor_profile auto: here the calibration's measured noise
// model), else its measured value with a margin and the gap named. Figures: auto, and the kinect_v1 preset's in
// brackets (scripts/real_frames_table.sh prints both; README.md, Real frames against their truth).
const FrameCase kFrames[] = {
  // Floor 0.994 (0.974), obstacle 0 (0), found 1.000 (0.999), reached 0 (0).
  { "MilkCarton", "pcl_milk_cartoon_all_small_clorox.truth.yaml", 0.9, 0.02, 0.9, 0, 1.0, 0.01 },
  // Floor 0.980 (0.977), obstacle 0.002 (0.002), found 0.998 (0.996), reached 0 (0).
  { "Grabber", "pcl_grabber_frame_20121214T142255.814212.truth.yaml", 0.9, 0.02, 0.9, 0, 1.0, 0.01 },
  // Floor 0.946 (0.731: the Kinect v2's noise over the Kinect v1 model's reads bump), obstacle 0.010 (0.010), found
  // 0.995 (0.997), reached 0 (0).
  { "StairsKinectV2", "stairperc_0001.truth.yaml", 0.9, 0.02, 0.9, 0, 1.0, 0.01 },
  // Gap: obstacle 0.030 (0.022) of the lower tread: its cells at the riser's foot, 0.022 in the cells that hold a
  // riser pixel themselves (obstacle is their class; 0.008 of the tread without them). Floor 0.949 (0.941), found
  // 1.000 (1.000), reached 0 (0).
  { "StairsCloseUp", "cityu_stairs_1347691665.301914845.truth.yaml", 0.9, 0.035, 0.9, 0, 1.0, 0.01 },
  // Floor 0.992 (0.956), obstacle 0.007 (0.014), found 0.977 (0.988), reached 0 (0). Gap: the calibration is 1.31 deg
  // / 23.5 mm off the labelled floor's plane.
  { "Basement2", "polylidar_basement/truth/00000002.truth.yaml", 0.9, 0.02, 0.9, 0, 1.5, 0.03 },
  // Floor 0.990 (0.980), obstacle 0.005 (0.005), found 0.987 (0.967), reached 0 (9 with kinect_v1: the chair's legs,
  // the clear tub's rim and the white board's foot, 5-7 cm, in cells read floor or bump).
  { "Basement3", "polylidar_basement/truth/00000003.truth.yaml", 0.9, 0.02, 0.9, 0, 1.0, 0.01 },
  // Floor 0.997 (0.982), obstacle 0.001 (0.002), found 0.986 (0.989), reached 0 (1: a storage box's foot, 5.6 cm).
  { "Basement4", "polylidar_basement/truth/00000004.truth.yaml", 0.9, 0.02, 0.9, 0, 1.0, 0.01 },
  // Floor 0.983 (0.952), obstacle 0.015 (0.020), found 0.996 (0.981), reached 0 (3: a storage box's foot, 5.3 cm).
  { "Basement5", "polylidar_basement/truth/00000005.truth.yaml", 0.9, 0.02, 0.9, 0, 1.0, 0.01 },
  // Floor 0.914 (0.758), obstacle 0.016 (0.026; of auto's 4052 px, 2939 within 2 cells of the kerb, the drain or an
  // object, 0.008 without the cells that hold such a pixel themselves), found 0.938 (0.947). The kerb drop: 0 (0) cells
  // reached; its pixels (16 in the grid's far corner) in obstacle cells 0.375 (1.000).
  { "GmrpdSidewalk", "gmrpd_sample2.truth.yaml", 0.9, 0.02, 0.9, 0, 1.0, 0.01, 0.25 },
  // Gap: floor 0.896 (0.781), obstacle 0.030 (0.032): the image's outer columns and their raised strip's feet along
  // the right border (test/data/real/README.md, Intrinsics). Found 0.998 (0.998), reached 0 (0).
  { "SslgPlazaBottle", "sslg_wheelchair_d415/example01.truth.yaml", 0.88, 0.035, 0.9, 0, 1.0, 0.015 },
  // Gap: floor 0.852 (0.738; ramp 0.049), obstacle 0.074 (0.103): the image's outer columns. Found 0.997 (0.973),
  // reached 0 (0).
  { "SslgPathCones", "sslg_wheelchair_d415/example02.truth.yaml", 0.835, 0.085, 0.9, 0, 1.0, 0.015 },
};

INSTANTIATE_TEST_SUITE_P(RealFrames, RealFrameTruthTest, ::testing::ValuesIn(kFrames),
                         [](const ::testing::TestParamInfo<FrameCase>& info) { return info.param.test_name; });

/// "by depth 1:a 2:b ..." of scoreSafety, or "none".
std::string depths(const test::SafetyScore& s)
{
  std::string out;
  for (int d = 1; d <= test::kMaxDepth; ++d)
    if (s.reached_by_depth[static_cast<std::size_t>(d)] > 0)
      out += (out.empty() ? "depth " : ", ") + std::to_string(d) + (d == test::kMaxDepth ? "+" : "") + ": " +
             std::to_string(s.reached_by_depth[static_cast<std::size_t>(d)]);
  return out.empty() ? "none" : out;
}

std::string share(double x)
{
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%.3f", x);
  return buffer;
}

// The truth's plane fit: a plane 0.6 m below a camera pitched 30 deg down, 2 mm of noise, and a fifth of the points
// on a box 10 cm up, which the refits drop.
TEST(RealFrameTruth, FloorFitDropsWhatStandsOnTheFloor)
{
  const Plane floor = Plane::fromCoefficients(0.0, -std::cos(M_PI / 6.0), -std::sin(M_PI / 6.0), 0.6);
  std::vector<Eigen::Vector3d> points;
  std::uint32_t state = 12345u;
  auto uniform = [&state]
  {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
  };
  for (int i = 0; i < 5000; ++i)
  {
    const Eigen::Vector3d ray((uniform() - 0.5) * 0.8, 0.1 + uniform() * 0.4, 1.0);
    const bool on_box = i % 5 == 0;
    const double lift_m = (on_box ? 0.10 : 0.0) + (uniform() - 0.5) * 0.007;  // +-3.5 mm: ~2 mm rms
    // The point of the ray on the plane lifted by lift_m: n.(t ray) + d = lift_m.
    const double t = (lift_m - floor.d) / floor.normal.dot(ray);
    points.push_back(t * ray);
  }
  int kept = 0;
  double rms_m = 0.0;
  const Plane fit = test::fitFloorPlane(points, &kept, &rms_m);
  EXPECT_NEAR(fit.d, 0.6, 0.002);
  EXPECT_GT(fit.normal.dot(floor.normal), std::cos(0.2 * M_PI / 180.0));
  EXPECT_EQ(kept, 4000);
  EXPECT_LT(rms_m, 0.003);
}

TEST(RealFrameTruth, AFileWithoutFloorIsRefusedWithTheReason)
{
  const std::string path = ::testing::TempDir() + "no_floor.truth.yaml";
  std::FILE* out = std::fopen(path.c_str(), "w");
  ASSERT_NE(out, nullptr);
  std::fputs("name: x\nframe: x.pcd\nobstacles:\n  - {name: box, box: [0, 0, 10, 10]}\n", out);
  std::fclose(out);
  test::RealFrameTruth truth;
  std::string error;
  EXPECT_FALSE(test::loadRealFrameTruth(path, truth, &error));
  EXPECT_NE(error.find("neither labels nor floor boxes"), std::string::npos) << error;
  std::remove(path.c_str());
}

// The table: per frame and profile, the labelled floor within 3.5 m by class, the labelled obstacles found
// (in obstacle cells), the drops' pixels in obstacle cells, and the hazard cells the swept disc reaches. kinect_v1 and
// auto as set by sensor_profile; auto resolves to measured on every frame the calibration accepts.
TEST(RealFramesTable, KinectV1AndAuto)
{
  std::printf(
      "[ table    ] | frame | own calibration vs truth | profile | floor | ramp | bump | obstacle | unknown | "
      "obstacles "
      "found | drops found | reachable hazard cells |\n[ table    ] |---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> causes;
  for (const FrameCase& frame_case : kFrames)
  {
    const FrameRun& run = frameRun(frame_case.yaml);
    for (int profile : { static_cast<int>(kSensorKinectV1), static_cast<int>(kSensorAuto) })
    {
      ClassifierParams params;
      params.noise.sensor_profile = profile;
      const Classified c = classifyRun(run, params);
      const test::RealFrameScore& s = c.score;
      ASSERT_TRUE(run.calibration.ok) << run.frame.truth.name;
      EXPECT_EQ(c.profile, profile == kSensorKinectV1 ? kSensorKinectV1 : kSensorMeasured) << run.frame.truth.name;
      const std::string drops = s.drop > 0 ? share(s.dropShare(FloorClass::kObstacle)) + " of " + std::to_string(s.drop)
                                           : std::string("none in view");
      const double angle_deg =
          degrees(std::acos(std::min(1.0, std::fabs(run.calibration.plane.normal.dot(run.frame.floor_plane.normal)))));
      std::printf("[ table    ] | %s | %.2f° / %+.1f mm | %s%s | %s | %s | %s | %s | %s | %s of %d | %s | %d (%s) |\n",
                  run.frame.truth.name.c_str(), angle_deg, (run.calibration.plane.d - run.frame.floor_plane.d) * 1000.0,
                  sensorProfileName(profile),
                  profile == kSensorAuto ? (std::string(" → ") + sensorProfileName(c.profile)).c_str() : "",
                  share(s.floorShare(FloorClass::kFloor)).c_str(), share(s.floorShare(FloorClass::kRamp)).c_str(),
                  share(s.floorShare(FloorClass::kBump)).c_str(), share(s.floorShare(FloorClass::kObstacle)).c_str(),
                  share(s.floorShare(FloorClass::kUnknown)).c_str(),
                  share(s.obstacleShare(FloorClass::kObstacle)).c_str(), s.obstacle, drops.c_str(), s.safety.reached,
                  depths(s.safety).c_str());
      const auto& h = s.floor_obstacle_by_hazard;
      char cause[256];
      const int floor_obstacle = s.floor_as[static_cast<std::size_t>(FloorClass::kObstacle)];
      std::snprintf(
          cause, sizeof cause, "| %s | %s | %d | %d | %d | %d (%s) | %d | %d | %d | %d | %d |",
          run.frame.truth.name.c_str(), sensorProfileName(c.profile), floor_obstacle, s.floor_obstacle_beyond_2m,
          s.floor_obstacle_beside_off_level, s.floor_obstacle_in_off_level_cell,
          share(s.floor > 0 ? static_cast<double>(floor_obstacle - s.floor_obstacle_in_off_level_cell) / s.floor : 0.0)
              .c_str(),
          h[0], h[1], h[2], h[3], h[4]);
      causes.push_back(cause);
    }
  }
  std::printf(
      "[ table    ]\n[ table    ] Labelled floor within 3.5 m read obstacle, in pixels: beyond 2 m, within 2 cells of "
      "something off the floor's level (a kerb, a wall, an object), in a cell holding such a pixel itself (part floor, "
      "part wall or object: obstacle is its class; in brackets the obstacle share of the floor without them), and by "
      "the cell's hazard code\n[ table    ]\n"
      "[ table    ] | frame | profile | pixels | beyond 2 m | beside off-level | in an off-level cell | gradient (0) | "
      "below floor (1) | drop edge (2) | steep ramp (3) | raised region (4) |\n"
      "[ table    ] |---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& line : causes)
    std::printf("[ table    ] %s\n", line.c_str());
}

/// One labelled floor pixel of a frame within 3.5 m of base_footprint: its column, its ray (x/z, y/z) and its depth.
struct FloorSample
{
  int u = 0;
  double xn = 0.0, yn = 0.0, z_m = 0.0;
};

std::vector<FloorSample> floorSamples(const FrameRun& run)
{
  const test::RealFrameData& frame = run.frame;
  const std::size_t width = frame.cloud.width;
  std::vector<FloorSample> out;
  for (std::size_t i = 0; i < frame.labels.size(); ++i)
  {
    const Eigen::Vector3f& p = frame.cloud.points[i];
    if (frame.labels[i] != test::PixelLabel::kFloor || !p.allFinite() || p.z() <= 0.0f)
      continue;
    const Eigen::Vector3d b = run.pose * p.cast<double>();
    if (std::hypot(b.x(), b.y()) > 3.5)
      continue;
    out.push_back(
        { static_cast<int>(i % width), p.x() / static_cast<double>(p.z()), p.y() / static_cast<double>(p.z()), p.z() });
  }
  return out;
}

/// The samples' heights above the truth's floor plane [m].
std::vector<double> truthHeights(const FrameRun& run, const std::vector<FloorSample>& samples)
{
  std::vector<double> heights;
  for (const FloorSample& s : samples)
    heights.push_back(run.frame.floor_plane.signedDistance(Eigen::Vector3d(s.xn * s.z_m, s.yn * s.z_m, s.z_m)));
  return heights;
}

/// Per sixteenth of the image's width, the median height of the nearer and the farther half of its samples by depth
/// (NaN under 200 samples), and over the two outer sixteenths either side the mean |median| and the rms (each
/// height clamped at 20 cm).
struct ColumnResidual
{
  std::array<std::array<double, 16>, 2> median {};
  double outer_mean_abs_median_m = 0.0;
  double outer_rms_m = 0.0;
};

ColumnResidual columnResidual(const std::vector<FloorSample>& samples, const std::vector<double>& heights, int width)
{
  ColumnResidual out;
  std::array<std::vector<std::pair<double, double>>, 16> bands;
  double outer_sum = 0.0;
  int outer_n = 0;
  for (std::size_t i = 0; i < samples.size(); ++i)
  {
    const int band = samples[i].u * 16 / width;
    bands[static_cast<std::size_t>(band)].emplace_back(samples[i].z_m, heights[i]);
    if (band < 2 || band >= 14)
    {
      const double h = std::min(std::fabs(heights[i]), 0.2);
      outer_sum += h * h;
      ++outer_n;
    }
  }
  out.outer_rms_m = std::sqrt(outer_sum / std::max(outer_n, 1));
  double abs_sum = 0.0;
  int abs_n = 0;
  for (int b = 0; b < 16; ++b)
  {
    auto& band = bands[static_cast<std::size_t>(b)];
    std::sort(band.begin(), band.end());
    for (int half = 0; half < 2; ++half)
    {
      double& m = out.median[static_cast<std::size_t>(half)][static_cast<std::size_t>(b)];
      m = std::nan("");
      if (band.size() < 200)
        continue;
      const std::size_t begin = half == 0 ? 0 : band.size() / 2, end = half == 0 ? band.size() / 2 : band.size();
      std::vector<double> h;
      for (std::size_t k = begin; k < end; ++k)
        h.push_back(band[k].second);
      std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
      m = h[h.size() / 2];
      if (b < 2 || b >= 14)
      {
        abs_sum += std::fabs(m);
        ++abs_n;
      }
    }
  }
  out.outer_mean_abs_median_m = abs_sum / std::max(abs_n, 1);
  return out;
}

// Where the labelled floor leaves its plane, by image column: per sixteenth of the image's width, the median height
// [cm] of the labelled floor's pixels (within 3.5 m of base_footprint) above the truth's plane, for the nearer and the
// farther half of them by depth. A camera's own error stays in its columns whatever the scene; the ground's shape
// does not.
TEST(RealFramesTable, FloorHeightByImageColumn)
{
  constexpr int kBands = 16;
  static_assert(kBands == std::tuple_size<decltype(ColumnResidual::median)::value_type>::value, "columnResidual's");
  std::printf(
      "[ table    ] Labelled floor's median height above its plane [cm], per sixteenth of the image's width "
      "(left to right), nearer | farther half by depth\n[ table    ]\n[ table    ] | frame | half |");
  for (int b = 0; b < kBands; ++b)
    std::printf(" %d |", b + 1);
  std::printf("\n[ table    ] |---|---|");
  for (int b = 0; b < kBands; ++b)
    std::printf("---|");
  std::printf("\n");
  for (const FrameCase& frame_case : kFrames)
  {
    const FrameRun& run = frameRun(frame_case.yaml);
    const test::RealFrameData& frame = run.frame;
    const std::vector<FloorSample> samples = floorSamples(run);
    const ColumnResidual residual = columnResidual(samples, truthHeights(run, samples), frame.cloud.width);
    for (int half = 0; half < 2; ++half)
    {
      std::printf("[ table    ] | %s | %s |", frame.truth.name.c_str(), half == 0 ? "nearer" : "farther");
      for (double median_m : residual.median[static_cast<std::size_t>(half)])
        std::printf(std::isnan(median_m) ? " – |" : " %.1f |", median_m * 100.0);
      std::printf("\n");
    }
  }
}

/// Two camera errors that depend on the image column u only, each a piecewise-linear profile through knots every
/// kColumnKnotPx: a disparity offset, 1/z_measured = 1/z + p(u) (z_measured = f B / (f B / z + f B p(u)): the error
/// grows as z^2 at a column), and a depth scale, z_measured = z (1 + s(u)) (the error grows as z). A profile is its
/// values at the knots. A constant and a linear part of the offset, and a constant scale, map a plane to a plane:
/// the frames' own planes take those.
enum class ColumnModel
{
  kDisparityOffset,
  kDepthScale,
};
constexpr int kColumnKnotPx = 80;

double columnHat(int u, int knot)
{
  return std::max(0.0, 1.0 - std::fabs(u - knot * kColumnKnotPx) / static_cast<double>(kColumnKnotPx));
}

/// The knot at or left of column u, of `knots`: the hats of it and the next are a column's only ones above 0.
int leftKnot(int u, int knots)
{
  return std::min(u / kColumnKnotPx, knots - 2);
}

/// The depth a sample had without the error `profile` describes.
double correctedDepth(const FloorSample& s, ColumnModel model, const std::vector<double>& profile)
{
  const int knot = leftKnot(s.u, static_cast<int>(profile.size()));
  const double p = profile[static_cast<std::size_t>(knot)] * columnHat(s.u, knot) +
                   profile[static_cast<std::size_t>(knot) + 1] * columnHat(s.u, knot + 1);
  return model == ColumnModel::kDisparityOffset ? 1.0 / (1.0 / s.z_m - p) : s.z_m / (1.0 + p);
}

/// One profile shared by `frames`, each with its own floor plane, by least squares in inverse depth (1/z of a plane
/// is linear in the ray: a x/z + b y/z + c), weighted by depth (an inverse-depth error of e is about e z d of
/// height), refitted to the points within 15 cm, 5 cm, then max(3 rms, 1 cm) of the previous fit's planes.
std::vector<double> fitColumnProfile(const std::vector<const std::vector<FloorSample>*>& frames, ColumnModel model,
                                     int knots)
{
  const int planes = 3 * static_cast<int>(frames.size());
  const int n = planes + knots;
  std::vector<std::vector<char>> keep;
  for (const auto* f : frames)
    keep.emplace_back(f->size(), 1);
  std::vector<double> profile(static_cast<std::size_t>(knots), 0.0);
  for (int pass = 0; pass < 4; ++pass)
  {
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (std::size_t f = 0; f < frames.size(); ++f)
      for (std::size_t i = 0; i < frames[f]->size(); ++i)
      {
        if (!keep[f][i])
          continue;
        const FloorSample& s = (*frames[f])[i];
        const double w = 1.0 / s.z_m;
        // A sample's row of the design matrix holds its frame's plane terms and the two knots around its column
        // (the hats are 0 elsewhere): the normal equations get only those entries, as a dense rank update would.
        const int knot = leftKnot(s.u, knots);
        const std::array<int, 5> at = { 3 * static_cast<int>(f), 3 * static_cast<int>(f) + 1,
                                        3 * static_cast<int>(f) + 2, planes + knot, planes + knot + 1 };
        std::array<double, 5> row = { s.xn, s.yn, 1.0, columnHat(s.u, knot), columnHat(s.u, knot + 1) };
        if (model == ColumnModel::kDepthScale)
          for (int k = 3; k < 5; ++k)
            row[static_cast<std::size_t>(k)] *= -w;
        const double weight = s.z_m * s.z_m;
        for (std::size_t a = 0; a < at.size(); ++a)  // the lower triangle: `at` ascends, so row at[b] >= column at[a]
          for (std::size_t b = a; b < at.size(); ++b)
            normal(at[b], at[a]) += (weight * row[a]) * row[b];
        const double rhs_weight = weight * w;
        for (std::size_t a = 0; a < at.size(); ++a)
          rhs(at[a]) += rhs_weight * row[a];
      }
    // What the planes take is held at 0: the offset at the knots a quarter and three quarters across (its constant
    // and linear parts), the scale at the centre knot (a constant scale).
    for (int k : model == ColumnModel::kDisparityOffset ? std::vector<int> { knots / 4, knots * 3 / 4 }
                                                        : std::vector<int> { knots / 2 })
    {
      normal.row(planes + k).setZero();
      normal.col(planes + k).setZero();
      normal(planes + k, planes + k) = 1.0;
      rhs(planes + k) = 0.0;
    }
    const Eigen::MatrixXd full = normal.selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd x = full.completeOrthogonalDecomposition().solve(rhs);
    for (int k = 0; k < knots; ++k)
      profile[static_cast<std::size_t>(k)] = x(planes + k);
    for (std::size_t f = 0; f < frames.size(); ++f)
    {
      const Eigen::Vector3d abc = x.segment<3>(3 * static_cast<int>(f));
      std::vector<double> heights(frames[f]->size());
      double sum = 0.0;
      int used = 0;
      for (std::size_t i = 0; i < frames[f]->size(); ++i)
      {
        const FloorSample& s = (*frames[f])[i];
        const double z = correctedDepth(s, model, profile);
        heights[i] = (1.0 - abc.dot(Eigen::Vector3d(s.xn * z, s.yn * z, z))) / abc.norm();
        if (keep[f][i])
        {
          sum += heights[i] * heights[i];
          ++used;
        }
      }
      const double rms = std::sqrt(sum / std::max(used, 1));
      const double band_m = pass == 0 ? 0.15 : pass == 1 ? 0.05 : std::max(3.0 * rms, 0.01);
      for (std::size_t i = 0; i < heights.size(); ++i)
        keep[f][i] = std::fabs(heights[i]) < band_m;
    }
  }
  return profile;
}

/// The samples' heights above the plane fitted (as the truth's) to their points corrected by `profile`.
std::vector<double> correctedHeights(const std::vector<FloorSample>& samples, ColumnModel model,
                                     const std::vector<double>& profile)
{
  std::vector<Eigen::Vector3d> points;
  for (const FloorSample& s : samples)
  {
    const double z = correctedDepth(s, model, profile);
    points.emplace_back(s.xn * z, s.yn * z, z);
  }
  const Plane plane = test::fitFloorPlane(points);
  std::vector<double> heights;
  for (const Eigen::Vector3d& p : points)
    heights.push_back(plane.signedDistance(p));
  return heights;
}

// Whether the D415's outer columns are a camera error of the column alone: the two camera models above, each fitted
// to a frame's own floor (what a calibration from that one view could learn) and, the test that matters, learned
// from the other two D415 frames (the same camera on the same wheelchair) and applied to the third. Printed: per
// frame and fit the outer sixteenths' error, the profiles, and per sixteenth the nearer and farther halves' medians.
TEST(RealFramesTable, D415ColumnErrorModels)
{
  const char* yamls[] = { "sslg_wheelchair_d415/example01.truth.yaml", "sslg_wheelchair_d415/example02.truth.yaml",
                          "gmrpd_sample2.truth.yaml" };
  std::vector<const FrameRun*> runs;
  std::vector<std::vector<FloorSample>> samples;
  for (const char* yaml : yamls)
  {
    runs.push_back(&frameRun(yaml));
    samples.push_back(floorSamples(*runs.back()));
    ASSERT_GT(samples.back().size(), 100000u) << yaml;
  }
  const int width = static_cast<int>(runs[0]->frame.cloud.width);
  const int knots = width / kColumnKnotPx + 1;
  const ColumnModel models[] = { ColumnModel::kDisparityOffset, ColumnModel::kDepthScale };
  const char* model_names[] = { "disparity offset", "depth scale" };
  std::printf(
      "[ table    ] The D415 frames' labelled floor (within 3.5 m) in the image's two outer sixteenths either side: "
      "the mean |median height| over those sixteenths' nearer and farther halves and the rms height [cm], on the "
      "truth's "
      "plane and after each column model, fitted to the frame itself or learned from the other two frames\n"
      "[ table    ]\n[ table    ] | frame | none | disparity offset, own | disparity offset, the other two | depth "
      "scale, own | depth scale, the other two |\n[ table    ] |---|---|---|---|---|---|\n");
  std::vector<std::string> rows;
  std::array<std::vector<std::string>, 3> profiles;  // the two models' profiles, the medians
  std::array<double, 2> worst_left {};  // per model, the largest share of a frame's outer error learning leaves
  for (std::size_t f = 0; f < samples.size(); ++f)
  {
    const test::RealFrameData& frame = runs[f]->frame;
    const ColumnResidual before = columnResidual(samples[f], truthHeights(*runs[f], samples[f]), width);
    std::string line = "| " + frame.truth.name + " | " + share(before.outer_mean_abs_median_m * 100.0) + " / " +
                       share(before.outer_rms_m * 100.0) + " |";
    std::array<ColumnResidual, 2> learned;
    for (int m = 0; m < 2; ++m)
    {
      const std::vector<double> own = fitColumnProfile({ &samples[f] }, models[m], knots);
      std::vector<const std::vector<FloorSample>*> others;
      for (std::size_t g = 0; g < samples.size(); ++g)
        if (g != f)
          others.push_back(&samples[g]);
      const std::vector<double> other = fitColumnProfile(others, models[m], knots);
      const ColumnResidual own_r = columnResidual(samples[f], correctedHeights(samples[f], models[m], own), width);
      learned[static_cast<std::size_t>(m)] =
          columnResidual(samples[f], correctedHeights(samples[f], models[m], other), width);
      const ColumnResidual& other_r = learned[static_cast<std::size_t>(m)];
      line += " " + share(own_r.outer_mean_abs_median_m * 100.0) + " / " + share(own_r.outer_rms_m * 100.0) + " | " +
              share(other_r.outer_mean_abs_median_m * 100.0) + " / " + share(other_r.outer_rms_m * 100.0) + " |";
      // A profile fitted to the frame's own floor explains part of it at least.
      EXPECT_LT(own_r.outer_mean_abs_median_m, before.outer_mean_abs_median_m) << frame.truth.name;
      worst_left[static_cast<std::size_t>(m)] = std::max(
          worst_left[static_cast<std::size_t>(m)], other_r.outer_mean_abs_median_m / before.outer_mean_abs_median_m);
      // The frame's own profile: in disparity pixels at the frame's f and the D415's 55 mm baseline, or in % of
      // depth; "–" where fewer than 200 of the frame's samples lie within half a knot spacing.
      const double unit = models[m] == ColumnModel::kDisparityOffset ? frame.truth.intrinsics.fx * 0.055 : 100.0;
      std::vector<int> near_knot(static_cast<std::size_t>(knots), 0);
      for (const FloorSample& s : samples[f])
        ++near_knot[static_cast<std::size_t>((s.u + kColumnKnotPx / 2) / kColumnKnotPx)];
      std::vector<double> shown;
      for (int k = 0; k < knots; ++k)
        shown.push_back(near_knot[static_cast<std::size_t>(k)] < 200 ? std::nan("")
                                                                     : own[static_cast<std::size_t>(k)] * unit);
      std::string profile_line = "| " + frame.truth.name + " |";
      for (double v : shown)
      {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, std::isnan(v) ? " – |" : " %+.2f |", v);
        profile_line += buffer;
      }
      profiles[static_cast<std::size_t>(m)].push_back(profile_line);
    }
    rows.push_back(line);
    for (int half = 0; half < 2; ++half)
      for (int which = 0; which < 3; ++which)
      {
        const ColumnResidual& r = which == 0 ? before : learned[static_cast<std::size_t>(which - 1)];
        std::string medians = "| " + frame.truth.name + " | " + (half == 0 ? "nearer" : "farther") + " | " +
                              (which == 0 ? "none" : std::string(model_names[which - 1]) + ", the other two") + " |";
        for (double v : r.median[static_cast<std::size_t>(half)])
        {
          char buffer[16];
          std::snprintf(buffer, sizeof buffer, std::isnan(v) ? " – |" : " %.1f |", v * 100.0);
          medians += buffer;
        }
        profiles[2].push_back(medians);
      }
  }
  for (const std::string& line : rows)
    std::printf("[ table    ] %s\n", line.c_str());
  for (int m = 0; m < 2; ++m)
  {
    std::printf(
        "[ table    ]\n[ table    ] Each frame's own %s profile at the knots (every %d px), %s\n[ table    ]\n"
        "[ table    ] | frame |",
        model_names[m], kColumnKnotPx,
        m == 0 ? "in disparity px (f x 55 mm), 0 at the knots a quarter and three quarters across"
               : "in % of depth, 0 at the centre");
    for (int k = 0; k < knots; ++k)
      std::printf(" %d |", k * kColumnKnotPx);
    std::printf("\n[ table    ] |---|");
    for (int k = 0; k < knots; ++k)
      std::printf("---|");
    std::printf("\n");
    for (const std::string& line : profiles[static_cast<std::size_t>(m)])
      std::printf("[ table    ] %s\n", line.c_str());
  }
  std::printf(
      "[ table    ]\n[ table    ] Median height [cm] per sixteenth, on the truth's plane and with the profile "
      "learned from the other two frames\n[ table    ]\n[ table    ] | frame | half | model |");
  for (int b = 0; b < 16; ++b)
    std::printf(" %d |", b + 1);
  std::printf("\n[ table    ] |---|---|---|");
  for (int b = 0; b < 16; ++b)
    std::printf("---|");
  std::printf("\n");
  for (const std::string& line : profiles[2])
    std::printf("[ table    ] %s\n", line.c_str());
  // What the README says (Limitations): neither model, learned on two of these frames, takes even half of the outer
  // columns' error off every third one, so the package applies none. Fails when one does.
  EXPECT_GT(worst_left[0], 0.5);
  EXPECT_GT(worst_left[1], 0.5);
}

}  // namespace
}  // namespace floor_features
