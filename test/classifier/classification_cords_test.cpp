// The cord sweep. Cords of 8, 12 and 20 mm lying on level floor at 0, 10, 30, 45 and 90 deg to the
// robot's x axis, 1.0-2.5 m ahead, each shifted by 0, 1/4, 1/2 and 3/4 of a cell; the default Kinect v1 scene
// camera (1 m up, 40 deg down, 640x480), 2 cm cells, the default kinect_v1 profile and sensor_profile auto with the
// noise model the calibration measures on that camera's level floor (auto: measured). Bump recall over the cord's
// visible bump cells (the simulator's truth), and obstacles anywhere on them.
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/sim/simulator.h"
#include "support/classifier_evaluation.h"
#include "support/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace floor_features
{
namespace
{
struct CordResult
{
  int truth = 0, bump = 0, obstacle = 0;
  int near = 0;  ///< cord cells with a bump cell within one cell (the scene table's "+-1 cell")
  double recall() const { return truth ? static_cast<double>(bump) / truth : 0.0; }
  double nearRecall() const { return truth ? static_cast<double>(near) / truth : 0.0; }
};

/// The noise model the package's calibration measures on the default scene camera's level floor (3 frames), as the
/// calibration nodelet and floor_tool calibrate give it to the classifier.
const DepthNoiseModel& levelFloorNoise()
{
  static const DepthNoiseModel noise = []
  {
    Scene level;
    std::string error;
    EXPECT_TRUE(loadSceneString("name: level\n", level, &error)) << error;
    const CalibrationResult result = test::calibrateScene(level);
    EXPECT_TRUE(result.ok && result.noise.measured) << result.reason;
    return result.noise;
  }();
  return noise;
}

/// Bump recall over the scene's bump cells (the simulator's truth; with `below_truth`, the visible cells its
/// objects rise in by more than 4 mm, for objects the truth counts as floor), and obstacles on them. With
/// `measured_noise` the classifier has sensor_profile auto and the calibration's noise model (auto: measured), else
/// kinect_v1 (the default, auto, without a measured model).
CordResult scoreBumps(const std::string& yaml, double resolution_m, bool below_truth, bool measured_noise)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneString(yaml, scene, &error)) << error << "\n" << yaml;
  SimulatedFrame frame;
  renderFrame(scene, frame, 0);
  ClassifierParams params;
  params.grid.resolution_m = resolution_m;
  if (measured_noise)
  {
    params.noise.sensor_profile = kSensorAuto;
    params.noise.measured_noise = levelFloorNoise();
  }
  FloorClassifier classifier(params);
  const ClassifiedGrid& g = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
  const GroundTruthGrid truth = groundTruthGrid(scene, g.geometry, frame);
  CordResult result;
  for (int c = 0; c < g.geometry.cols(); ++c)
    for (int r = 0; r < g.geometry.rows(); ++r)
    {
      // The object's cells.
      const bool cord = truth.visible_classes(r, c) == static_cast<std::uint8_t>(FloorClass::kBump) ||
                        (below_truth && truth.visible(r, c) && truth.max_height_m(r, c) > 0.004f);
      if (!cord)
        continue;
      ++result.truth;
      result.bump += g.classes(r, c) == static_cast<std::uint8_t>(FloorClass::kBump) ? 1 : 0;
      result.obstacle += g.classes(r, c) == static_cast<std::uint8_t>(FloorClass::kObstacle) ? 1 : 0;
      bool near = false;
      for (int dc = -1; dc <= 1; ++dc)
        for (int dr = -1; dr <= 1; ++dr)
        {
          const int rr = r + dr, cc = c + dc;
          near = near || (rr >= 0 && cc >= 0 && rr < g.geometry.rows() && cc < g.geometry.cols() &&
                          g.classes(rr, cc) == static_cast<std::uint8_t>(FloorClass::kBump));
        }
      result.near += near ? 1 : 0;
    }
  return result;
}

CordResult classifyCord(double diameter_m, double angle_deg, double offset_cells, double resolution_m,
                        bool measured_noise)
{
  const double a = angle_deg * M_PI / 180.0;
  // From 1.0 to 2.5 m ahead: along x for 0 deg; across the path (1.5 m long, centred on x = 1.75) for 90 deg.
  const double half = 0.75;
  const double shift = offset_cells * resolution_m;
  const double cx = 1.75 + shift, cy = shift;
  const double x0 = cx - half * std::cos(a), y0 = cy - half * std::sin(a);
  const double x1 = cx + half * std::cos(a), y1 = cy + half * std::sin(a);
  std::ostringstream yaml;
  yaml << "name: cord\nobjects:\n  - {type: cable, from_m: [" << x0 << ", " << y0 << "], to_m: [" << x1 << ", " << y1
       << "], radius_m: " << 0.5 * diameter_m << "}\n";
  // An 8 mm cord is floor to the truth (objects up to 8 mm are): its cells are where it rises more than 4 mm.
  return scoreBumps(yaml.str(), resolution_m, diameter_m < 0.0085, measured_noise);
}

/// The parameter: whether the classifier has sensor_profile auto with the calibration's measured noise model.
class CordSweep : public ::testing::TestWithParam<bool>
{
};

TEST_P(CordSweep, TwoCentimetreCells)
{
  if (GetParam())
    std::printf("[ figures  ] %s\n",
                []
                {
                  ClassifierParams p;
                  p.noise.sensor_profile = kSensorAuto;
                  p.noise.measured_noise = levelFloorNoise();
                  return sensorProfileWhy(p.noise, "the calibration");
                }()
                    .c_str());
  const double diameters[] = { 0.008, 0.012, 0.020 };
  const double angles[] = { 0.0, 10.0, 30.0, 45.0, 90.0 };
  const double offsets[] = { 0.0, 0.25, 0.5, 0.75 };
  std::printf(
      "[ figures  ] cord sweep, 2 cm cells, offsets 0 1/4 1/2 3/4 of a cell: bump recall / within one cell "
      "(cord cells, obstacle cells)\n");
  double worst_12 = 1.0, worst_20 = 1.0, sum_12 = 0.0, across_border_12 = 0.0;
  int cases_12 = 0, reached_12 = 0;
  int obstacles = 0;
  struct Cord
  {
    double d, angle;
  };
  std::vector<Cord> cords;
  for (double d : diameters)
    for (double angle : angles)
      cords.push_back({ d, angle });
  for (const Cord& cord : test::sweepCases(std::string("cords, ") + (GetParam() ? "auto" : "kinect_v1"), cords))
  {
    const double d = cord.d, angle = cord.angle;
    std::printf("[ figures  ] %2.0f mm %2.0f deg:", d * 1000.0, angle);
    for (double offset : offsets)
    {
      const CordResult r = classifyCord(d, angle, offset, 0.02, GetParam());
      std::printf("  %.2f/%.2f (%d, %d obst)", r.recall(), r.nearRecall(), r.truth, r.obstacle);
      EXPECT_GT(r.truth, 10) << d << " " << angle << " " << offset;
      if (d >= 0.012)
        worst_12 = std::min(worst_12, r.recall());
      if (d == 0.012)
      {
        sum_12 += r.recall();
        ++cases_12;
        reached_12 += r.recall() >= 0.8 ? 1 : 0;
        if (angle == 90.0 && offset == 0.0)
          across_border_12 = r.recall();
      }
      if (d >= 0.020)
        worst_20 = std::min(worst_20, r.recall());
      obstacles += r.obstacle;
    }
    std::printf("\n");
  }
  std::printf(
      "[ figures  ] worst recall: 12 and 20 mm cords %.2f, 20 mm %.2f; 12 mm: mean %.2f, %d of %d cases >= 0.8; "
      "obstacle cells on all cords: %d\n",
      worst_12, worst_20, sum_12 / cases_12, reached_12, cases_12, obstacles);
  EXPECT_EQ(obstacles, 0);  // a cord is drivable: never an obstacle
  // The target, recall >= 0.8 for every cord of 12 mm and more at every angle and offset: the pixels' own
  // evidence (classifier/pixel_bumps.h) brings the 12 mm cords from 0.15-0.75 (mean 0.39) to 0.81-0.99 (mean
  // 0.91). Steps on the way: lines of 5 cells left the 45 deg cords at 0.80 and the far end of the one at 30 deg,
  // 3/4 of a cell off, at 0.77 (lines of 7: 0.81 and 0.86); the cord lying across on a cell border went from 0.76
  // to 0.91 when the second count opened the means without its raised pixels.
  EXPECT_GE(worst_12, 0.8);
  if (!test::oneCasePerSweep())
  {
    ASSERT_EQ(cases_12, 20);
    EXPECT_GE(sum_12 / cases_12, 0.88);  // the mean over every 12 mm cord
  }
  if (cases_12 == 20)  // every 12 mm cord ran (not one case a sweep)
  {
    EXPECT_GE(across_border_12, 0.85);
  }
  EXPECT_GE(worst_20, 0.9);
}

// The sweep's boxes: 2 cm tall, 16 x 16 cm, at 1.2, 1.7 and 2.2 m ahead (and 0.4 m to either side), their edges on
// the cell borders and 1/4, 1/2 and 3/4 of a cell off them.
TEST_P(CordSweep, TwoCentimetreBoxesOnAndBetweenCellBorders)
{
  const double res = 0.02;
  std::printf(
      "[ figures  ] 2 cm boxes, 2 cm cells, edges 0 1/4 1/2 3/4 of a cell off the borders: bump recall / within "
      "one cell (box cells, obstacle cells)\n[ figures  ]");
  double worst = 1.0;
  int obstacles = 0;
  for (double offset : test::sweepCases(std::string("2 cm boxes, ") + (GetParam() ? "auto" : "kinect_v1"),
                                        std::vector<double> { 0.0, 0.25, 0.5, 0.75 }))
  {
    std::ostringstream yaml;
    yaml << "name: boxes\nobjects:\n";
    for (double x : { 1.2, 1.7, 2.2 })
      for (double y : { -0.4, 0.0, 0.4 })
        yaml << "  - {type: box, at_m: [" << x + offset * res << ", " << y + offset * res
             << "], size_m: [0.16, 0.16, 0.02]}\n";
    const CordResult r = scoreBumps(yaml.str(), res, false, GetParam());
    std::printf("  %.2f/%.2f (%d, %d obst)", r.recall(), r.nearRecall(), r.truth, r.obstacle);
    EXPECT_GT(r.truth, 100) << offset;
    worst = std::min(worst, r.recall());
    obstacles += r.obstacle;
  }
  std::printf("\n");
  EXPECT_GE(worst, 0.8);    // the sweep's target
  EXPECT_EQ(obstacles, 0);  // a 2 cm box is drivable
}

INSTANTIATE_TEST_SUITE_P(Noise, CordSweep, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info)
                         { return std::string(info.param ? "auto_measured_noise" : "kinect_v1"); });

}  // namespace
}  // namespace floor_features
