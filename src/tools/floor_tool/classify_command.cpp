// floor_tool classify / benchmark: a frame to the classified grid (README, Files, without ROS).
//   classify INPUT --calibration CALIB.json --map OUT.yaml  -> map_server map (class-id PNG + YAML), a colour
//                                                           PNG for people, a JSON summary on stdout
//   benchmark INPUT --calibration CALIB.json [--repeat N]   -> median and p95 time per frame and per stage
#include "classify_job.h"
#include "commands.h"
#include "tool_input.h"
#include "tool_params.h"

#include "floor_features/classifier/classifier.h"
#include "floor_features/common/angles.h"
#include "floor_features/common/plane.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/io/class_map.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/mapper/costmap.h"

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

int runClassify(const std::vector<std::string>& args)
{
  std::vector<OptionSpec> specs = classifyOptions();
  specs.push_back(
      { "--map", true, "OUT.yaml", "write the map_server map OUT.yaml + OUT.png (class ids) + OUT_colour.png" });
  specs.push_back(gravityOption());
  ParsedArgs parsed;
  Job job;
  int exit_code = 0;
  if (!prepareJob("classify", "INPUT --calibration CALIB --map OUT.yaml [--gravity X,Y,Z] [options]", args, specs, true,
                  parsed, job, exit_code))
    return exit_code;
  if (!parsed.has("--map"))
  {
    std::fprintf(stderr, "floor_tool classify: --map OUT.yaml is required\n");
    return kExitUsage;
  }
  RobotTilt tilt;
  bool with_gravity = false;
  if (!gravityTilt("classify", parsed, job, tilt, with_gravity))
    return kExitUsage;
  FloorClassifier classifier(job.params);
  const ClassifiedGrid& grid =
      classifyInput(classifier, job.input, baseFromCamera(job.plane), with_gravity ? &tilt : nullptr);

  const std::string yaml_path = parsed.value("--map");
  std::string error;
  // map_server layout, "mode: raw" so the pixels stay class ids (class_map.h).
  if (!writeClassMap(yaml_path, grid.classes, grid.geometry, "base_footprint", &error))
  {
    std::fprintf(stderr, "floor_tool classify: %s\n", error.c_str());
    return kExitFailed;
  }
  const StageTimes& t = grid.times;
  nlohmann::ordered_json summary;
  summary["input"] = job.input.path;
  summary["map"] = yaml_path;
  summary["grid"] = { { "rows", grid.geometry.rows() },
                      { "cols", grid.geometry.cols() },
                      { "resolution_m", grid.geometry.resolution_m } };
  summary["cells"] = classCountsJson(grid.class_counts);
  summary["params"] = changedParamsJson(changedParams(job.params));
  summary["noise"] = noiseSummaryJson(job);
  if (with_gravity)  // the robot's tilt against the calibration: nose up, left side up positive
    summary["tilt_deg"] = { { "pitch", tilt.pitch_rad * kRadToDeg },
                            { "roll", tilt.roll_rad * kRadToDeg },
                            { "angle", tilt.angle_rad * kRadToDeg } };
  summary["times_ms"] = { { "height_map", t.height_map_ms },
                          { "fill", t.fill_ms },
                          { "gradient", t.gradient_ms },
                          { "smooth", t.smooth_ms },
                          { "classify", t.classify_ms },
                          { "hazards", t.hazards_ms },
                          { "total", t.total_ms } };
  std::printf("%s\n", summary.dump(2).c_str());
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
  std::vector<OptionSpec> specs = classifyOptions();
  specs.push_back({ "--repeat", true, "N", "frames to time after 3 warm-up frames (default 100)" });
  specs.push_back(gravityOption());
  ParsedArgs parsed;
  Job job;
  int exit_code = 0;
  if (!prepareJob("benchmark", "INPUT --calibration CALIB [--repeat N] [options]", args, specs, true, parsed, job,
                  exit_code))
    return exit_code;
  int repeat = 100;
  std::string error;
  if (!parsed.integer("--repeat", repeat, &error) || repeat < 1)
  {
    std::fprintf(stderr, "floor_tool benchmark: %s\n", error.empty() ? "--repeat must be at least 1" : error.c_str());
    return kExitUsage;
  }
  RobotTilt tilt;
  bool with_gravity = false;
  if (!gravityTilt("benchmark", parsed, job, tilt, with_gravity))
    return kExitUsage;
  FloorClassifier classifier(job.params);
  const Eigen::Isometry3d base_from_camera = baseFromCamera(job.plane);
  const RobotTilt* gravity = with_gravity ? &tilt : nullptr;
  for (int i = 0; i < 3; ++i)
    classifyInput(classifier, job.input, base_from_camera, gravity);
  // The thesis's steps, then hazards_ms broken down into the stages beyond the thesis (doc/architecture.md).
  const char* names[] = { "1 height map", "2 hole fill",   "3 gradient",  "4 smooth",    "5 classify",  "6 hazards",
                          " steep ramps", " cross slopes", " bump tests", "  raised px", " drop edges", " shadows",
                          " regions",     " margins",      " confidence", " outputs",    "frame" };
  constexpr int kStages = sizeof names / sizeof names[0];
  std::vector<double> stages[kStages];
  for (int i = 0; i < repeat; ++i)
  {
    const StageTimes& t = classifyInput(classifier, job.input, base_from_camera, gravity).times;
    const double values[kStages] = { t.height_map_ms, t.fill_ms,        t.gradient_ms,    t.smooth_ms,
                                     t.classify_ms,   t.hazards_ms,     t.steep_ramps_ms, t.cross_slopes_ms,
                                     t.bump_tests_ms, t.pixel_bumps_ms, t.drop_edges_ms,  t.shadows_ms,
                                     t.regions_ms,    t.margins_ms,     t.confidence_ms,  t.outputs_ms,
                                     t.total_ms };
    for (int s = 0; s < kStages; ++s)
      stages[s].push_back(values[s]);
  }
  std::printf("%s: %s, %d x %d cells of %g m, %d frames (after 3 warm-up)\n", job.input.path.c_str(),
              job.input.from_depth_image ? "depth image" : "cloud", classifier.params().grid.rows(),
              classifier.params().grid.cols(), classifier.params().grid.resolution_m, repeat);
  if (with_gravity)
    std::printf("against gravity: tilt pitch %.2f deg, roll %.2f deg\n", tilt.pitch_rad * kRadToDeg,
                tilt.roll_rad * kRadToDeg);
  std::printf("%-14s %10s %10s\n", "stage", "median ms", "p95 ms");
  for (int s = 0; s < kStages; ++s)
    std::printf("%-14s %10.3f %10.3f\n", names[s], percentile(stages[s], 0.5), percentile(stages[s], 0.95));
  return 0;
}

const bool registered_classify = registerCommand(
    { "classify",
      "INPUT --calibration CALIB.json --map OUT.yaml [--gravity X,Y,Z] [--plane A,B,C,D] [--resolution M] "
      "[--intrinsics ...] [--params F] [--set N=V]",
      "classify a frame's grid (floor, ramp, bump, obstacle, unknown): map_server map, colour PNG, JSON summary",
      runClassify });
const bool registered_benchmark = registerCommand(
    { "benchmark",
      "INPUT --calibration CALIB.json [--repeat N] [--gravity X,Y,Z] [--resolution M] [--intrinsics ...] [--params F] "
      "[--set N=V]",
      "time the classifier on a frame: median and p95 per frame and per stage", runBenchmark });

}  // namespace
}  // namespace tool
}  // namespace floor_features
