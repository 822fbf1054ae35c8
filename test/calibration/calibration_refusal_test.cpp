// Every reason the calibration refuses a floor, each on a frame that provokes it (the ray-cast scenes of
// test/support/synthetic_floor.h): the frame must be refused, and for that reason. A reason that changes, or a frame
// that is accepted, fails its test. Where only a threshold provokes a reason on a clean scene (a check behind
// earlier ones), the test says which.
#include "floor_features/calibration/calibration.h"
#include "support/synthetic_floor.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>

namespace floor_features
{
namespace
{
using test::Box;
using test::SyntheticCamera;
using test::SyntheticFrame;
using test::SyntheticNoise;
using test::SyntheticScene;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

SyntheticCamera camera(double pitch_deg, double height_m, double roll_deg = 0.0)
{
  SyntheticCamera c;
  c.pitch_rad = pitch_deg * kDeg;
  c.roll_rad = roll_deg * kDeg;
  c.height_m = height_m;
  return c;
}

OrganizedCloud render(const SyntheticCamera& c, const SyntheticScene& scene = SyntheticScene(),
                      const SyntheticNoise& noise = SyntheticNoise())
{
  return test::renderScene(c, scene, noise).cloud;
}

/// Refused, and the reason says `phrase`.
void expectRefused(const CalibrationResult& result, const std::string& phrase)
{
  ASSERT_FALSE(result.ok) << "accepted: pitch " << result.pitch_rad / kDeg << " deg, height " << result.height_m
                          << " m; expected a refusal saying '" << phrase << "'";
  EXPECT_NE(result.reason.find(phrase), std::string::npos) << result.reason;
  std::printf("[ refused  ] %s\n", result.reason.c_str());
}

/// The thesis's own steps (appendix B), for the reasons only they give.
CalibrationParams thesisMode()
{
  CalibrationParams params;
  params.floor_mode = FloorModeChoice::kLowestWellPopulated;
  return params;
}

// ---------------------------------------------------------------------------------------------------------------
// Whatever the mode.

TEST(CalibrationRefusal, NoFrames)
{
  expectRefused(FloorCalibrator(CalibrationParams()).solve(), "no frames added");
}

TEST(CalibrationRefusal, BadParameters)
{
  CalibrationParams bad;
  bad.smooth_constant = 0;
  expectRefused(calibrate(render(camera(40.0, 1.0)), bad), "smooth_constant");
}

TEST(CalibrationRefusal, UnorganizedCloud)
{
  OrganizedCloud flat = render(camera(40.0, 1.0));
  flat.width = static_cast<int>(flat.points.size());
  flat.height = 1;
  expectRefused(calibrate(flat), "the cloud is not organized");
}

// ---------------------------------------------------------------------------------------------------------------
// The default search (kNearestSurface): surfaces from local normals, the floor the nearest one.

TEST(CalibrationRefusal, AllNaN)
{
  OrganizedCloud cloud = render(camera(40.0, 1.0));
  for (Eigen::Vector3f& p : cloud.points)
    p.setConstant(kNan);
  expectRefused(calibrate(cloud), "no valid points in the image (all NaN?)");
}

/// The floor in a patch of `rows` x `cols` pixels at the bottom centre of the view, the rest no return.
OrganizedCloud floorPatch(int rows, int cols)
{
  OrganizedCloud cloud = render(camera(40.0, 1.0));
  for (int row = 0; row < cloud.height; ++row)
    for (int col = 0; col < cloud.width; ++col)
      if (row < cloud.height - rows || col < (cloud.width - cols) / 2 || col >= (cloud.width + cols) / 2)
        cloud.points[static_cast<std::size_t>(row) * cloud.width + col].setConstant(kNan);
  return cloud;
}

TEST(CalibrationRefusal, NoPlanarSurfaceInView)
{
  // A sliver of floor, 10 x 100 pixels: too thin for any surface of local normals.
  expectRefused(calibrate(floorPatch(10, 100)), "no planar surface that could be the floor");
}

TEST(CalibrationRefusal, CameraRolledBeyondThePlausibleRoll)
{
  // A camera rolled 45 deg on its mount, over open floor: beyond the roll allowed (30 deg).
  expectRefused(calibrate(render(camera(40.0, 1.0, 45.0))), "implausible roll 45 deg");
}

TEST(CalibrationRefusal, WallFacingTheCamera)
{
  // A wall 0.8 m ahead of a camera pitched 10 deg fills the view: the nearest surface faces the camera (its roll is
  // 180 deg).
  SyntheticScene scene;
  scene.boxes.push_back({ Eigen::Vector3d(0.8, -10.0, 0.0), Eigen::Vector3d(1.0, 10.0, 3.0) });
  expectRefused(calibrate(render(camera(10.0, 1.0), scene)),
                "implausible roll -180 deg (allowed +-30 deg): a surface facing the camera");
}

TEST(CalibrationRefusal, ImplausiblePitchWithGravity)
{
  // A camera looking down at 84.5 deg (within the 85 deg allowed) whose IMU says 86 deg: with gravity the pitch is
  // gravity's (1.5 deg off the fitted floor, within the 2 deg allowed), beyond the pitch allowed.
  const Eigen::Vector3d up = camera(86.0, 1.0).floorPlane().normal;
  expectRefused(calibrateWithGravity(render(camera(84.5, 1.0)), up, CalibrationParams()), "implausible pitch 86 deg");
}

TEST(CalibrationRefusal, ViewBelowTheNearestSurface)
{
  // The chair on a platform 0.5 m high whose edge is 0.7 m ahead: the nearest surface below the camera is the
  // platform, and most of the view lies below it (the floor beyond the edge, a lower level ahead).
  SyntheticScene scene;
  scene.boxes.push_back({ Eigen::Vector3d(-5.0, -5.0, 0.0), Eigen::Vector3d(0.7, 5.0, 0.5) });
  expectRefused(calibrate(render(camera(40.0, 1.5), scene)), "of the view below it");
}

TEST(CalibrationRefusal, NormalsLeanOffTheSurface)
{
  // Steep stairs filling the view from 0.3 m ahead (10 cm risers, 15 cm treads, 34 deg), a camera pitched 20 deg:
  // the nearest surface is a plane through the nosings, whose points' own normals are the treads' and risers'.
  SyntheticScene scene;
  for (int step = 0; step < 60; ++step)
    scene.boxes.push_back(
        { Eigen::Vector3d(0.3 + 0.15 * step, -3.0, 0.0), Eigen::Vector3d(8.0, 3.0, 0.10 * (step + 1)) });
  expectRefused(calibrate(render(camera(20.0, 1.0), scene)), "is not a surface: its points' own normals lean");
}

TEST(CalibrationRefusal, TooFewFloorPoints)
{
  // A patch of floor, 40 x 100 pixels: a surface, but 1000 floor points of the 2000 a fit needs.
  expectRefused(calibrate(floorPatch(40, 100)), "too few floor points");
}

TEST(CalibrationRefusal, FloorIsTooSmallAShareOfTheView)
{
  // A floor strip at the bottom of the view, the rest a wall of boxes' fronts at staggered depths below the floor's
  // horizon (so they are in its view): the floor is a small share of what it could be. The strip holds fewer than
  // min_floor_points (checked first), lowered here so that the share is what refuses.
  SyntheticScene scene;
  for (int i = 0; i < 8; ++i)
    scene.boxes.push_back(
        { Eigen::Vector3d(1.1 + 0.05 * (i % 2), -4.0 + i, 0.0), Eigen::Vector3d(1.5 + 0.05 * (i % 2), -3.0 + i, 3.0) });
  CalibrationParams params;
  params.min_floor_points = 500;
  expectRefused(calibrate(render(camera(20.0, 1.0), scene), params), "of the valid ROI points");
}

TEST(CalibrationRefusal, FloorNotFlatEnough)
{
  // Threshold: the floor is judged against the noise measured on it first; max_rms_m is the last bound.
  CalibrationParams strict;
  strict.max_rms_m = 0.0005;
  expectRefused(calibrate(render(camera(40.0, 1.0)), strict), "the floor is not flat enough: rms");
}

TEST(CalibrationRefusal, ImplausibleHeight)
{
  expectRefused(calibrate(render(camera(60.0, 2.9))), "implausible camera height");
}

TEST(CalibrationRefusal, FloorTooRoughForAnyDepthCamera)
{
  // Threshold: on the ray-cast scenes a rough floor's local normals lean first (a noisier sensor) or it splits into
  // surfaces (steps); the measured noise is checked against a limit below the Kinect v1's (b 1.6e-3 1/m).
  CalibrationParams strict;
  strict.max_noise_b_per_m = 0.001;
  expectRefused(calibrate(render(camera(40.0, 1.0)), strict), "the floor is too rough for any depth camera's noise");
}

TEST(CalibrationRefusal, CameraMovedFromTheSavedCalibration)
{
  // The saved calibration says 1.0 m; the floor is 1.3 m below the camera now.
  CalibrationParams params;
  params.expected_height_m = 1.0;
  expectRefused(calibrate(render(camera(40.0, 1.3)), params), "the camera moved, or this is not the floor");
}

TEST(CalibrationRefusal, FloorOffGravity)
{
  // Gravity says the camera is level in roll, the floor in view is rolled 6 deg (a cross slope).
  const SyntheticCamera rolled = camera(40.0, 1.0, 6.0);
  const Eigen::Vector3d up = camera(40.0, 1.0).floorPlane().normal;
  expectRefused(calibrateWithGravity(render(rolled), up, CalibrationParams()), "off gravity");
}

TEST(CalibrationRefusal, GravityVectorZero)
{
  expectRefused(calibrateWithGravity(render(camera(40.0, 1.0)), Eigen::Vector3d::Zero(), CalibrationParams()),
                "the gravity vector is zero or not finite");
}

// ---------------------------------------------------------------------------------------------------------------
// The thesis's steps (kLowestWellPopulated, kFullest): a region of interest, a slope histogram, height modes.

TEST(CalibrationRefusal, ThesisNoValidPointsInTheRegionOfInterest)
{
  // Points only outside the ROI (its top quarter of rows).
  OrganizedCloud cloud = render(camera(40.0, 1.0));
  for (int row = cloud.height / 4; row < cloud.height; ++row)
    for (int col = 0; col < cloud.width; ++col)
      cloud.points[static_cast<std::size_t>(row) * cloud.width + col].setConstant(kNan);
  expectRefused(calibrate(cloud, thesisMode()), "no valid points in the region of interest");
}

TEST(CalibrationRefusal, ThesisNoFloorLikeSlope)
{
  // A wall 0.9 m ahead fills the view: no slope between pixels a baseline apart is within 0..90 deg.
  SyntheticScene scene;
  scene.boxes.push_back({ Eigen::Vector3d(0.9, -10.0, 0.0), Eigen::Vector3d(1.0, 10.0, 3.0) });
  expectRefused(calibrate(render(camera(5.0, 1.0), scene), thesisMode()), "no floor-like slope in the region");
}

TEST(CalibrationRefusal, ThesisSlopeOutsideThePitchRange)
{
  // A camera looking straight down (88 deg): the slope estimate is beyond the pitch allowed (85 deg).
  expectRefused(calibrate(render(camera(88.0, 1.0)), thesisMode()), "outside the plausible pitch range");
}

TEST(CalibrationRefusal, ThesisPlaneDisagreesWithTheSlopeEstimate)
{
  // The thesis's fullest height mode on stairs (17 cm risers, 28 cm treads) from 0.3 m ahead, pitch 40 deg: the
  // plane through the fullest height bin has another tilt than the slope histogram's estimate.
  CalibrationParams params = thesisMode();
  params.floor_mode = FloorModeChoice::kFullest;
  SyntheticScene scene;
  for (int step = 0; step < 40; ++step)
    scene.boxes.push_back(
        { Eigen::Vector3d(0.3 + 0.28 * step, -3.0, 0.0), Eigen::Vector3d(8.0, 3.0, 0.17 * (step + 1)) });
  expectRefused(calibrate(render(camera(40.0, 1.0), scene), params), "disagrees with the slope estimate");
}

TEST(CalibrationRefusal, ThesisStaircaseInclineIsNotASurface)
{
  // The thesis's one baseline (100 rows) spans several treads of a staircase filling the view: its slope is the
  // incline's, and the plane there runs through the nosings, whose points' own slope is the treads'.
  CalibrationParams params = thesisMode();
  params.floor_mode = FloorModeChoice::kFullest;
  SyntheticScene scene;
  for (int step = 0; step < 12; ++step)
    scene.boxes.push_back(
        { Eigen::Vector3d(0.6 + 0.28 * step, -3.0, 0.0), Eigen::Vector3d(8.0, 3.0, 0.17 * (step + 1)) });
  const CalibrationResult result = calibrate(render(camera(30.0, 1.0), scene), params);
  expectRefused(result, "is not a surface: its points' own slope is");
}

}  // namespace
}  // namespace floor_features
