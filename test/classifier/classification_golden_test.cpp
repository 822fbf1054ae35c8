// The classifier's answer, cell for cell, against the golden table (support/golden_table.h): here the sensor scenes
// (src/sim/scenes/sensors, 2 frames each, seeds 0 and 1) and the real frames of test/data/real, at 2 cm and 1 cm cells;
// the library scenes' lines are checked by classification_scenes_test, from the frames it classifies anyway.
// A change that means to change classes regenerates the table (and says so in its commit):
//   FLOOR_FEATURES_REGENERATE_GOLDEN=1 build/catkin/devel/lib/floor_features/classification_golden_test
//   FLOOR_FEATURES_REGENERATE_GOLDEN=1 build/catkin/devel/lib/floor_features/classification_scenes_test
// write the table into the source tree instead of comparing with it.
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/sim/simulator.h"
#include "support/classifier_evaluation.h"
#include "support/golden_table.h"
#include "support/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
const std::string kReal = FLOOR_FEATURES_TEST_DATA_DIR "/real/";
constexpr double kResolutions[] = { 0.02, 0.01 };

/// The sensor scenes' frames, each with the profile its sensor calls for.
void classifySensorScene(const Scene& scene, test::GoldenTable& table)
{
  for (double resolution : kResolutions)
  {
    ClassifierParams params;
    params.grid.resolution_m = resolution;
    params.noise.sensor_profile = test::sensorProfileOf(scene);
    FloorClassifier classifier(params);
    SimulatedFrame frame;
    for (int f = 0; f < test::kGoldenFramesPerScene; ++f)
    {
      renderFrame(scene, frame, static_cast<std::uint64_t>(f));
      const ClassifiedGrid& g = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
      table[test::goldenSceneKey(scene.name, f, resolution)] = test::goldenFingerprint(g);
    }
  }
}

CameraIntrinsics pinhole(double f, double cx, double cy, int width, int height)
{
  CameraIntrinsics k;
  k.fx = k.fy = f;
  k.cx = cx;
  k.cy = cy;
  k.width = width;
  k.height = height;
  return k;
}

/// A real frame's lines at one resolution.
struct RealCase
{
  const char* name;
  void (*classify)(const ClassifierParams& params,
                   const std::function<void(const std::string&, const ClassifiedGrid&)>& put);
};

// The reference planes of MANIFEST.md (as classification_real_test).
void milkCarton(const ClassifierParams& params,
                const std::function<void(const std::string&, const ClassifiedGrid&)>& put)
{
  std::string error;
  OrganizedCloud cloud;
  ASSERT_TRUE(readPcdCloud(kReal + "pcl_milk_cartoon_all_small_clorox.pcd", cloud, &error)) << error;
  FloorClassifier classifier(params);
  put("milk_cloud",
      classifier.classify(cloud, baseFromCamera(Plane::fromCoefficients(0.0044, -0.8207, -0.5714, 0.465))));
}

const Eigen::Isometry3d& grabberPose()
{
  static const Eigen::Isometry3d pose = baseFromCamera(Plane::fromCoefficients(0.0719, -0.6921, -0.7183, 0.715));
  return pose;
}

void grabberCloud(const ClassifierParams& params,
                  const std::function<void(const std::string&, const ClassifiedGrid&)>& put)
{
  std::string error;
  OrganizedCloud cloud;
  ASSERT_TRUE(readPcdCloud(kReal + "pcl_grabber_frame_20121214T142255.814212.pcd", cloud, &error)) << error;
  FloorClassifier classifier(params);
  put("grabber_cloud", classifier.classify(cloud, grabberPose()));
}

void grabberDepth(const ClassifierParams& params,
                  const std::function<void(const std::string&, const ClassifiedGrid&)>& put)
{
  std::string error;
  DepthImage16 depth;
  ASSERT_TRUE(readDepthImage(kReal + "pcl_grabber_frame_20121214T142255.814212_depth.tiff", depth, &error)) << error;
  FloorClassifier classifier(params);
  put("grabber_depth",
      classifier.classify(depth.view(), pinhole(525.0, 320.0, 240.0, depth.width, depth.height), grabberPose()));
}

// Kinect v2 stairs with the package's own calibration.
void stairperc(const ClassifierParams& params,
               const std::function<void(const std::string&, const ClassifiedGrid&)>& put)
{
  std::string error;
  DepthImage16 depth;
  ASSERT_TRUE(readDepthImage(kReal + "stairperc_0001_depth.png", depth, &error)) << error;
  const CameraIntrinsics k = pinhole(365.0, 256.0, 212.0, depth.width, depth.height);
  OrganizedCloud cloud;
  depthToCloud(depth.view(), k, cloud);
  const CalibrationResult calibration = calibrate(cloud);
  ASSERT_TRUE(calibration.ok) << calibration.reason;
  ClassifierParams tof = params;
  tof.noise.sensor_profile = kSensorTimeOfFlight;
  FloorClassifier kinect(params), time_of_flight(tof);
  put("stairperc_depth", kinect.classify(depth.view(), k, baseFromCamera(calibration.plane)));
  put("stairperc_depth_tof", time_of_flight.classify(depth.view(), k, baseFromCamera(calibration.plane)));
}

// The D415 sidewalk (MANIFEST.md: 0 and 65535 = no return), Kinect and D4xx profiles.
void gmrpd(const ClassifierParams& params, const std::function<void(const std::string&, const ClassifiedGrid&)>& put)
{
  std::string error;
  DepthImage16 depth;
  ASSERT_TRUE(readDepthImage(kReal + "gmrpd_sample2_depth_u16.png", depth, &error)) << error;
  for (auto& d : depth.data)
    d = d == 65535 ? 0 : d;
  const CameraIntrinsics k = pinhole(920.0, 640.0, 360.0, depth.width, depth.height);
  const Eigen::Isometry3d pose = baseFromCamera(Plane::fromCoefficients(0.0030, -0.9947, -0.1024, 0.517));
  ClassifierParams d4xx = params;
  d4xx.noise.sensor_profile = kSensorRealSenseD4xx;
  FloorClassifier kinect(params), stereo(d4xx);
  put("gmrpd_depth", kinect.classify(depth.view(), k, pose));
  put("gmrpd_depth_d4xx", stereo.classify(depth.view(), k, pose));
}

void classifyRealFrame(const RealCase& real, test::GoldenTable& table)
{
  for (double resolution : kResolutions)
  {
    ClassifierParams params;
    params.grid.resolution_m = resolution;
    const std::string tag = test::goldenResolutionTag(resolution);
    real.classify(params, [&](const std::string& name, const ClassifiedGrid& g)
                  { table["real/" + name + "/" + tag] = test::goldenFingerprint(g); });
  }
}

const std::vector<RealCase> kRealCases = { { "milk carton", milkCarton },
                                           { "grabber cloud", grabberCloud },
                                           { "grabber depth", grabberDepth },
                                           { "stairperc", stairperc },
                                           { "gmrpd", gmrpd } };

/// The library scenes' keys, which classification_scenes_test checks.
std::set<std::string> libraryKeys()
{
  std::set<std::string> keys;
  for (const Scene& scene : test::loadSceneLibrary(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes"))
    for (int f = 0; f < test::kGoldenFramesPerScene; ++f)
      for (double resolution : kResolutions)
        keys.insert(test::goldenSceneKey(scene.name, f, resolution));
  return keys;
}

/// The keys some test classifies: the rest of the table is stale.
std::set<std::string> owned_keys;
bool notOwned(const std::string& key)
{
  return owned_keys.count(key) == 0;
}

TEST(GoldenClasses, EverySensorSceneAndRealFrameMatchesTheStoredTable)
{
  test::GoldenTable now;
  std::vector<Scene> scenes = test::loadSceneLibrary(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/sensors");
  ASSERT_GE(scenes.size(), 4u);
  for (const Scene& scene : test::sweepCases("golden sensor scenes", scenes))
    classifySensorScene(scene, now);
  for (const RealCase& real : test::sweepCases("golden real frames", kRealCases))
    classifyRealFrame(real, now);
  if (!test::oneCasePerSweep())
  {
    ASSERT_EQ(now.size(), 2 * (test::kGoldenFramesPerScene * scenes.size() + 7));  // 2 resolutions
  }
  // The table holds these frames and the library scenes' and nothing else; regenerating drops any other line.
  owned_keys = libraryKeys();
  for (const auto& entry : now)
    owned_keys.insert(entry.first);
  if (!test::oneCasePerSweep() && !test::regeneratingGolden())
  {
    for (const auto& entry : test::readGoldenTable())
      EXPECT_TRUE(owned_keys.count(entry.first)) << entry.first << ": in the table, but no test classifies it";
  }
  test::checkGolden(now, test::oneCasePerSweep() ? nullptr : notOwned);
}

}  // namespace
}  // namespace floor_features
