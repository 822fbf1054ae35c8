// floor_tool classify / benchmark: a frame to the classified grid (DESIGN.md, The file tool).
//   classify INPUT --calibration CALIB.json --map OUT.yaml  -> map_server map (class-id PNG + YAML), a colour
//                                                           PNG for people, a JSON summary on stdout
//   benchmark INPUT --calibration CALIB.json [--repeat N]   -> median and p95 time per frame and per stage
#include "commands.h"
#include "tool_input.h"
#include "tool_params.h"

#include "floor_features/core/calibration_io.h"
#include "floor_features/core/class_map.h"
#include "floor_features/core/classification.h"
#include "floor_features/core/costmap.h"
#include "floor_features/core/io.h"
#include "floor_features/core/pose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
namespace
{
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

std::vector<OptionSpec> commonOptions()
{
  std::vector<OptionSpec> specs = {
    { "--calibration", true, "CALIB", "calibration JSON (floor_tool calibrate) or YAML (the nodelet's file)" },
    { "--plane", true, "A,B,C,D", "the floor plane instead of a calibration file (n.p + d = 0, optical frame)" },
    { "--resolution", true, "M", "cell edge [m] (default 0.02)" },
  };
  for (const OptionSpec& spec : inputOptionSpecs())
    specs.push_back(spec);
  for (const OptionSpec& spec : paramOptionSpecs())
    specs.push_back(spec);
  return specs;
}

bool parsePlane(const std::string& text, Plane& plane, std::string* error)
{
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0')
    {
      *error = "--plane wants four numbers a,b,c,d, not '" + text + "'";
      return false;
    }
    v.push_back(x);
  }
  if (v.size() != 4)
  {
    *error = "--plane wants four numbers a,b,c,d, not '" + text + "'";
    return false;
  }
  plane = Plane::fromCoefficients(v[0], v[1], v[2], v[3], error);
  return error->empty();
}

/// Everything both commands need: the frame, the floor plane, the classifier.
struct Job
{
  ToolInput input;
  Plane plane;
  ClassifierParams params;
};

bool prepare(const char* command, const std::vector<std::string>& args, std::vector<OptionSpec> specs,
             ParsedArgs& parsed, Job& job, int& exit_code)
{
  std::string error;
  if (!parseArgs(args, specs, parsed, &error))
  {
    std::fprintf(stderr, "floor_tool %s: %s\n%s", command, error.c_str(), optionsHelp(specs).c_str());
    exit_code = kExitUsage;
    return false;
  }
  if (parsed.has("--help"))
  {
    std::printf(
        "usage: floor_tool %s INPUT --calibration CALIB [options]\n\n--params and --set take "
        "floor_classifier's parameters by their ROS names and units (cfg/Classifier.cfg), e.g.\n"
        "--set obstacle_gradient=0.03.\n\noptions:\n%s",
        command, optionsHelp(specs).c_str());
    exit_code = 0;
    return false;
  }
  exit_code = kExitUsage;
  if (parsed.positional.size() != 1)
  {
    std::fprintf(stderr, "floor_tool %s: exactly one INPUT expected\n", command);
    return false;
  }
  if (parsed.has("--calibration") == parsed.has("--plane"))
  {
    std::fprintf(stderr, "floor_tool %s: give --calibration CALIB or --plane A,B,C,D (one of them)\n", command);
    return false;
  }
  if (parsed.has("--plane"))
  {
    if (!parsePlane(parsed.value("--plane"), job.plane, &error))
    {
      std::fprintf(stderr, "floor_tool %s: %s\n", command, error.c_str());
      return false;
    }
  }
  else
  {
    CalibrationResult calibration;
    if (!loadCalibrationFile(parsed.value("--calibration"), calibration, &error))
    {
      std::fprintf(stderr, "floor_tool %s: %s\n", command, error.c_str());
      exit_code = kExitFailed;
      return false;
    }
    job.plane = calibration.plane;
    // The file's noise model (measured by the calibration, or the Kinect v1 default of a file without one):
    // what sensor_profile measured predicts the cells' noise from.
    job.params.measured_noise = calibration.noise;
  }
  // --params, then --set, then --resolution (the same as --set resolution=M).
  if (!applyToolParams(command, parsed, job.params, &error) ||
      !parsed.number("--resolution", job.params.grid.resolution_m, &error))
  {
    std::fprintf(stderr, "floor_tool %s: %s\n", command, error.c_str());
    return false;
  }
  const std::string why = job.params.validate();
  if (!why.empty())
  {
    std::fprintf(stderr, "floor_tool %s: invalid parameters: %s\n", command, why.c_str());
    return false;
  }
  reportChangedParams(command, changedParams(job.params));
  if (job.params.sensor_profile == kSensorMeasured)
  {
    const DepthNoiseModel& noise = job.params.measured_noise;
    if (noise.measured)
      std::fprintf(stderr, "floor_tool %s: noise model measured by the calibration: sigma_z = %.2f mm + %.3g z^2\n",
                   command, noise.a_m * 1000.0, noise.b_per_m);
    else
      std::fprintf(stderr,
                   "floor_tool %s: sensor_profile measured, but %s holds no measured noise model: the custom "
                   "depth_noise_* parameters are used\n",
                   command, parsed.has("--calibration") ? "the calibration" : "--plane");
  }
  if (!loadToolInput(parsed.positional[0], parsed, job.input, &error))
  {
    std::fprintf(stderr, "floor_tool %s: %s\n", command, error.c_str());
    exit_code = kExitFailed;
    return false;
  }
  exit_code = 0;
  return true;
}

const ClassifiedGrid& classifyOnce(FloorClassifier& classifier, const Job& job,
                                   const Eigen::Isometry3d& base_from_camera)
{
  if (job.input.from_depth_image)
    return classifier.classify(job.input.depth.view(), job.input.intrinsics, base_from_camera);
  return classifier.classify(job.input.cloud, base_from_camera);
}

int runClassify(const std::vector<std::string>& args)
{
  std::vector<OptionSpec> specs = commonOptions();
  specs.push_back(
      { "--map", true, "OUT.yaml", "write the map_server map OUT.yaml + OUT.png (class ids) + OUT_colour.png" });
  ParsedArgs parsed;
  Job job;
  int exit_code = 0;
  if (!prepare("classify", args, specs, parsed, job, exit_code))
    return exit_code;
  if (!parsed.has("--map"))
  {
    std::fprintf(stderr, "floor_tool classify: --map OUT.yaml is required\n");
    return kExitUsage;
  }
  FloorClassifier classifier(job.params);
  const ClassifiedGrid& grid = classifyOnce(classifier, job, baseFromCamera(job.plane));

  const std::string yaml_path = parsed.value("--map");
  std::string error;
  // map_server layout, "mode: raw" so the pixels stay class ids (class_map.h).
  if (!writeClassMap(yaml_path, grid.classes, grid.geometry, "base_footprint", &error))
  {
    std::fprintf(stderr, "floor_tool classify: %s\n", error.c_str());
    return kExitFailed;
  }
  const StageTimes& t = grid.times;
  std::printf(
      "{\n  \"input\": \"%s\",\n  \"map\": \"%s\",\n  \"grid\": {\"rows\": %d, \"cols\": %d, \"resolution_m\": %g},\n",
      job.input.path.c_str(), yaml_path.c_str(), grid.geometry.rows(), grid.geometry.cols(),
      grid.geometry.resolution_m);
  std::printf("  \"cells\": {");
  for (int k = 0; k < kNumFloorClasses; ++k)
    std::printf("%s\"%s\": %d", k ? ", " : "", floorClassName(static_cast<FloorClass>(k)), grid.class_counts[k]);
  std::printf("},\n  \"params\": %s", changedParamsJson(changedParams(job.params)).c_str());
  std::printf(
      ",\n  \"times_ms\": {\"height_map\": %.3f, \"fill\": %.3f, \"gradient\": %.3f, \"smooth\": %.3f, "
      "\"classify\": %.3f, \"hazards\": %.3f, \"total\": %.3f}\n}\n",
      t.height_map_ms, t.fill_ms, t.gradient_ms, t.smooth_ms, t.classify_ms, t.hazards_ms, t.total_ms);
  return 0;
}

double percentile(std::vector<double> values, double q)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t index = std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(q * values.size())) - 1);
  return values[q <= 0.0 ? 0 : index];
}

int runBenchmark(const std::vector<std::string>& args)
{
  std::vector<OptionSpec> specs = commonOptions();
  specs.push_back({ "--repeat", true, "N", "frames to time after 3 warm-up frames (default 100)" });
  ParsedArgs parsed;
  Job job;
  int exit_code = 0;
  if (!prepare("benchmark", args, specs, parsed, job, exit_code))
    return exit_code;
  int repeat = 100;
  std::string error;
  if (!parsed.integer("--repeat", repeat, &error) || repeat < 1)
  {
    std::fprintf(stderr, "floor_tool benchmark: %s\n", error.empty() ? "--repeat must be at least 1" : error.c_str());
    return kExitUsage;
  }
  FloorClassifier classifier(job.params);
  const Eigen::Isometry3d base_from_camera = baseFromCamera(job.plane);
  for (int i = 0; i < 3; ++i)
    classifyOnce(classifier, job, base_from_camera);
  // The thesis's steps, then hazards_ms broken down into the stages beyond the thesis (doc/architecture.md).
  const char* names[] = { "1 height map", "2 hole fill",  "3 gradient",  "4 smooth",    "5 classify",
                          "6 hazards",    " steep ramps", " bump tests", " drop edges", " shadows",
                          " regions",     " margins",     " confidence", " outputs",    "frame" };
  constexpr int kStages = sizeof names / sizeof names[0];
  std::vector<double> stages[kStages];
  for (int i = 0; i < repeat; ++i)
  {
    const StageTimes& t = classifyOnce(classifier, job, base_from_camera).times;
    const double values[kStages] = { t.height_map_ms, t.fill_ms,        t.gradient_ms,   t.smooth_ms,     t.classify_ms,
                                     t.hazards_ms,    t.steep_ramps_ms, t.bump_tests_ms, t.drop_edges_ms, t.shadows_ms,
                                     t.regions_ms,    t.margins_ms,     t.confidence_ms, t.outputs_ms,    t.total_ms };
    for (int s = 0; s < kStages; ++s)
      stages[s].push_back(values[s]);
  }
  std::printf("%s: %s, %d x %d cells of %g m, %d frames (after 3 warm-up)\n", job.input.path.c_str(),
              job.input.from_depth_image ? "depth image" : "cloud", classifier.params().grid.rows(),
              classifier.params().grid.cols(), classifier.params().grid.resolution_m, repeat);
  std::printf("%-14s %10s %10s\n", "stage", "median ms", "p95 ms");
  for (int s = 0; s < kStages; ++s)
    std::printf("%-14s %10.3f %10.3f\n", names[s], percentile(stages[s], 0.5), percentile(stages[s], 0.95));
  return 0;
}

const bool registered_classify = registerCommand(
    { "classify",
      "INPUT --calibration CALIB.json --map OUT.yaml [--plane A,B,C,D] [--resolution M] [--intrinsics ...] [--params "
      "F] [--set N=V]",
      "classify a frame's grid (floor, ramp, bump, obstacle, unknown): map_server map, colour PNG, JSON summary",
      runClassify });
const bool registered_benchmark = registerCommand(
    { "benchmark",
      "INPUT --calibration CALIB.json [--repeat N] [--resolution M] [--intrinsics ...] [--params F] [--set N=V]",
      "time the classifier on a frame: median and p95 per frame and per stage", runBenchmark });

}  // namespace
}  // namespace tool
}  // namespace floor_features
