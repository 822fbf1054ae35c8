// The classifier's answer, cell for cell, against a stored table (test/data/golden/classification.txt): every
// scene of the library (src/sim/scenes and src/sim/scenes/sensors, 2 frames each, seeds 0 and 1) and the real frames
// of test/data/real, at 2 cm and 1 cm cells. Per frame the table holds a hash of the class matrix, one of the
// hazard and unknown_reason layers (as integers) and the class counts, so one changed cell fails the test.
// A change that means to change classes regenerates the table (and says so in its commit):
//   FLOOR_FEATURES_REGENERATE_GOLDEN=1 build/catkin/devel/lib/floor_features/classification_golden_test
// writes the table into the source tree instead of comparing with it.
#include "floor_features/calibration/calibration.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/sim/simulator.h"
#include "support/classifier_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
const std::string kTable = FLOOR_FEATURES_TEST_DATA_DIR "/golden/classification.txt";
const std::string kReal = FLOOR_FEATURES_TEST_DATA_DIR "/real/";
constexpr int kFramesPerScene = 2;
constexpr double kResolutions[] = { 0.02, 0.01 };

/// FNV-1a over bytes.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = 1469598103934665603ull)
{
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

/// One frame's line: the class hash, the hash of the hazard and unknown_reason layers, the class counts.
std::string fingerprint(const ClassifiedGrid& g)
{
  const std::uint64_t classes = fnv1a(g.classes.data(), static_cast<std::size_t>(g.classes.size()));
  std::uint64_t codes = 1469598103934665603ull;
  for (const char* name : { "hazard", "unknown_reason" })
  {
    const Eigen::MatrixXf& layer = g.layer(name);
    for (int i = 0; i < layer.size(); ++i)
    {
      const float v = layer.data()[i];
      const auto code = static_cast<std::int32_t>(std::isfinite(v) ? v : -1.0f);
      codes = fnv1a(&code, sizeof code, codes);
    }
  }
  char text[160];
  std::snprintf(text, sizeof text, "%dx%d %016llx %016llx", g.geometry.rows(), g.geometry.cols(),
                static_cast<unsigned long long>(classes), static_cast<unsigned long long>(codes));
  std::string line = text;
  for (int count : g.class_counts)
    line += " " + std::to_string(count);
  return line;
}

/// The profile a scene's sensor calls for (the scenes of sensors/ are not Kinects).
int profileOf(const Scene& scene)
{
  switch (scene.sensor.type)
  {
    case SensorModel::Type::kActiveStereo:
      return kSensorRealSenseD4xx;
    case SensorModel::Type::kTimeOfFlight:
      return kSensorTimeOfFlight;
    default:
      return kSensorKinectV1;
  }
}

using Table = std::map<std::string, std::string>;  // frame key -> fingerprint

void classifyScenes(double resolution, Table& table)
{
  char tag[16];
  std::snprintf(tag, sizeof tag, "%.0fcm", resolution * 100.0);
  std::vector<Scene> scenes = test::loadSceneLibrary(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes");
  for (Scene& scene : test::loadSceneLibrary(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/sensors"))
    scenes.push_back(scene);
  for (const Scene& scene : scenes)
  {
    ClassifierParams params;
    params.grid.resolution_m = resolution;
    params.noise.sensor_profile = profileOf(scene);
    FloorClassifier classifier(params);
    SimulatedFrame frame;
    for (int f = 0; f < kFramesPerScene; ++f)
    {
      renderFrame(scene, frame, static_cast<std::uint64_t>(f));
      const ClassifiedGrid& g = classifier.classify(frame.depth.view(), frame.intrinsics, frame.base_from_camera);
      table[std::string("scene/") + scene.name + "/" + std::to_string(f) + "/" + tag] = fingerprint(g);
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

void classifyRealFrames(double resolution, Table& table)
{
  char tag[16];
  std::snprintf(tag, sizeof tag, "%.0fcm", resolution * 100.0);
  ClassifierParams params;
  params.grid.resolution_m = resolution;
  std::string error;
  auto put = [&](const std::string& name, const ClassifiedGrid& g)
  { table["real/" + name + "/" + tag] = fingerprint(g); };

  // The reference planes of MANIFEST.md (as classification_real_test).
  OrganizedCloud cloud;
  ASSERT_TRUE(readPcdCloud(kReal + "pcl_milk_cartoon_all_small_clorox.pcd", cloud, &error)) << error;
  {
    FloorClassifier classifier(params);
    put("milk_cloud",
        classifier.classify(cloud, baseFromCamera(Plane::fromCoefficients(0.0044, -0.8207, -0.5714, 0.465))));
  }
  const Eigen::Isometry3d grabber = baseFromCamera(Plane::fromCoefficients(0.0719, -0.6921, -0.7183, 0.715));
  ASSERT_TRUE(readPcdCloud(kReal + "pcl_grabber_frame_20121214T142255.814212.pcd", cloud, &error)) << error;
  {
    FloorClassifier classifier(params);
    put("grabber_cloud", classifier.classify(cloud, grabber));
  }
  DepthImage16 depth;
  ASSERT_TRUE(readDepthImage(kReal + "pcl_grabber_frame_20121214T142255.814212_depth.tiff", depth, &error)) << error;
  {
    FloorClassifier classifier(params);
    put("grabber_depth",
        classifier.classify(depth.view(), pinhole(525.0, 320.0, 240.0, depth.width, depth.height), grabber));
  }
  // Kinect v2 stairs with the package's own calibration.
  ASSERT_TRUE(readDepthImage(kReal + "stairperc_0001_depth.png", depth, &error)) << error;
  {
    const CameraIntrinsics k = pinhole(365.0, 256.0, 212.0, depth.width, depth.height);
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
  ASSERT_TRUE(readDepthImage(kReal + "gmrpd_sample2_depth_u16.png", depth, &error)) << error;
  for (auto& d : depth.data)
    d = d == 65535 ? 0 : d;
  {
    const CameraIntrinsics k = pinhole(920.0, 640.0, 360.0, depth.width, depth.height);
    const Eigen::Isometry3d pose = baseFromCamera(Plane::fromCoefficients(0.0030, -0.9947, -0.1024, 0.517));
    ClassifierParams d4xx = params;
    d4xx.noise.sensor_profile = kSensorRealSenseD4xx;
    FloorClassifier kinect(params), stereo(d4xx);
    put("gmrpd_depth", kinect.classify(depth.view(), k, pose));
    put("gmrpd_depth_d4xx", stereo.classify(depth.view(), k, pose));
  }
}

Table readTable(const std::string& path)
{
  Table table;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    const std::size_t space = line.find(' ');
    if (space != std::string::npos)
      table[line.substr(0, space)] = line.substr(space + 1);
  }
  return table;
}

TEST(GoldenClasses, EveryFrameMatchesTheStoredTable)
{
  Table now;
  for (double resolution : kResolutions)
  {
    classifyScenes(resolution, now);
    classifyRealFrames(resolution, now);
  }
  ASSERT_GT(now.size(), 80u);
  const char* regenerate = std::getenv("FLOOR_FEATURES_REGENERATE_GOLDEN");
  if (regenerate && std::string(regenerate) == "1")
  {
    std::filesystem::create_directories(std::filesystem::path(kTable).parent_path());
    std::ofstream out(kTable);
    out << "# classification_golden_test: frame, rows x cols, class hash, hazard + unknown_reason hash,\n"
        << "# class counts (unknown floor ramp bump obstacle). Regenerate: FLOOR_FEATURES_REGENERATE_GOLDEN=1.\n";
    for (const auto& entry : now)
      out << entry.first << " " << entry.second << "\n";
    std::printf("wrote %zu frames to %s\n", now.size(), kTable.c_str());
    return;
  }
  const Table stored = readTable(kTable);
  ASSERT_FALSE(stored.empty()) << "no table at " << kTable << " (FLOOR_FEATURES_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(stored.size(), now.size()) << "frames in the table and frames classified differ";
  int differing = 0;
  for (const auto& entry : now)
  {
    const auto it = stored.find(entry.first);
    if (it == stored.end())
    {
      ADD_FAILURE() << entry.first << ": not in the table";
      continue;
    }
    if (it->second != entry.second)
    {
      ++differing;
      ADD_FAILURE() << entry.first << ":\n  stored " << it->second << "\n  now    " << entry.second;
    }
  }
  std::printf("[ figures  ] %zu frames compared, %d differ\n", now.size(), differing);
}

}  // namespace
}  // namespace floor_features
