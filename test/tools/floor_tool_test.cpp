// floor_tool on files, end to end: the built binary is run on a real Kinect v1 depth frame, as a user would, and
// its outputs are read back: calibrate's JSON and its refusal, classify's map_server YAML, class-id and colour PNGs
// and JSON summary, benchmark's timing table.
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/plane.h"
#include "floor_features/common/robot_tilt.h"
#include "floor_features/common/types.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/io/class_map.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/mapper/floor_map.h"
#include "floor_features/sim/simulator.h"
#include "support/tool_path.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
namespace fs = std::filesystem;

const std::string kTool = test::toolPath("FLOOR_TOOL_PATH", FLOOR_TOOL_PATH);
#ifdef FLOOR_TOOL_READS_BAGS
constexpr bool kBuiltToolReadsBags = true;
#else
constexpr bool kBuiltToolReadsBags = false;
#endif
const bool kToolReadsBags = test::toolFeature("FLOOR_TOOL_READS_BAGS", kBuiltToolReadsBags);
const std::string kFrame = FLOOR_FEATURES_TEST_DATA_DIR "/real/pcl_grabber_frame_20121214T142255.814212_depth.tiff";
const std::string kIntrinsics = "--intrinsics 525,525,320,240";
// floor_tool's exit codes (README, Files): a refusal or an input it cannot use, and a wrong command line (calibrate:
// any input error). Error paths expect the exact code: a crash or a sanitizer's abort is none of them.
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

struct ToolRun
{
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

std::string readText(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Scratch directory of this test process, removed at the end.
class FloorToolTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("floor_tool_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `floor_tool ARGS` with stdout and stderr captured in files (the shell quotes nothing: the paths
  /// here have no spaces).
  ToolRun run(const std::string& args) const
  {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = kTool + " " + args + " > " + out.string() + " 2> " + err.string();
    const int status = std::system(command.c_str());
    ToolRun result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = readText(out);
    result.err = readText(err);
    // The tool's stderr goes to a file, not to this test's log: a sanitizer's report there fails here or nowhere
    // (UBSan may carry on, ASan's own exit code is 1).
    for (const char* report : { "ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:" })
      EXPECT_EQ(result.err.find(report), std::string::npos) << "floor_tool " << args << ":\n" << result.err;
    return result;
  }

  fs::path dir_;
};

/// The number after "key": in a JSON text, NaN when there is none.
double jsonNumber(const std::string& json, const std::string& key)
{
  const std::size_t at = json.find("\"" + key + "\"");
  if (at == std::string::npos)
    return std::nan("");
  const std::size_t colon = json.find(':', at);
  return colon == std::string::npos ? std::nan("") : std::strtod(json.c_str() + colon + 1, nullptr);
}

/// The numbers of the array after "key": [a, b, ...].
std::vector<double> jsonArray(const std::string& json, const std::string& key)
{
  std::vector<double> values;
  const std::size_t at = json.find("\"" + key + "\"");
  if (at == std::string::npos)
    return values;
  std::size_t pos = json.find('[', at);
  const std::size_t end = json.find(']', pos);
  if (pos == std::string::npos || end == std::string::npos)
    return values;
  const char* p = json.c_str() + pos + 1;
  while (p < json.c_str() + end)
  {
    char* next = nullptr;
    const double v = std::strtod(p, &next);
    if (next == p)
    {
      ++p;
      continue;
    }
    values.push_back(v);
    p = next;
  }
  return values;
}

/// A depth PNG of the real frame's size, every pixel `depth_mm` (0 = no return).
std::string writeConstantDepth(const fs::path& path, std::uint16_t depth_mm)
{
  DepthImage16 depth;
  depth.width = 640;
  depth.height = 480;
  depth.depth_scale_m = 0.001;
  depth.data.assign(static_cast<std::size_t>(depth.width) * depth.height, depth_mm);
  std::string error;
  EXPECT_TRUE(writeDepthPng16(path.string(), depth, &error)) << error;
  return path.string();
}

TEST_F(FloorToolTest, CalibrateFindsTheReferencePlane)
{
  const fs::path json_path = dir_ / "calib.json";
  const ToolRun r = run("calibrate " + kFrame + " " + kIntrinsics + " --json " + json_path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string json = readText(json_path);
  for (const char* key : { "plane", "pitch_deg", "roll_deg", "height_m", "rms_mm", "inlier_fraction" })
    EXPECT_NE(json.find(std::string("\"") + key + "\""), std::string::npos) << key << " missing in\n" << json;
  // test/data/real/MANIFEST.md: n = (0.0719, -0.6921, -0.7183), h = 0.715 m, pitch 46.1 deg, roll 5.9 deg
  // (a hand fit: a reference, so the tolerances are what two careful fits of one frame may differ by).
  const std::vector<double> plane = jsonArray(json, "plane");
  ASSERT_EQ(plane.size(), 4u) << json;
  const double norm = std::sqrt(plane[0] * plane[0] + plane[1] * plane[1] + plane[2] * plane[2]);
  EXPECT_NEAR(norm, 1.0, 1e-3);
  const double cos_angle = (0.0719 * plane[0] - 0.6921 * plane[1] - 0.7183 * plane[2]) / norm;
  EXPECT_GT(cos_angle, std::cos(1.0 * M_PI / 180.0)) << "normal more than 1 deg off the reference";
  EXPECT_NEAR(plane[3], 0.715, 0.01);
  EXPECT_NEAR(jsonNumber(json, "height_m"), 0.715, 0.01);
  EXPECT_NEAR(jsonNumber(json, "pitch_deg"), 46.1, 1.0);
  EXPECT_NEAR(std::fabs(jsonNumber(json, "roll_deg")), 5.9, 1.0);
  const double rms_mm = jsonNumber(json, "rms_mm");
  EXPECT_GT(rms_mm, 0.0);
  EXPECT_LT(rms_mm, 10.0);  // Kinect v1 at ~1 m: a few mm
  const double inliers = jsonNumber(json, "inlier_fraction");
  EXPECT_GT(inliers, 0.2);
  EXPECT_LE(inliers, 1.0);

  // Without --json the same JSON goes to stdout.
  const ToolRun to_stdout = run("calibrate " + kFrame + " " + kIntrinsics);
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_NEAR(jsonNumber(to_stdout.out, "height_m"), jsonNumber(json, "height_m"), 1e-6);
}

TEST_F(FloorToolTest, CalibrateRefusesWithAReason)
{
  // No returns at all, and a wall filling the view (every pixel 1.5 m away: a plane facing the camera).
  for (const std::uint16_t depth_mm : { std::uint16_t(0), std::uint16_t(1500) })
  {
    const std::string input = writeConstantDepth(dir_ / ("depth_" + std::to_string(depth_mm) + ".png"), depth_mm);
    const ToolRun r = run("calibrate " + input + " " + kIntrinsics);
    EXPECT_EQ(r.exit_code, kExitFailed) << depth_mm << " mm\n" << r.out << r.err;
    EXPECT_NE(r.err.find("calibrate"), std::string::npos) << r.err;
    // The reason is said, not just the failure: something beyond the program's name.
    EXPECT_GT(r.err.size(), std::string("floor_tool calibrate: refused: \n").size()) << r.err;
  }
  // Usage errors are refused too.
  EXPECT_EQ(run("calibrate").exit_code, kExitUsage);
  EXPECT_EQ(run("calibrate " + kFrame + " --intrinsics 525,525").exit_code, kExitUsage);
}

// A .bag INPUT: read in the catkin build (floor_tool_bag_test runs it on bags), a clear error in the core-only one.
TEST_F(FloorToolTest, BagInputNeedsTheCatkinBuild)
{
  const std::string bag = (dir_ / "missing.bag").string();
  const ToolRun calibrate = run("calibrate " + bag);
  const ToolRun classify = run("classify " + bag + " --plane 0,-0.7071,-0.7071,1 --map " + (dir_ / "m.yaml").string());
  const std::string why = kToolReadsBags
                              ? "cannot read bag '" + bag + "'"
                              : "INPUT '" + bag +
                                    "' is a ROS bag, but this floor_tool was built without ROS "
                                    "(FLOOR_FEATURES_CORE_ONLY): bags need the catkin build of the package\n";
  EXPECT_EQ(calibrate.exit_code, kExitUsage);
  EXPECT_EQ(calibrate.err.rfind("floor_tool calibrate: " + why, 0), 0u) << calibrate.err;
  EXPECT_EQ(classify.exit_code, kExitFailed);
  EXPECT_EQ(classify.err.rfind("floor_tool classify: " + why, 0), 0u) << classify.err;
}

TEST_F(FloorToolTest, ClassifyWritesTheMapAndASummary)
{
  const fs::path calib = dir_ / "calib.json";
  ASSERT_EQ(run("calibrate " + kFrame + " " + kIntrinsics + " --json " + calib.string()).exit_code, 0);
  const fs::path map = dir_ / "map.yaml";
  const ToolRun r =
      run("classify " + kFrame + " " + kIntrinsics + " --calibration " + calib.string() + " --map " + map.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // map_server YAML.
  const std::string yaml = readText(map);
  for (const char* key : { "image:", "resolution:", "origin:", "frame" })
    EXPECT_NE(yaml.find(key), std::string::npos) << key << " missing in\n" << yaml;
  const std::size_t res_at = yaml.find("resolution:");
  ASSERT_NE(res_at, std::string::npos);
  EXPECT_NEAR(std::strtod(yaml.c_str() + res_at + 11, nullptr), 0.02, 1e-9);
  std::string image = yaml.substr(yaml.find("image:") + 6);
  image = image.substr(0, image.find('\n'));
  image.erase(0, image.find_first_not_of(" \"'"));
  image.erase(image.find_last_not_of(" \"'\r") + 1);
  const fs::path png = fs::path(image).is_absolute() ? fs::path(image) : map.parent_path() / image;

  // Class ids 0..4, one byte per cell.
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> ids;
  std::string error;
  ASSERT_TRUE(readPng8(png.string(), width, height, channels, ids, &error)) << png << ": " << error;
  EXPECT_EQ(channels, 1);
  EXPECT_GT(width, 10);
  EXPECT_GT(height, 10);
  ASSERT_EQ(ids.size(), static_cast<std::size_t>(width) * height * channels);
  std::array<int, kNumFloorClasses> seen {};
  for (std::uint8_t id : ids)
  {
    ASSERT_LT(id, kNumFloorClasses);
    ++seen[id];
  }
  EXPECT_GT(seen[static_cast<int>(FloorClass::kFloor)], 0);
  EXPECT_GT(seen[static_cast<int>(FloorClass::kObstacle)], 0);  // the laptop and the boxes

  // The colour picture beside it.
  bool colour_found = false;
  for (const auto& entry : fs::directory_iterator(dir_))
    if (entry.path().filename().string().find("colour") != std::string::npos)
    {
      int cw = 0, ch = 0, cc = 0;
      std::vector<std::uint8_t> rgb;
      colour_found = readPng8(entry.path().string(), cw, ch, cc, rgb, &error) && cw == width && ch == height && cc == 3;
    }
  EXPECT_TRUE(colour_found) << "no colour PNG of the map's size in " << dir_;

  // JSON summary on stdout: cells per class that add up to the map, and times.
  EXPECT_NE(r.out.find('{'), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"cells\""), std::string::npos) << r.out;
  double total = 0.0;
  for (int k = 0; k < kNumFloorClasses; ++k)
  {
    const double cells = jsonNumber(r.out, floorClassName(static_cast<FloorClass>(k)));
    ASSERT_TRUE(std::isfinite(cells)) << floorClassName(static_cast<FloorClass>(k)) << " missing in\n" << r.out;
    EXPECT_EQ(static_cast<int>(cells), seen[k]) << floorClassName(static_cast<FloorClass>(k));
    total += cells;
  }
  EXPECT_EQ(static_cast<int>(total), width * height);
  EXPECT_NE(r.out.find("ms"), std::string::npos) << r.out;

  // Refusals: no --map, no calibration.
  EXPECT_EQ(run("classify " + kFrame + " " + kIntrinsics + " --calibration " + calib.string()).exit_code, kExitUsage);
  EXPECT_EQ(run("classify " + kFrame + " " + kIntrinsics + " --map " + map.string()).exit_code, kExitUsage);
}

TEST_F(FloorToolTest, BenchmarkPrintsMedianAndP95)
{
  const fs::path calib = dir_ / "calib.json";
  ASSERT_EQ(run("calibrate " + kFrame + " " + kIntrinsics + " --json " + calib.string()).exit_code, 0);
  const ToolRun r = run("benchmark " + kFrame + " " + kIntrinsics + " --calibration " + calib.string() + " --repeat 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("median"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("p95"), std::string::npos) << r.out;
  // A row per stage and one for the frame: "NAME (may have spaces) MEDIAN P95", median <= p95.
  int rows = 0;
  bool frame_row = false;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
  {
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;)
      tokens.push_back(w);
    if (tokens.size() < 3)
      continue;
    char* end_median = nullptr;
    char* end_p95 = nullptr;
    const std::string& m = tokens[tokens.size() - 2];
    const std::string& p = tokens.back();
    const double median = std::strtod(m.c_str(), &end_median);
    const double p95 = std::strtod(p.c_str(), &end_p95);
    if (*end_median != '\0' || *end_p95 != '\0' || end_median == m.c_str() || end_p95 == p.c_str())
      continue;
    ++rows;
    frame_row = frame_row || tokens[0] == "frame";
    EXPECT_GE(median, 0.0) << line;
    EXPECT_LE(median, p95 + 1e-9) << line;
  }
  EXPECT_GE(rows, 6) << r.out;  // the thesis's five steps and the hazards
  EXPECT_TRUE(frame_row) << r.out;
  EXPECT_EQ(
      run("benchmark " + kFrame + " " + kIntrinsics + " --calibration " + calib.string() + " --repeat 0").exit_code,
      kExitUsage);
}

// --params FILE.yaml and --set NAME=VALUE: the nodelets' parameter names change what the tool does.
TEST_F(FloorToolTest, ParamsAndSetChangeTheClassification)
{
  const fs::path calib = dir_ / "calib.json";
  ASSERT_EQ(run("calibrate " + kFrame + " " + kIntrinsics + " --json " + calib.string()).exit_code, 0);
  const std::string classify = "classify " + kFrame + " " + kIntrinsics + " --calibration " + calib.string() +
                               " --map " + (dir_ / "m.yaml").string();
  const ToolRun defaults = run(classify);
  ASSERT_EQ(defaults.exit_code, 0) << defaults.err;
  EXPECT_EQ(nlohmann::json::parse(defaults.out)["params"], nlohmann::json::object()) << defaults.out;
  const double obstacles = jsonNumber(defaults.out, "obstacle");
  ASSERT_GT(obstacles, 50.0) << defaults.out;
  // The noise model used and why: by default auto, the file's measured model (2.9e-3 z^2, patches of 9 px).
  const nlohmann::json noise = nlohmann::json::parse(defaults.out)["noise"];
  EXPECT_EQ(noise["profile"], "measured") << defaults.out;
  EXPECT_EQ(noise["sensor_profile"], "auto") << defaults.out;
  EXPECT_EQ(
      noise["why"].get<std::string>().rfind("auto (the default): the calibration file carries a measured model", 0), 0u)
      << defaults.out;
  EXPECT_GT(noise["model"]["patch_px"].get<double>(), 1.0) << defaults.out;
  EXPECT_NE(
      defaults.err.find("floor_tool classify: noise model measured (auto (the default): the calibration file carries"),
      std::string::npos)
      << defaults.err;
  // sensor_profile kinect_v1: the preset, whatever the file carries; less noise than the file's measured model, so
  // more small steps stand out of it as bumps.
  const ToolRun kinect = run(classify + " --set sensor_profile=kinect_v1");
  ASSERT_EQ(kinect.exit_code, 0) << kinect.err;
  const nlohmann::json kinect_summary = nlohmann::json::parse(kinect.out);
  EXPECT_TRUE(kinect_summary["params"].contains("sensor_profile")) << kinect.out;
  EXPECT_EQ(kinect_summary["noise"]["profile"], "kinect_v1") << kinect.out;
  EXPECT_EQ(kinect_summary["noise"]["why"], "kinect_v1: set by sensor_profile") << kinect.out;
  EXPECT_NE(kinect.err.find("floor_tool classify: noise model kinect_v1 (kinect_v1: set by sensor_profile)"),
            std::string::npos)
      << kinect.err;
  EXPECT_GT(jsonNumber(kinect.out, "bump"), jsonNumber(defaults.out, "bump")) << kinect.out;

  // With the Kinect preset, an obstacle threshold just above the bump threshold: most bump edges become obstacle
  // edges (today 516 -> 650 obstacle cells, 318 -> 119 bump cells). (With the file's noisier measured model the same
  // threshold makes far cells that cannot tell it from noise unknown instead.)
  const ToolRun raised = run(classify + " --set sensor_profile=kinect_v1 --set obstacle_gradient=0.012");
  ASSERT_EQ(raised.exit_code, 0) << raised.err;
  EXPECT_GT(jsonNumber(raised.out, "obstacle"), 1.1 * jsonNumber(kinect.out, "obstacle")) << raised.out;
  EXPECT_LT(jsonNumber(raised.out, "bump"), 0.7 * jsonNumber(kinect.out, "bump")) << raised.out;
  EXPECT_NE(raised.out.find("\"obstacle_gradient\": 0.012"), std::string::npos) << raised.out;
  EXPECT_NE(raised.err.find("obstacle_gradient=0.012 (default 0.035)"), std::string::npos) << raised.err;

  // The same from a file as `rosparam dump` writes the whole camera namespace; --set comes after it.
  const fs::path params = dir_ / "tuned.yaml";
  std::ofstream(params) << "camera:\n  floor_classifier:\n    obstacle_gradient: 0.012\n    input: depth\n"
                           "  floor_calibration:\n    obstacle_gradient_is_not_here: 1\n    max_rms: 0.001\n";
  const ToolRun from_file = run(classify + " --params " + params.string() + " --set sensor_profile=kinect_v1");
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(jsonNumber(from_file.out, "obstacle"), jsonNumber(raised.out, "obstacle"));
  const ToolRun overridden = run(classify + " --params " + params.string() + " --set obstacle_gradient=0.035");
  ASSERT_EQ(overridden.exit_code, 0) << overridden.err;
  EXPECT_EQ(jsonNumber(overridden.out, "obstacle"), obstacles);
  // benchmark takes them too.
  const ToolRun bench = run("benchmark " + kFrame + " " + kIntrinsics + " --calibration " + calib.string() +
                            " --repeat 1 --params " + params.string());
  EXPECT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_NE(bench.err.find("obstacle_gradient=0.012"), std::string::npos) << bench.err;
}

TEST_F(FloorToolTest, ParamsAndSetChangeTheCalibration)
{
  const std::string calibrate = "calibrate " + kFrame + " " + kIntrinsics;
  // This frame's floor has an rms of a few mm: a 1 mm limit refuses it, saying so.
  const ToolRun tiny = run(calibrate + " --set max_rms=0.001");
  EXPECT_EQ(tiny.exit_code, kExitFailed) << tiny.out;
  EXPECT_NE(tiny.err.find("refused"), std::string::npos) << tiny.err;
  EXPECT_NE(tiny.err.find("rms"), std::string::npos) << tiny.err;

  // A flat file (as `rosparam dump` of the node) with that limit, and --set after it restoring the default.
  const fs::path params = dir_ / "calibration.yaml";
  std::ofstream(params) << "max_rms: 0.001\ncalibration_file: /tmp/none.yaml\nauto_calibrate: true\ncamera_x: 0.2\n";
  EXPECT_EQ(run(calibrate + " --params " + params.string()).exit_code, kExitFailed);
  const ToolRun restored = run(calibrate + " --params " + params.string() + " --set max_rms=0.012");
  ASSERT_EQ(restored.exit_code, 0) << restored.err;
  const nlohmann::json restored_json = nlohmann::json::parse(restored.out);
  EXPECT_EQ(restored_json["params"], nlohmann::json::parse("{\"max_rms\": 0.012}")) << restored.out;
  // The JSON with its params is still a calibration file.
  const fs::path calib = dir_ / "calib.json";
  std::ofstream(calib) << restored.out;
  EXPECT_EQ(run("classify " + kFrame + " " + kIntrinsics + " --calibration " + calib.string() + " --map " +
                (dir_ / "m.yaml").string())
                .exit_code,
            0);
}

TEST_F(FloorToolTest, ParamsRefusedWithAMessage)
{
  const std::string classify =
      "classify " + kFrame + " " + kIntrinsics + " --plane 0,-0.69,-0.72,0.715 --map " + (dir_ / "m.yaml").string();
  struct Case
  {
    std::string args, message;
  };
  const fs::path typo = dir_ / "typo.yaml";
  std::ofstream(typo) << "obstacle_gradiant: 0.02\n";
  for (const Case& c : std::vector<Case> {
           { classify + " --set obstacle_gradiant=0.02", "did you mean obstacle_gradient?" },
           { classify + " --set obstacle_gradient=high", "must be a number" },
           { classify + " --set obstacle_gradient=5", "outside its range" },
           { classify + " --set max_rms=0.01", "floor_calibration parameter" },
           { classify + " --set obstacle_gradient", "NAME=VALUE" },
           { classify + " --params " + typo.string(), "did you mean obstacle_gradient?" },
           { classify + " --params " + (dir_ / "missing.yaml").string(), "cannot read" },
           // Each value in range, together invalid: validate()'s message.
           { classify + " --set bump_gradient=0.05", "must be below obstacle_gradient" },
           { "calibrate " + kFrame + " " + kIntrinsics + " --set min_pitch=1.2 --set max_pitch=1.0", "pitch range" },
           { "calibrate " + kFrame + " " + kIntrinsics + " --set obstacle_gradient=0.02",
             "floor_classifier parameter" },
       })
  {
    const ToolRun r = run(c.args);
    EXPECT_EQ(r.exit_code, kExitUsage) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}

// classify --gravity: calibrated with gravity on level floor, the robot then on fig. 62's ramp. The map is
// the core's classification against gravity cell for cell (robotTilt with the calibration's plane normal as the
// reference), still in base_footprint; the JSON gives the tilt; without --gravity the ramp under the robot is floor.
TEST_F(FloorToolTest, ClassifyAgainstGravity)
{
  Scene on_ramp;
  std::string error;
  ASSERT_TRUE(loadSceneFile(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/fig62_on_ramp_looking_up.yaml", on_ramp, &error))
      << error;
  Scene level = on_ramp;  // the same robot on level floor, where it was calibrated
  level.solids.clear();
  level.robot = RobotPose();
  ASSERT_TRUE(level.finalize(&error)) << error;
  auto gravityText = [](const Eigen::Vector3d& up)
  {
    char text[128];
    std::snprintf(text, sizeof(text), "%.17g,%.17g,%.17g", up.x(), up.y(), up.z());
    return std::string(text);
  };
  SimulatedFrame level_frame, frame;
  renderFrame(level, level_frame);
  renderFrame(on_ramp, frame);
  const fs::path level_png = dir_ / "level.png", ramp_png = dir_ / "ramp.png", calib = dir_ / "calib.json";
  ASSERT_TRUE(writeDepthPng16(level_png.string(), level_frame.depth, &error)) << error;
  ASSERT_TRUE(writeDepthPng16(ramp_png.string(), frame.depth, &error)) << error;
  char intrinsics[160];
  std::snprintf(intrinsics, sizeof(intrinsics), "--intrinsics %.17g,%.17g,%.17g,%.17g", frame.intrinsics.fx,
                frame.intrinsics.fy, frame.intrinsics.cx, frame.intrinsics.cy);
  ASSERT_EQ(run("calibrate " + level_png.string() + " " + intrinsics + " --gravity " +
                gravityText(level_frame.imu_up_optical) + " --json " + calib.string())
                .exit_code,
            0);
  const fs::path map = dir_ / "map.yaml";
  const std::string classify = "classify " + ramp_png.string() + " " + intrinsics + " --calibration " + calib.string() +
                               " --map " + map.string();
  const ToolRun r = run(classify + " --gravity " + gravityText(frame.imu_up_optical));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(jsonNumber(r.out, "pitch"), 6.0, 0.01) << r.out;  // facing uphill: nose up
  EXPECT_NEAR(jsonNumber(r.out, "roll"), 0.0, 0.01) << r.out;
  EXPECT_NE(readText(map).find("frame: base_footprint"), std::string::npos) << readText(map);

  CalibrationResult calibration;
  ASSERT_TRUE(loadCalibrationFile(calib.string(), calibration, &error)) << error;
  ASSERT_TRUE(calibration.gravity_used);
  const Eigen::Isometry3d base_from_camera = calibration.baseFromCamera();
  const RobotTilt tilt = robotTilt(base_from_camera, frame.imu_up_optical, calibration.plane.normal);
  ClassifierParams params;
  params.noise.measured_noise = calibration.noise;  // as the tool does with the file's model
  FloorClassifier classifier(params);
  const ClassifiedGrid& expected = classifier.classify(frame.depth.view(), frame.intrinsics, base_from_camera, &tilt);
  EXPECT_TRUE(expected.against_gravity);
  int width = 0, height = 0, channels = 0, ew = 0, eh = 0;
  std::vector<std::uint8_t> ids, expected_ids;
  ASSERT_TRUE(readPng8((dir_ / "map.png").string(), width, height, channels, ids, &error)) << error;
  classMapImage(expected.classes, false, ew, eh, expected_ids);
  ASSERT_EQ(width, ew);
  ASSERT_EQ(height, eh);
  EXPECT_TRUE(ids == expected_ids) << "the tool's map differs from the core's against gravity";
  EXPECT_EQ(jsonNumber(r.out, "ramp"), expected.class_counts[2]);
  // The landing ahead: floor against gravity, ramp without (relative to the robot on its ramp); the ramp under the
  // robot: ramp against gravity, floor without.
  const ToolRun plain = run(classify);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("tilt_deg"), std::string::npos);
  std::printf("[ figures  ] fig62 against gravity %g floor, %g ramp cells; without %g floor, %g ramp\n",
              jsonNumber(r.out, "floor"), jsonNumber(r.out, "ramp"), jsonNumber(plain.out, "floor"),
              jsonNumber(plain.out, "ramp"));
  EXPECT_GT(jsonNumber(r.out, "floor"), jsonNumber(plain.out, "floor") + 5000.0);
  EXPECT_GT(jsonNumber(r.out, "ramp"), 2000.0);
  // A malformed vector is a usage error, benchmark takes it too.
  EXPECT_EQ(run(classify + " --gravity 0,0").exit_code, kExitUsage);
  const ToolRun bench = run("benchmark " + ramp_png.string() + " " + intrinsics + " --calibration " + calib.string() +
                            " --repeat 1 --gravity " + gravityText(frame.imu_up_optical));
  EXPECT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_NE(bench.out.find("tilt pitch 6.00 deg"), std::string::npos) << bench.out;
  EXPECT_NE(bench.out.find("cross slopes"), std::string::npos) << bench.out;
}

// fuse: a drive written as SEQUENCE.csv + depth PNGs gives, cell for cell, the map FloorClassifier + FloorMap
// build from the same frames in order; the map is in odom, at the last pose.
// --gravity: a simulated level floor with its IMU is accepted with gravity_angle_deg ~ 0, the robot on a
// ramp refused; the real stairs frame with its IMU's pitch and roll is refused for its 2.6 deg (see
// calibration_gravity_test) and accepted when the limit is raised.
TEST_F(FloorToolTest, CalibrateWithGravity)
{
  const std::string sim_intrinsics = "--intrinsics 525,525,319.5,239.5";
  for (const char* name : { "level_floor", "fig62_on_ramp_looking_up" })
  {
    Scene scene;
    std::string error;
    ASSERT_TRUE(
        loadSceneFile(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/" + std::string(name) + ".yaml", scene, &error))
        << error;
    SimulatedFrame frame;
    renderFrame(scene, frame);
    const fs::path png = dir_ / (std::string(name) + ".png");
    ASSERT_TRUE(writeDepthPng16(png.string(), frame.depth, &error)) << error;
    char gravity[96];
    std::snprintf(gravity, sizeof(gravity), "--gravity %.9g,%.9g,%.9g", frame.imu_up_optical.x(),
                  frame.imu_up_optical.y(), frame.imu_up_optical.z());
    const ToolRun r = run("calibrate " + png.string() + " " + sim_intrinsics + " " + gravity);
    const double angle_deg = jsonNumber(r.out, "gravity_angle_deg");
    if (std::string(name) == "level_floor")
    {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_LT(angle_deg, 0.2) << r.out;
      EXPECT_EQ(jsonArray(r.out, "floor_fit_plane").size(), 4u) << r.out;
    }
    else
    {
      EXPECT_EQ(r.exit_code, kExitFailed) << r.out;
      EXPECT_NEAR(angle_deg, 6.0, 0.5) << r.out;
      EXPECT_NE(r.err.find("off gravity"), std::string::npos) << r.err;
    }
  }
  const std::string stairs = FLOOR_FEATURES_TEST_DATA_DIR "/real/stairperc_0001_depth.png --intrinsics 365,365,256,212";
  // The IMU's pitch 26.96 deg and roll 0.12 deg as "up" in the optical frame (planeFromPose's normal).
  const Eigen::Vector3d up = planeFromPose(1.0, 26.96 * M_PI / 180.0, 0.12 * M_PI / 180.0).normal;
  char gravity[96];
  std::snprintf(gravity, sizeof(gravity), "--gravity %.9g,%.9g,%.9g", up.x(), up.y(), up.z());
  const ToolRun refused = run("calibrate " + stairs + " " + gravity);
  EXPECT_EQ(refused.exit_code, kExitFailed) << refused.err;
  EXPECT_GT(jsonNumber(refused.out, "gravity_angle_deg"), 2.0) << refused.out;
  EXPECT_NE(refused.err.find("not level"), std::string::npos) << refused.err;
  const ToolRun trusted = run("calibrate " + stairs + " " + gravity + " --set max_gravity_disagreement=0.087");
  EXPECT_EQ(trusted.exit_code, 0) << trusted.err;
  EXPECT_NEAR(jsonNumber(trusted.out, "pitch_deg"), 26.96, 1e-4) << trusted.out;
  const ToolRun without = run("calibrate " + stairs);
  EXPECT_EQ(without.exit_code, 0) << without.err;
  EXPECT_TRUE(std::isnan(jsonNumber(without.out, "gravity_angle_deg"))) << without.out;
  for (const char* bad : { "--gravity 0,0,0", "--gravity 1,2", "--gravity a,b,c" })
    EXPECT_EQ(run("calibrate " + stairs + " " + bad).exit_code, kExitUsage) << bad;
}

TEST_F(FloorToolTest, FuseGivesTheMapTheCoreBuildsFromTheSameFrames)
{
  Scene scene;
  std::string error;
  ASSERT_TRUE(loadSceneFile(FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/fig55_four_objects.yaml", scene, &error))
      << error;
  const Plane plane = scene.floorPlane();
  char plane_text[160];
  std::snprintf(plane_text, sizeof(plane_text), "%.17g,%.17g,%.17g,%.17g", plane.normal.x(), plane.normal.y(),
                plane.normal.z(), plane.d);
  std::ofstream csv(dir_ / "SEQUENCE.csv");
  csv << "file,stamp,x,y,yaw\n";
  FloorClassifier classifier;
  FloorMap map;
  SimulatedFrame frame;
  const int frames = 6;
  for (int i = 0; i < frames; ++i)
  {
    // 0.5 m/s with a slow left turn, at 10 Hz: the world is odom.
    scene.robot.x_m = 0.05 * i;
    scene.robot.y_m = 0.01 * i;
    scene.robot.yaw_rad = 0.02 * i;
    ASSERT_TRUE(scene.finalize(&error)) << error;
    renderFrame(scene, frame, static_cast<std::uint64_t>(i));
    const std::string name = "frame_" + std::to_string(i) + ".png";
    ASSERT_TRUE(writeDepthPng16((dir_ / name).string(), frame.depth, &error)) << error;
    char row[200];
    std::snprintf(row, sizeof(row), "%s,%.17g,%.17g,%.17g,%.17g\n", name.c_str(), 100.0 + 0.1 * i, scene.robot.x_m,
                  scene.robot.y_m, scene.robot.yaw_rad);
    csv << row;
    GridObservation obs = observationOf(classifier.classify(
        frame.depth.view(), frame.intrinsics,
        baseFromCamera(Plane::fromCoefficients(plane.normal.x(), plane.normal.y(), plane.normal.z(), plane.d))));
    obs.camera_xy_m = baseFromCamera(plane).translation().head<2>();
    Pose2D pose;
    pose.x_m = scene.robot.x_m;
    pose.y_m = scene.robot.y_m;
    pose.yaw_rad = scene.robot.yaw_rad;
    map.fuse(obs, pose, 100.0 + 0.1 * i);
  }
  csv.close();
  FusedGrid expected;
  map.snapshot(100.0 + 0.1 * (frames - 1), expected);

  char intrinsics[120];
  std::snprintf(intrinsics, sizeof(intrinsics), "--intrinsics %.17g,%.17g,%.17g,%.17g", frame.intrinsics.fx,
                frame.intrinsics.fy, frame.intrinsics.cx, frame.intrinsics.cy);
  const fs::path out = dir_ / "fused.yaml";
  const ToolRun r = run("fuse " + (dir_ / "SEQUENCE.csv").string() + " " + intrinsics + " --plane " + plane_text +
                        " --map " + out.string() + " --snapshots " + (dir_ / "snapshots").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(jsonNumber(r.out, "frames"), frames);
  EXPECT_EQ(jsonNumber(r.out, "clears"), 0);
  EXPECT_EQ(jsonNumber(r.out, "floor"), expected.class_counts[1]);
  EXPECT_GT(expected.class_counts[1], 10000);
  EXPECT_GT(expected.class_counts[4], 100);
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> ids;
  ASSERT_TRUE(readPng8((dir_ / "fused.png").string(), width, height, channels, ids, &error)) << error;
  int ew = 0, eh = 0;
  std::vector<std::uint8_t> expected_ids;
  classMapImage(expected.classes, false, ew, eh, expected_ids);
  ASSERT_EQ(width, ew);
  ASSERT_EQ(height, eh);
  EXPECT_TRUE(ids == expected_ids) << "the tool's map differs from the core's";
  // map_server YAML in odom, origin at the map's (min x, min y) corner.
  const std::string yaml = readText(out);
  EXPECT_NE(yaml.find("frame: odom"), std::string::npos) << yaml;
  const std::vector<double> origin = jsonArray("\"origin\"" + yaml.substr(yaml.find("origin:") + 6), "origin");
  ASSERT_GE(origin.size(), 2u) << yaml;
  EXPECT_NEAR(origin[0], expected.geometry.center_m.x() - 0.5 * expected.geometry.length_x_m, 1e-6);
  EXPECT_NEAR(origin[1], expected.geometry.center_m.y() - 0.5 * expected.geometry.length_y_m, 1e-6);
  for (int i = 0; i < frames; ++i)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d.yaml", i);
    EXPECT_TRUE(fs::exists(dir_ / "snapshots" / name)) << name;
  }

  // The mapper's parameters by their ROS names, beside the classifier's: min_evidence 20 shows no floor in 6 frames
  // (no footprint either: the cells the chair stands on are floor whatever the evidence).
  const ToolRun strict =
      run("fuse " + (dir_ / "SEQUENCE.csv").string() + " " + intrinsics + " --plane " + plane_text + " --map " +
          out.string() + " --set min_evidence=20 --set footprint_width=0 --set obstacle_gradient=0.035");
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_EQ(jsonNumber(strict.out, "floor"), 0);
  EXPECT_NE(strict.err.find("min_evidence=20"), std::string::npos) << strict.err;
  const ToolRun refused = run("fuse " + (dir_ / "SEQUENCE.csv").string() + " " + intrinsics + " --plane " + plane_text +
                              " --map " + out.string() + " --set memory_time=0");
  EXPECT_EQ(refused.exit_code, kExitUsage);
  EXPECT_NE(refused.err.find("memory_time"), std::string::npos) << refused.err;

  // A bad sequence says where and why.
  std::ofstream(dir_ / "bad.csv") << "file,stamp,x,y\nframe_0.png,0,0,0\n";
  const ToolRun bad = run("fuse " + (dir_ / "bad.csv").string() + " " + intrinsics + " --plane " + plane_text +
                          " --map " + out.string());
  EXPECT_EQ(bad.exit_code, kExitFailed);
  EXPECT_NE(bad.err.find("no column 'yaw'"), std::string::npos) << bad.err;
  std::ofstream(dir_ / "bad2.csv") << "file,stamp,x,y,yaw\nframe_0.png,zero,0,0,0\n";
  const ToolRun bad2 = run("fuse " + (dir_ / "bad2.csv").string() + " " + intrinsics + " --plane " + plane_text +
                           " --map " + out.string());
  EXPECT_NE(bad2.err.find("bad2.csv:2"), std::string::npos) << bad2.err;
  EXPECT_EQ(run("fuse " + (dir_ / "SEQUENCE.csv").string() + " --plane " + plane_text).exit_code, kExitUsage)
      << "no --map";
}

}  // namespace
}  // namespace floor_features
