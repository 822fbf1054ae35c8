// Tests of the simulator's sensor models beyond Kinect v1 (active stereo, time of flight) and its camera presets:
// their noise, losses and flying pixels, their YAML keys, and low and level mounts.
#include "floor_features/sim/simulator.h"
#include "support/simulator_scene.h"
#include "support/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
using namespace test;

struct ModelCase
{
  const char* name;
  const char* camera_model;
  SensorModel sensor;
};

/// Each preset with the camera it comes with (the D4xx's disparity focal length is that camera's fx).
std::vector<ModelCase> modelCases()
{
  return { { "kinect_v1", "kinect_v1_640x480", SensorModel::kinectV1() },
           { "realsense_d4xx", "d415_1280x720", SensorModel::realsenseD4xx(920.0) },
           { "time_of_flight", "kinect_v2_512x424", SensorModel::timeOfFlight() } };
}

Scene presetScene(const char* camera_model, const std::string& camera_extra, const std::string& rest = "")
{
  return loadOrDie(std::string("name: s\ncamera: {model: ") + camera_model + ", " + camera_extra + "}\n" + rest);
}

TEST(SimulatorSensorTest, PresetsPredictTheirNoise)
{
  const SensorModel kinect = SensorModel::kinectV1();
  const SensorModel stereo = SensorModel::realsenseD4xx(920.0);
  const SensorModel tof = SensorModel::timeOfFlight();
  for (const double z : { 1.0, 2.5, 4.0 })
  {
    EXPECT_NEAR(kinect.depthSigmaM(z), 1.61e-3 * z * z, 0.02e-3 * z * z);
    EXPECT_NEAR(stereo.depthSigmaM(z), z * z * 0.08 / (920.0 * 0.055), 1e-12);
    EXPECT_NEAR(tof.depthSigmaM(z), 0.0015 + 0.0015 * z, 1e-12);
    EXPECT_NEAR(kinect.depthStepM(z), z * z * 0.125 / (580.0 * 0.075), 1e-12);
    EXPECT_NEAR(stereo.depthStepM(z), z * z / 32.0 / (920.0 * 0.055), 1e-12);
    EXPECT_EQ(tof.depthStepM(z), 0.0);  // no quantisation
    EXPECT_EQ(SensorModel::ideal().depthSigmaM(z), 0.0);
  }
  EXPECT_EQ(kinect.type, SensorModel::Type::kStructuredLight);
  EXPECT_EQ(SensorModel().type, SensorModel::Type::kStructuredLight);  // the default stays Kinect v1
  EXPECT_EQ(stereo.type, SensorModel::Type::kActiveStereo);
  EXPECT_EQ(tof.type, SensorModel::Type::kTimeOfFlight);
  EXPECT_DOUBLE_EQ(stereo.min_range_m, 0.3);
  EXPECT_DOUBLE_EQ(stereo.max_range_m, 6.0);
  EXPECT_DOUBLE_EQ(tof.min_range_m, 0.5);
  EXPECT_DOUBLE_EQ(tof.max_range_m, 5.0);
  for (const SensorModel& s : { kinect, stereo, tof })
    EXPECT_EQ(s.validate(), "");
}

TEST(SimulatorSensorTest, MeasuredFloorNoiseFollowsEachModel)
{
  // A level floor 1 m below, 30 deg down: floor at 1.5, 2.5, 3.5 m in every preset's view. The depth error of
  // the pixels within 3 % of each range, over 3 frames, against depthSigmaM there.
  for (const ModelCase& m : test::sweepCases("measured noise per model", modelCases()))
  {
    const Scene scene = presetScene(m.camera_model, "height_m: 1.0, pitch_deg: 30");
    const std::array<double, 3> ranges_m { 1.5, 2.5, 3.5 };
    std::array<double, 3> sum {}, sum2 {};
    std::array<int, 3> count {};
    SimulatedFrame frame;
    for (std::uint64_t f = 0; f < 3; ++f)
    {
      renderFrame(scene, m.sensor, frame, f);  // each frame serves every range
      for (std::size_t k = 0; k < ranges_m.size(); ++k)
        for (std::size_t i = 0; i < frame.depth_m.size(); ++i)
        {
          const double z = ranges_m[k];
          if (std::isnan(frame.depth_m[i]) || std::abs(frame.true_depth_m[i] - z) > 0.03 * z)
            continue;
          const double e = frame.depth_m[i] - frame.true_depth_m[i];
          sum[k] += e;
          sum2[k] += e * e;
          ++count[k];
        }
    }
    for (std::size_t k = 0; k < ranges_m.size(); ++k)
    {
      const double z = ranges_m[k];
      ASSERT_GT(count[k], 2000) << m.name << " z " << z;
      const double mean = sum[k] / count[k];
      const double sigma = std::sqrt(sum2[k] / count[k] - mean * mean);
      const double model = m.sensor.depthSigmaM(z);
      std::printf("%-15s sigma_z at %.1f m: model %5.2f mm, measured %5.2f mm (%d px)\n", m.name, z, 1e3 * model,
                  1e3 * sigma, count[k]);
      EXPECT_NEAR(sigma, model, 0.2 * model) << m.name << " z " << z;
      EXPECT_LT(std::abs(mean), 0.2 * model) << m.name << " z " << z;  // unbiased
    }
  }
}

/// Pixels whose measured depth is off the truth by more than the noise and the quantisation explain, and
/// whether each of them sits at an object's edge (a 3x3 neighbour on another object, more than 5 cm nearer or
/// farther) and between the two surfaces.
struct FlyingCount
{
  int off = 0;
  int off_at_edge_between = 0;
  int edge_pixels = 0;
};

FlyingCount countFlyingPixels(const SimulatedFrame& frame, const SensorModel& sensor)
{
  FlyingCount c;
  const int w = frame.intrinsics.width;
  const int h = frame.intrinsics.height;
  for (int v = 1; v + 1 < h; ++v)
    for (int u = 1; u + 1 < w; ++u)
    {
      const std::size_t i = index(frame, u, v);
      const double z_true = frame.true_depth_m[i];
      double lo = z_true, hi = z_true;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du)
        {
          const std::size_t j = index(frame, u + du, v + dv);
          const double zn = frame.true_depth_m[j];
          if (std::isfinite(zn) && frame.object[j] != frame.object[i])
          {
            lo = std::min(lo, zn);
            hi = std::max(hi, zn);
          }
        }
      const bool edge = hi - lo > sensor.flying_pixel_min_jump_m;
      if (std::isnan(frame.depth_m[i]))
        continue;
      c.edge_pixels += edge;
      const double z = frame.depth_m[i];
      if (std::abs(z - z_true) <= 5.0 * sensor.depthSigmaM(z_true) + sensor.depthStepM(z_true) + 0.01)
        continue;
      ++c.off;
      c.off_at_edge_between += edge && z >= lo - 0.02 && z <= hi + 0.02;
    }
  return c;
}

TEST(SimulatorSensorTest, FlyingPixelsAtABoxEdgeOnlyWithTimeOfFlight)
{
  for (const ModelCase& m : modelCases())
  {
    const Scene scene = presetScene(m.camera_model, "height_m: 1.0, pitch_deg: 40",
                                    "objects:\n  - {type: box, at_m: [1.6, 0.0], size_m: [0.4, 0.4, 0.3]}\n");
    SimulatedFrame frame;
    renderFrame(scene, m.sensor, frame);
    const FlyingCount c = countFlyingPixels(frame, m.sensor);
    std::printf("%-15s box edges: %d edge pixels with a return, %d off the truth (%d of them between the surfaces)\n",
                m.name, c.edge_pixels, c.off, c.off_at_edge_between);
    ASSERT_GT(c.edge_pixels, 200) << m.name;
    if (m.sensor.type == SensorModel::Type::kTimeOfFlight)
    {
      // Half the edge pixels fly (flying_pixel_probability); one of those lands uniformly between the
      // surfaces, mostly farther from its own than the noise.
      EXPECT_GT(c.off, 0.2 * c.edge_pixels) << m.name;
      EXPECT_LT(c.off, 0.6 * c.edge_pixels) << m.name;
      EXPECT_EQ(c.off_at_edge_between, c.off) << m.name;  // every one at an edge, between its two surfaces
    }
    else
    {
      EXPECT_EQ(c.off, 0) << m.name;
    }
  }
  // Switched off, the time-of-flight camera has none either.
  SensorModel tof = SensorModel::timeOfFlight();
  tof.flying_pixels = false;
  const Scene scene = presetScene("kinect_v2_512x424", "height_m: 1.0, pitch_deg: 40",
                                  "objects:\n  - {type: box, at_m: [1.6, 0.0], size_m: [0.4, 0.4, 0.3]}\n");
  SimulatedFrame frame;
  renderFrame(scene, tof, frame);
  EXPECT_EQ(countFlyingPixels(frame, tof).off, 0);
}

TEST(SimulatorSensorTest, StereoFloorHolesAreBlobsOfTheConfiguredFraction)
{
  const Scene scene = presetScene("d415_1280x720", "height_m: 1.0, pitch_deg: 40");
  for (const double fraction : { 0.03, 0.08 })
  {
    SensorModel stereo = SensorModel::realsenseD4xx(scene.camera.intrinsics.fx);
    stereo.hole_fraction = fraction;
    SimulatedFrame frame;
    renderFrame(scene, stereo, frame, 3);
    const std::uint8_t hole = static_cast<std::uint8_t>(PixelLoss::kNoTexture);
    const std::uint8_t none = static_cast<std::uint8_t>(PixelLoss::kNone);
    const int w = frame.intrinsics.width;
    long candidates = 0, holes = 0, hole_neighbours = 0, neighbours = 0;
    for (int v = 1; v + 1 < frame.intrinsics.height; ++v)
      for (int u = 1; u + 1 < w; ++u)
      {
        const std::size_t i = index(frame, u, v);
        if (frame.loss[i] != hole && frame.loss[i] != none)
          continue;
        ++candidates;  // all of them floor here
        if (frame.loss[i] != hole)
          continue;
        ++holes;
        EXPECT_TRUE(std::isnan(frame.depth_m[i]) && frame.depth.data[i] == 0);
        for (const std::size_t j : { i - 1, i + 1, i - w, i + w })
        {
          if (frame.loss[j] != hole && frame.loss[j] != none)
            continue;
          ++neighbours;
          hole_neighbours += frame.loss[j] == hole;
        }
      }
    const double measured = static_cast<double>(holes) / candidates;
    const double clustering = static_cast<double>(hole_neighbours) / neighbours;
    std::printf(
        "D4xx floor holes: %.2f %% of the floor (configured %.0f %%); a hole's neighbour is a hole %.0f %% "
        "of the time\n",
        100 * measured, 100 * fraction, 100 * clustering);
    EXPECT_NEAR(measured, fraction, 0.35 * fraction);
    EXPECT_GT(clustering, 0.7);  // blobs, not salt (independent holes: `fraction`)
  }
  // Kinect v1 has none, and the field does not move with the scene: holes only where it is floor.
  SimulatedFrame kinect;
  renderFrame(scene, SensorModel::kinectV1(), kinect);
  EXPECT_EQ(std::count(kinect.loss.begin(), kinect.loss.end(), static_cast<std::uint8_t>(PixelLoss::kNoTexture)), 0);
  EXPECT_EQ(std::count(kinect.loss.begin(), kinect.loss.end(), static_cast<std::uint8_t>(PixelLoss::kOutOfView)), 0);
}

// A glossy floor: beyond glossy_min_range_m about glossy_fraction of the floor's returns lie beyond the floor along
// their rays (below it, toward the mirror image), in streaks along rows; nearer, none.
TEST(SimulatorSensorTest, GlossyFloorReturnsWrongDepthsInStreaksAlongRowsBeyondItsRange)
{
  Scene scene = loadOrDie(
      "name: s\ncamera: {model: d415_1280x720, height_m: 0.5, pitch_deg: 6}\n"
      "sensor: {type: active_stereo, floor_holes: false, dropouts: false, glossy_floor: true, glossy_min_range_m: 2.0,"
      " glossy_fraction: 0.03, glossy_streak_max_px: 12, glossy_streak_max_rows: 2}\n"
      "objects:\n  - {type: wall, name: end, from_m: [5.0, -3.0], to_m: [5.0, 3.0], height_m: 2.5}\n");
  SimulatedFrame frame;
  renderFrame(scene, frame, 2);
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  std::vector<char> wrong(frame.depth_m.size(), 0);
  long far_floor = 0, far_wrong = 0, near_wrong = 0, along_rows = 0, across_rows = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
    {
      const std::size_t i = index(frame, u, v);
      if (frame.object[i] != -1 || !std::isfinite(frame.depth_m[i]))
        continue;
      const double z = frame.true_depth_m[i];
      // Beyond 6 sigma of the disparity noise and a depth step: no noise puts a return there.
      const bool beyond = frame.depth_m[i] > z + 6.0 * scene.sensor.depthSigmaM(z) + scene.sensor.depthStepM(z);
      wrong[i] = beyond;
      if (z < 2.0)
        near_wrong += beyond;
      else
      {
        ++far_floor;
        far_wrong += beyond;
      }
    }
  for (int v = 1; v + 1 < h; ++v)
    for (int u = 1; u + 1 < w; ++u)
    {
      const std::size_t i = index(frame, u, v);
      if (!wrong[i])
        continue;
      along_rows += wrong[i - 1] + wrong[i + 1];
      across_rows += wrong[i - w] + wrong[i + w];
    }
  const double share = static_cast<double>(far_wrong) / std::max(1L, far_floor);
  std::printf(
      "glossy floor: %.2f %% of %ld far floor returns wrong (configured 3 %%), %ld near; neighbours along rows "
      "%ld, across %ld\n",
      100.0 * share, far_floor, near_wrong, along_rows, across_rows);
  EXPECT_GT(far_floor, 10000L);
  EXPECT_EQ(near_wrong, 0L);
  // Some streaks' wrong disparity lies within the noise of the floor's (a uniform share of the way to the mirror).
  EXPECT_GT(share, 0.015);
  EXPECT_LT(share, 0.04);
  // Streaks along rows 1-12 px long, 1-2 rows tall: a pixel's wrong neighbours along its row 2 (L - 1) / L, across
  // 2 (H - 1) / H, on average about 1.7 and 0.7.
  EXPECT_GT(along_rows, 2 * across_rows);
  // Off, none: the same frame without the glossy floor has no return beyond the floor's noise.
  scene.sensor.glossy_floor = false;
  renderFrame(scene, frame, 2);
  long off_wrong = 0;
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i)
    if (frame.object[i] == -1 && std::isfinite(frame.depth_m[i]))
    {
      const double z = frame.true_depth_m[i];
      off_wrong += frame.depth_m[i] > z + 6.0 * scene.sensor.depthSigmaM(z) + scene.sensor.depthStepM(z);
    }
  EXPECT_EQ(off_wrong, 0L);
  // A time of flight has no such model: its keys are refused.
  Scene tof;
  std::string error;
  EXPECT_FALSE(loadSceneString("name: t\nsensor: {type: time_of_flight, glossy_floor: true}\n", tof, &error));
  EXPECT_NE(error.find("glossy_floor"), std::string::npos) << error;
}

TEST(SimulatorSensorTest, StereoLeftBandIsBaselineTimesFocalOverDepthWide)
{
  const Scene scene = presetScene("d415_1280x720", "height_m: 1.0, pitch_deg: 40");
  SensorModel stereo = SensorModel::ideal();
  stereo = SensorModel::realsenseD4xx(scene.camera.intrinsics.fx);
  stereo.floor_holes = false;
  stereo.dropouts = false;
  SimulatedFrame frame;
  renderFrame(scene, stereo, frame);
  const double fb = stereo.disparity_focal_px * stereo.baseline_m;
  int rows = 0;
  for (int v = 400; v < 720; v += 40)
  {
    int band = 0;
    while (frame.loss[index(frame, band, v)] == static_cast<std::uint8_t>(PixelLoss::kOutOfView))
      ++band;
    const double expected = fb / frame.true_depth_m[index(frame, band, v)];  // 50 px at 1 m
    EXPECT_NEAR(band, expected, 1.0) << "row " << v;
    EXPECT_GT(band, 15);
    ++rows;
  }
  EXPECT_EQ(rows, 8);
  stereo.invalid_left_band = false;
  renderFrame(scene, stereo, frame);
  EXPECT_EQ(std::count(frame.loss.begin(), frame.loss.end(), static_cast<std::uint8_t>(PixelLoss::kOutOfView)), 0);
}

TEST(SimulatorSensorTest, EveryModelIsDeterministicInSeedAndFrame)
{
  for (const ModelCase& m : modelCases())
  {
    const Scene scene = presetScene(m.camera_model, "height_m: 1.0, pitch_deg: 40",
                                    "objects:\n  - {type: box, at_m: [1.6, 0.0], size_m: [0.4, 0.4, 0.3]}\n");
    SimulatedFrame a, b, c, d;
    renderFrame(scene, m.sensor, a, 5);
    renderFrame(scene, m.sensor, b, 5);
    renderFrame(scene, m.sensor, c, 6);
    SensorModel reseeded = m.sensor;
    reseeded.seed = 2;
    renderFrame(scene, reseeded, d, 5);
    EXPECT_EQ(a.depth.data, b.depth.data) << m.name;
    EXPECT_EQ(a.loss, b.loss) << m.name;
    EXPECT_NE(a.depth.data, c.depth.data) << m.name;
    EXPECT_NE(a.depth.data, d.depth.data) << m.name;
  }
}

TEST(SimulatorSensorTest, CameraPresets)
{
  struct Expected
  {
    const char* name;
    int width, height;
    double fx, cx, cy;
  };
  for (const Expected& e : { Expected { "kinect_v1_640x480", 640, 480, 525.0, 319.5, 239.5 },
                             Expected { "qvga_320x240", 320, 240, 262.5, 159.5, 119.5 },
                             Expected { "d415_1280x720", 1280, 720, 920.0, 640.0, 360.0 },
                             Expected { "d435_848x480", 848, 480, 420.0, 423.5, 239.5 },
                             Expected { "d4xx_424x240", 424, 240, 307.8534, 204.4733, 121.6578 },
                             Expected { "kinect_v2_512x424", 512, 424, 365.0, 256.0, 212.0 } })
  {
    CameraIntrinsics k;
    ASSERT_TRUE(cameraPreset(e.name, k)) << e.name;
    EXPECT_EQ(k.width, e.width) << e.name;
    EXPECT_EQ(k.height, e.height) << e.name;
    EXPECT_NEAR(k.fx, e.fx, 1e-9) << e.name;
    EXPECT_NEAR(k.fy, e.fx, 0.02) << e.name;
    EXPECT_NEAR(k.cx, e.cx, 1e-9) << e.name;
    EXPECT_NEAR(k.cy, e.cy, 1e-9) << e.name;
    // The same through a scene.
    const Scene scene = loadOrDie(std::string("name: c\ncamera: {model: ") + e.name + "}\n");
    EXPECT_EQ(scene.camera.intrinsics.width, e.width);
    EXPECT_NEAR(scene.camera.intrinsics.fx, e.fx, 1e-9);
    EXPECT_NEAR(scene.camera.intrinsics.cy, e.cy, 1e-9);
  }
  CameraIntrinsics k;
  EXPECT_FALSE(cameraPreset("kinect_v3", k));
  // The default camera is the Kinect v1 preset.
  ASSERT_TRUE(cameraPreset("kinect_v1_640x480", k));
  const Scene plain = loadOrDie(kPlainFloor);
  EXPECT_EQ(plain.camera.intrinsics.fx, k.fx);
  EXPECT_EQ(plain.camera.intrinsics.cx, k.cx);
  // A preset at another resolution keeps its field of view; explicit keys win.
  const Scene half = loadOrDie("name: h\ncamera: {model: d415_1280x720, image_width: 640, image_height: 360}\n");
  EXPECT_NEAR(half.camera.intrinsics.fx, 460.0, 1e-9);
  EXPECT_NEAR(half.camera.intrinsics.cx, 319.5, 1e-9);
  const Scene fx = loadOrDie("name: f\ncamera: {model: d415_1280x720, fx: 930}\n");
  EXPECT_NEAR(fx.camera.intrinsics.fx, 930.0, 1e-9);
  EXPECT_NEAR(fx.camera.intrinsics.fy, 920.0, 1e-9);
  Scene scene;
  std::string error;
  EXPECT_FALSE(loadSceneString("name: x\ncamera: {model: kinect_v3}\n", scene, &error));
  EXPECT_NE(error.find("d415_1280x720"), std::string::npos) << error;  // names the presets
}

TEST(SimulatorSensorTest, SensorYamlKeys)
{
  // No sensor block and `type: structured_light` are both Kinect v1.
  const Scene plain = loadOrDie(kPlainFloor);
  const Scene sl = loadOrDie("name: s\nsensor: {type: structured_light}\n");
  for (const Scene* s : { &plain, &sl })
  {
    EXPECT_EQ(s->sensor.type, SensorModel::Type::kStructuredLight);
    EXPECT_EQ(s->sensor.disparity_focal_px, 580.0);
    EXPECT_EQ(s->sensor.baseline_m, 0.075);
    EXPECT_FALSE(s->sensor.floor_holes || s->sensor.invalid_left_band || s->sensor.flying_pixels);
  }
  // Active stereo takes its disparity focal length from the scene's camera, unless given.
  const Scene d435 =
      loadOrDie("name: s\ncamera: {model: d435_848x480}\nsensor: {type: active_stereo, baseline_m: 0.05}\n");
  EXPECT_EQ(d435.sensor.type, SensorModel::Type::kActiveStereo);
  EXPECT_EQ(d435.sensor.disparity_focal_px, 420.0);
  EXPECT_EQ(d435.sensor.baseline_m, 0.05);
  EXPECT_EQ(d435.sensor.projector_offset_m.x(), 0.05);  // the right imager moves with the baseline
  EXPECT_EQ(d435.sensor.disparity_step_px, 1.0 / 32.0);
  EXPECT_TRUE(d435.sensor.floor_holes && d435.sensor.invalid_left_band);
  const Scene tuned = loadOrDie(
      "name: s\nsensor: {type: active_stereo, disparity_focal_px: 600, hole_fraction: 0.05, hole_scale_px: 12, "
      "invalid_left_band: false, min_range_m: 0.4, max_range_m: 8}\n");
  EXPECT_EQ(tuned.sensor.disparity_focal_px, 600.0);
  EXPECT_EQ(tuned.sensor.hole_fraction, 0.05);
  EXPECT_EQ(tuned.sensor.hole_scale_px, 12.0);
  EXPECT_FALSE(tuned.sensor.invalid_left_band);
  EXPECT_EQ(tuned.sensor.max_range_m, 8.0);
  const Scene tof = loadOrDie(
      "name: s\nsensor: {type: time_of_flight, tof_sigma_a_m: 0.002, tof_sigma_b: 0.001, flying_pixel_probability: "
      "0.3, flying_pixel_min_jump_m: 0.1}\n");
  EXPECT_EQ(tof.sensor.type, SensorModel::Type::kTimeOfFlight);
  EXPECT_NEAR(tof.sensor.depthSigmaM(2.0), 0.004, 1e-12);
  EXPECT_EQ(tof.sensor.flying_pixel_probability, 0.3);
  EXPECT_EQ(tof.sensor.flying_pixel_min_jump_m, 0.1);
  // `ideal` keeps the type and switches its effects off.
  const Scene ideal = loadOrDie("name: s\nsensor: {type: time_of_flight, ideal: true}\n");
  EXPECT_EQ(ideal.sensor.type, SensorModel::Type::kTimeOfFlight);
  EXPECT_FALSE(ideal.sensor.noise || ideal.sensor.flying_pixels || ideal.sensor.limit_range);

  Scene scene;
  std::string error;
  const auto refused = [&](const std::string& sensor, const std::string& word)
  {
    EXPECT_FALSE(loadSceneString("name: x\nsensor: " + sensor + "\n", scene, &error)) << sensor;
    EXPECT_NE(error.find(word), std::string::npos) << error;
  };
  refused("{type: lidar}", "lidar");
  refused("{type: active_stereo, hole_fracton: 0.1}", "hole_fracton");  // unknown keys are still refused
  refused("{hole_fracton: 0.1}", "hole_fracton");
  refused("{type: structured_light, tof_sigma_b: 0.001}", "tof_sigma_b");  // the other kind's noise
  refused("{type: time_of_flight, disparity_sigma_px: 0.1}", "disparity_sigma_px");
  refused("{type: active_stereo, hole_fraction: 1.5}", "hole fraction");
  refused("{type: time_of_flight, flying_pixel_probability: -1}", "flying-pixel");
}

TEST(SimulatorSensorTest, LowAndLevelMountsSeeTheFloorUpToTheHorizon)
{
  // Pitch 0-15 deg, height 0.3-1.3 m: exact floor depths below the horizon, nothing above it; with each
  // sensor the far floor ends in range or grazing losses, never in a return beyond the range.
  std::vector<std::pair<double, double>> mounts;  // pitch [deg], height [m]
  for (const double pitch_deg : { 0.0, 6.0, 15.0 })
    for (const double height : { 0.3, 0.8, 1.3 })
      mounts.emplace_back(pitch_deg, height);
  for (const auto& mount : test::sweepCases("low and level mounts", mounts))
  {
    const double pitch_deg = mount.first, height = mount.second;
    {
      const Scene scene = presetScene(
          "d415_1280x720", "height_m: " + std::to_string(height) + ", pitch_deg: " + std::to_string(pitch_deg));
      SimulatedFrame frame;
      renderFrame(scene, SensorModel::ideal(), frame);
      const CameraIntrinsics& k = frame.intrinsics;
      const double horizon_v = k.cy - k.fy * std::tan(pitch_deg * kDeg);
      const Plane plane = planeFromPose(height, pitch_deg * kDeg, 0.0);
      for (int v = 0; v < k.height; v += 9)
      {
        const std::size_t i = index(frame, 640, v);
        if (v < horizon_v - 0.5)
        {
          EXPECT_EQ(frame.loss[i], static_cast<std::uint8_t>(PixelLoss::kNoSurface)) << "row " << v;
        }
        else if (v > horizon_v + 0.5)
        {
          const double expected = analyticFloorDepth(plane, k, 640, v);
          EXPECT_NEAR(frame.true_depth_m[i], expected, 1e-5 * expected) << "row " << v;
        }
      }
      for (const ModelCase& m : modelCases())
      {
        renderFrame(scene, m.sensor, frame);
        int returns = 0;
        for (std::size_t i = 0; i < frame.depth_m.size(); ++i)
        {
          if (std::isnan(frame.depth_m[i]))
            continue;
          ++returns;
          ASSERT_LE(frame.depth_m[i], m.sensor.max_range_m) << m.name;
          ASSERT_GE(frame.depth_m[i], m.sensor.min_range_m) << m.name;
        }
        EXPECT_GT(returns, 0.05 * frame.depth_m.size()) << m.name << " pitch " << pitch_deg << " h " << height;
      }
    }
  }
}

}  // namespace
}  // namespace floor_features
