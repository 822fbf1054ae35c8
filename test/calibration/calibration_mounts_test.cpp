// Calibration on every mount and scene the simulator renders: right, or refused with a reason, never
// silently wrong. Each case also runs the thesis's literal method (appendix B: the fullest height bin) on the same
// frame, and the figures go to the log as a table ("[ table ]" lines) for the report.
#include "floor_features/calibration/calibration.h"
#include "floor_features/sim/simulator.h"
#include "support/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
constexpr double kDeg = 3.14159265358979323846 / 180.0;

double normalAngleDeg(const Plane& a, const Plane& b)
{
  return std::acos(std::max(-1.0, std::min(1.0, a.normal.normalized().dot(b.normal.normalized())))) / kDeg;
}

struct Outcome
{
  bool ok = false;
  std::string reason;
  double angle_deg = 0.0;
  double height_mm = 0.0;
};

Outcome judge(const CalibrationResult& result, const Plane& truth)
{
  Outcome o;
  o.ok = result.ok;
  o.reason = result.reason;
  if (result.ok)
  {
    o.angle_deg = normalAngleDeg(result.plane, truth);
    o.height_mm = std::fabs(result.height_m - truth.d) * 1000.0;
  }
  return o;
}

std::string figures(const Outcome& o)
{
  std::ostringstream out;
  out.precision(3);
  if (o.ok)
    out << o.angle_deg << " deg / " << o.height_mm << " mm";
  else
    out << "refused";
  return out.str();
}

/// Renders a scene and calibrates it with the default method and with the thesis's literal one.
struct Case
{
  Scene scene;
  SimulatedFrame frame;
  Outcome now;
  Outcome thesis;
};

/// Renders a loaded scene and calibrates it both ways; one table line.
Case runScene(const Scene& scene, const std::string& label)
{
  Case c;
  c.scene = scene;
  renderFrame(c.scene, c.frame);
  c.now = judge(calibrate(c.frame.cloud), c.scene.floorPlane());
  CalibrationParams literal;
  literal.floor_mode = FloorModeChoice::kFullest;
  c.thesis = judge(calibrate(c.frame.cloud, literal), c.scene.floorPlane());
  std::printf("[ table    ] %-44s | %-24s | thesis %s\n", label.c_str(), figures(c.now).c_str(),
              figures(c.thesis).c_str());
  if (!c.now.ok)
    std::printf("[ refused  ] %s: %s\n", label.c_str(), c.now.reason.c_str());
  return c;
}

Case run(const std::string& yaml, const std::string& label)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneString(yaml, scene, &error)) << label << ": " << error;
  return runScene(scene, label);
}

std::string camera(double height_m, double pitch_deg, double roll_deg)
{
  std::ostringstream out;
  out << "camera: {height_m: " << height_m << ", pitch_deg: " << pitch_deg << ", roll_deg: " << roll_deg << "}\n";
  return out.str();
}

/// A camera pose of a mount sweep.
struct Mount
{
  double pitch_deg, height_m, roll_deg;
};

/// Pitch 0-70 deg, height 0.3-1.5 m, roll -10..10 deg, but for the steep low ones that see the floor nearer than the
/// cameras do (0.3-0.5 m).
std::vector<Mount> everyMount()
{
  std::vector<Mount> mounts;
  for (double pitch : { 0.0, 6.0, 15.0, 30.0, 50.0, 70.0 })
    for (double height : { 0.3, 0.8, 1.5 })
      for (double roll : { -10.0, 0.0, 10.0 })
        if (!(pitch >= 70.0 && height < 0.5))
          mounts.push_back({ pitch, height, roll });
  return mounts;
}

std::string label(const char* what, double height_m, double pitch_deg, double roll_deg)
{
  std::ostringstream out;
  out << what << " h " << height_m << " pitch " << pitch_deg << " roll " << roll_deg;
  return out.str();
}

/// The simulator's sensor models, each with the camera it comes in.
struct Sensor
{
  const char* name;
  const char* camera_model;
  const char* type;
};
const Sensor kSensors[] = { { "kinect v1", "kinect_v1_640x480", "structured_light" },
                            { "d415 active stereo", "d415_1280x720", "active_stereo" },
                            { "kinect v2 time of flight", "kinect_v2_512x424", "time_of_flight" } };

std::string sensorFloorScene(const Sensor& sensor, double height_m, double pitch_deg, double roll_deg)
{
  std::ostringstream yaml;
  yaml << "name: sensor\ndescription: level floor\ncamera: {model: " << sensor.camera_model
       << ", height_m: " << height_m << ", pitch_deg: " << pitch_deg << ", roll_deg: " << roll_deg
       << "}\nsensor: {type: " << sensor.type << "}\n";
  return yaml.str();
}

void expectRight(const Case& c, double max_angle_deg, double max_height_mm, const std::string& what)
{
  ASSERT_TRUE(c.now.ok) << what << ": " << c.now.reason;
  EXPECT_LE(c.now.angle_deg, max_angle_deg) << what;
  EXPECT_LE(c.now.height_mm, max_height_mm) << what;
}

void expectRightOrRefused(const Case& c, double max_angle_deg, double max_height_mm, const std::string& what)
{
  if (!c.now.ok)
  {
    EXPECT_FALSE(c.now.reason.empty()) << what;
    return;
  }
  EXPECT_LE(c.now.angle_deg, max_angle_deg) << what;
  EXPECT_LE(c.now.height_mm, max_height_mm) << what;
}

// ------------------------------------------------------------------------------------------------
// Level floor, every mount: the thesis's (pitch 30-70 deg) within 0.2 deg / 3 mm, horizontal and low ones
// (0-15 deg, floor 2-5 m away at 0 deg) within 0.3 deg / 10 mm.

TEST(CalibrationMounts, LevelFloorEveryMount)
{
  for (const Mount& m : test::sweepCases("level floor mounts", everyMount()))
  {
    const std::string what = label("level floor", m.height_m, m.pitch_deg, m.roll_deg);
    const Case c = run("name: level\ndescription: level floor\n" + camera(m.height_m, m.pitch_deg, m.roll_deg), what);
    if (m.pitch_deg >= 30.0)
      expectRight(c, 0.2, 3.0, what);
    else
      expectRight(c, 0.3, 10.0, what);
  }
}

// ------------------------------------------------------------------------------------------------
// Every sensor model of the simulator (structured light, active stereo at 1280x720, time of flight at 512x424),
// pitch 0-70 deg, height 0.3-1.5 m, roll -10..10 deg: horizontal and low mounts within 0.3 deg / 10 mm, the
// thesis's within 0.2 deg / 3 mm.

TEST(CalibrationMounts, EverySensorModel)
{
  struct SensorMount
  {
    Sensor sensor;
    Mount mount;
  };
  std::vector<SensorMount> cases;
  for (const Sensor& sensor : kSensors)
    for (const Mount& m : everyMount())
      cases.push_back({ sensor, m });
  for (const SensorMount& sm : test::sweepCases("sensor mounts", cases))
  {
    const Mount& m = sm.mount;
    const std::string what = label(sm.sensor.name, m.height_m, m.pitch_deg, m.roll_deg);
    const Case c = run(sensorFloorScene(sm.sensor, m.height_m, m.pitch_deg, m.roll_deg), what);
    // Nearest floor in view: the bottom row's ray. Beyond 2.5 m a structured-light camera's disparity steps
    // (4.6 cm at 4 m) terrace the floor: there it is right to within 0.5 deg / 30 mm, or refused.
    const double bottom_ray_deg =
        m.pitch_deg + std::atan(0.5 * c.frame.intrinsics.height / c.frame.intrinsics.fy) / kDeg;
    const double nearest_floor_m = m.height_m / std::tan(bottom_ray_deg * kDeg);
    if (nearest_floor_m > 2.5)
      expectRightOrRefused(c, 0.5, 30.0, what);
    else if (m.pitch_deg >= 30.0)
      expectRight(c, 0.2, 3.0, what);
    else
      expectRight(c, 0.3, 10.0, what);
  }
}

// ------------------------------------------------------------------------------------------------
// The noise model measured on the floor matches each sensor's: sigma_z at 1.5 and 2.5 m within 30 % of the
// simulator's, and the disparity step (quantisation) within 30 % where the sensor has one, 0 where not.

TEST(CalibrationMounts, NoiseModelMeasuredPerSensor)
{
  for (const Sensor& sensor :
       test::sweepCases("noise per sensor", std::vector<Sensor>(std::begin(kSensors), std::end(kSensors))))
  {
    const std::string yaml = sensorFloorScene(sensor, 1.0, 30.0, 0.0);
    Scene scene;
    std::string error;
    ASSERT_TRUE(loadSceneString(yaml, scene, &error)) << error;
    SimulatedFrame frame;
    renderFrame(scene, frame);
    const CalibrationResult result = calibrate(frame.cloud);
    ASSERT_TRUE(result.ok) << sensor.type << ": " << result.reason;
    ASSERT_TRUE(result.noise.measured);
    for (double z : { 1.5, 2.5 })
    {
      // The simulator's sigma plus, for structured light, the disparity step's own spread (step / sqrt(12)).
      const double step = scene.sensor.depthStepM(z);
      const double truth = std::sqrt(std::pow(scene.sensor.depthSigmaM(z), 2) + step * step / 12.0);
      std::printf("[ noise    ] %s at %.1f m: measured %.2f mm, simulated %.2f mm; quantisation %.3g (sim %.3g) /m\n",
                  sensor.type, z, result.noise.sigmaM(z) * 1000.0, truth * 1000.0, result.noise.quantisation_per_m,
                  scene.sensor.depthStepM(1.0));
      EXPECT_NEAR(result.noise.sigmaM(z), truth, 0.3 * truth) << sensor.type << " at " << z << " m";
    }
    // Kinect v1: 1/8 px disparity steps; the D4xx model: 1/32 px (visible beyond ~2 m); time of flight: none.
    const double step = scene.sensor.depthStepM(1.0);
    if (step > 0.0)
      EXPECT_NEAR(result.noise.quantisation_per_m, step, 0.3 * step) << sensor.type;
    else
      EXPECT_EQ(result.noise.quantisation_per_m, 0.0) << sensor.type;
  }
}

// ------------------------------------------------------------------------------------------------
// What lies farther away neither tilts nor replaces the floor: a 1:12 ramp or a lower level in the far half.

TEST(CalibrationMounts, RampInTheFarHalfDoesNotTiltTheFloor)
{
  for (double pitch : test::sweepCases("RampInTheFarHalfDoesNotTiltTheFloor", std::vector<double> { 30.0, 40.0, 50.0 }))
  {
    const double height = 1.0;
    // The far half of the view starts where the optical axis meets the floor.
    const double start = height / std::tan(pitch * kDeg);
    std::ostringstream yaml;
    yaml << "name: ramp_far\ndescription: a 1:12 ramp up in the far half\n"
         << camera(height, pitch, 0.0) << "objects:\n  - {type: ramp, direction: up, at_m: [" << start
         << ", 0], slope_deg: 4.76, length_m: 4, "
         << "width_m: 6, landing_m: 2}\n";
    const std::string what = label("1:12 ramp up in the far half", height, pitch, 0.0);
    expectRight(run(yaml.str(), what), 0.2, 3.0, what);
  }
}

TEST(CalibrationMounts, LowerLevelInTheFarHalfIsNotTheFloor)
{
  for (double pitch : test::sweepCases("LowerLevelInTheFarHalfIsNotTheFloor", std::vector<double> { 30.0, 40.0, 50.0 }))
  {
    const double height = 1.0;
    const double start = height / std::tan(pitch * kDeg);
    std::ostringstream yaml;
    yaml << "name: drop_far\ndescription: a lower level in the far half\n"
         << camera(height, pitch, 0.0) << "objects:\n  - {type: drop, at_m: [" << start
         << ", 0], width_m: 10, length_m: 10, depth_m: 0.4}\n";
    const std::string what = label("0.4 m lower level in the far half", height, pitch, 0.0);
    expectRight(run(yaml.str(), what), 0.2, 3.0, what);
  }
}

TEST(CalibrationMounts, StairsGoingDownAtStartUpAreNeverTheFloor)
{
  for (double distance : test::sweepCases("stairs down at start-up", std::vector<double> { 0.8, 1.2, 1.6 }))
  {
    std::ostringstream yaml;
    yaml << "name: stairs_down\ndescription: stairs going down ahead\n"
         << camera(1.0, 40.0, 0.0) << "objects:\n  - {type: stairs, direction: down, at_m: [" << distance
         << ", 0], rise_m: 0.18, tread_m: 0.28, count: 10, width_m: 3, landing_m: 2}\n";
    const std::string what = "stairs down " + std::to_string(distance).substr(0, 3) + " m ahead";
    expectRightOrRefused(run(yaml.str(), what), 0.2, 3.0, what);
  }
}

// ------------------------------------------------------------------------------------------------
// Box fronts, panels and walls facing the camera over half of the view: the floor, or a refusal; never a
// vertical face.

TEST(CalibrationMounts, BoxFrontsFacingTheCameraAreNeverTheFloor)
{
  std::vector<std::pair<double, double>> poses;  // pitch [deg], distance [m]
  for (double pitch : { 0.0, 5.0, 15.0, 25.0 })
    for (double distance : { 1.0, 1.5, 2.5 })
      poses.emplace_back(pitch, distance);
  for (const auto& pose : test::sweepCases("box fronts", poses))
  {
    const double pitch = pose.first, distance = pose.second;
    const double height = 0.8;
    std::ostringstream yaml;
    yaml << "name: fronts\ndescription: box fronts and a wall facing the camera\n"
         << camera(height, pitch, 0.0) << "objects:\n"
         << "  - {type: box, at_m: [" << distance << ", -0.6], size_m: [0.5, 0.8, 0.9]}\n"
         << "  - {type: box, at_m: [" << distance + 0.15 << ", 0.3], size_m: [0.5, 1.0, 1.2]}\n"
         << "  - {type: box, at_m: [" << distance - 0.1 << ", 1.2], size_m: [0.4, 0.8, 0.6]}\n"
         << "  - {type: wall, from_m: [" << distance + 0.8 << ", -4], to_m: [" << distance + 0.8
         << ", 4], height_m: 2.5}\n";
    const std::string what =
        label(("box fronts at " + std::to_string(distance).substr(0, 3) + " m").c_str(), height, pitch, 0.0);
    expectRightOrRefused(run(yaml.str(), what), 0.3, 10.0, what);
  }
}

// ------------------------------------------------------------------------------------------------
// The sensor scenes (src/sim/scenes/sensors): a D415 0.5 m up at 6 deg and a time-of-flight camera 0.3 m up and level
// are right; box fronts, a panel and a wall over half of a D435's view: the floor or a refusal; box fronts over the
// whole lower view, no floor in sight: refused.

TEST(CalibrationMounts, SensorScenes)
{
  const std::string dir = std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes/sensors/";
  auto load = [&dir](const std::string& name)
  {
    Scene scene;
    std::string error;
    EXPECT_TRUE(loadSceneFile(dir + name + ".yaml", scene, &error)) << error;
    return runScene(scene, name);
  };
  expectRight(load("low_mount_level_floor"), 0.3, 10.0, "low mount");
  expectRight(load("horizontal_mount_tof"), 0.3, 10.0, "horizontal time of flight");
  expectRightOrRefused(load("cluttered_boxes_front"), 0.3, 10.0, "box fronts over half of the view");
  const Case none = load("cluttered_no_floor");
  EXPECT_FALSE(none.now.ok) << "no floor in view, yet accepted at " << figures(none.now);
}

// ------------------------------------------------------------------------------------------------
// The scene library (thesis figures, ramps, stairs, holes): right within 0.2 deg / 3 mm, or refused.

TEST(CalibrationMounts, SceneLibrary)
{
  const std::string dir = std::string(FLOOR_FEATURES_SOURCE_DIR) + "/src/sim/scenes";
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".yaml")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 19u);
  for (const std::string& file : test::sweepCases("calibration scene library", files))
  {
    Scene scene;
    std::string error;
    ASSERT_TRUE(loadSceneFile(file, scene, &error)) << error;
    SimulatedFrame frame;
    renderFrame(scene, frame);
    const Outcome now = judge(calibrate(frame.cloud), scene.floorPlane());
    CalibrationParams literal;
    literal.floor_mode = FloorModeChoice::kFullest;
    const Outcome thesis = judge(calibrate(frame.cloud, literal), scene.floorPlane());
    std::printf("[ table    ] %-44s | %-24s | thesis %s\n", scene.name.c_str(), figures(now).c_str(),
                figures(thesis).c_str());
    if (now.ok)
    {
      EXPECT_LE(now.angle_deg, 0.2) << scene.name;
      EXPECT_LE(now.height_mm, 3.0) << scene.name;
    }
    else
    {
      std::printf("[ refused  ] %s: %s\n", scene.name.c_str(), now.reason.c_str());
      EXPECT_FALSE(now.reason.empty());
    }
  }
}

}  // namespace
}  // namespace floor_features
