// floor_tool calibrate: the floor plane, pitch, roll and height of a camera from one or more frames (README, Files,
// without ROS).
#include "commands.h"
#include "tool_input.h"
#include "tool_params.h"

#include "floor_features/calibration/calibration.h"
#include "floor_features/io/calibration_file.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
namespace
{
constexpr int kExitRefused = 1;
constexpr int kExitUsage = 2;

std::vector<OptionSpec> calibrateOptions()
{
  std::vector<OptionSpec> specs = {
    { "--json", true, "OUT", "write the result as JSON to OUT (default: stdout)" },
    { "--yaml", true, "OUT", "also save the versioned YAML calibration file the nodelet loads" },
    { "--fullest-bin", false, "",
      "pick the floor as the thesis does (appendix B, fullest height bin) instead of the nearest surface" },
    { "--table4", false, "", "print the thesis's Table 4 (rms of data sets 1, 2 against planes 1, 2, 3) to stdout" },
    { "--gravity", true, "X,Y,Z",
      "'up' as an accelerometer at rest reads it, in the optical frame, any scale: pitch and roll from it, the "
      "height from the floor; refused when the floor is more than max_gravity_disagreement off it" },
    { "--frames", true, "K",
      "bag INPUT: accumulate K frames from --frame on (default 10, as the nodelet's `frames`; fewer at the bag's "
      "end)" },
  };
  for (const OptionSpec& spec : inputOptionSpecs())
    specs.push_back(spec);
  for (const OptionSpec& spec : paramOptionSpecs())
    specs.push_back(spec);
  return specs;
}

void printHelp(std::FILE* out)
{
  std::fprintf(
      out,
      "usage: floor_tool calibrate INPUT [INPUT...] [--json OUT] [--yaml OUT] [--intrinsics FX,FY,CX,CY] "
      "[--depth-scale M]\n"
      "       [--gravity X,Y,Z] [--params FILE.yaml] [--set NAME=VALUE ...]\n\n"
      "Finds the floor (thesis appendix B, refined) in INPUT: an organized .pcd in the optical frame, or a\n"
      "16-bit depth .png/.tif/.tiff with --intrinsics, or a ROS bag (--topic, --frame N, --frames K: frames "
      "N..N+K-1).\n"
      "Several INPUTs of one camera pose are accumulated.\n"
      "Writes JSON with plane [a,b,c,d] (n.p + d = 0, n toward the camera, d = height), pitch_deg, roll_deg,\n"
      "height_m, rms_mm, inlier_fraction (and params: those changed from the defaults). Exit 1 with the reason\n"
      "on stderr when the calibration is refused. --params and --set take floor_calibration's parameters by their\n"
      "ROS names and units (cfg/Calibration.cfg), e.g. --set max_rms=0.01.\n"
      "With --gravity (e.g. 0,-9.8,0 for a level camera), pitch and roll come from gravity and the JSON adds\n"
      "gravity_angle_deg (the fitted floor vs gravity) and floor_fit_plane; beyond max_gravity_disagreement\n"
      "(2 deg) it refuses: the floor is not level (a ramp?) or the IMU is not at rest or not in this frame.\n\n"
      "options:\n%s",
      optionsHelp(calibrateOptions()).c_str());
}

// Thesis Table 4: data set 1 = floor points, 2 = all ROI points; plane 1 = fit to 1, 2 = fit to 2,
// 3 = angle and height estimates only (roll 0). Also the thesis's own step-5 plane before our refinement.
void printTable4(const CalibrationResult& result, const CalibrationDiagnostics& diagnostics)
{
  const Table4 table = thesisTable4(result, diagnostics);
  Plane thesis_plane;
  const bool have_thesis_plane = fitPlane(diagnostics.thesis_floor_points, thesis_plane);
  std::printf("Table 4 (rms [mm]; data set 1 = %zu floor points, data set 2 = %zu ROI points)\n",
              diagnostics.floor_points.size(), diagnostics.roi_points.size());
  std::printf("%-40s %12s %12s\n", "", "data set 1", "data set 2");
  const char* names[3] = { "plane 1 (fit to data set 1)", "plane 2 (fit to data set 2)",
                           "plane 3 (angle + height estimate)" };
  for (int p = 0; p < 3; ++p)
    std::printf("%-40s %12.2f %12.2f\n", names[p], table.rms_m[p][0] * 1000.0, table.rms_m[p][1] * 1000.0);
  if (have_thesis_plane)
    std::printf("%-40s %12.2f %12.2f\n", "thesis step-5 plane (before refinement)",
                rmsToPlane(diagnostics.floor_points, thesis_plane) * 1000.0,
                rmsToPlane(diagnostics.roi_points, thesis_plane) * 1000.0);
  std::printf("%-40s %12s %12s\n", "thesis, plane 1/2/3 (52 deg, clean floor)", "3.38/3.39/4.26", "3.51/3.50/4.49");
}

int runCalibrate(const std::vector<std::string>& args)
{
  const std::vector<OptionSpec> specs = calibrateOptions();
  ParsedArgs parsed;
  std::string error;
  if (!parseArgs(args, specs, parsed, &error))
  {
    std::fprintf(stderr, "floor_tool calibrate: %s\n\n", error.c_str());
    printHelp(stderr);
    return kExitUsage;
  }
  if (parsed.has("--help"))
  {
    printHelp(stdout);
    return 0;
  }
  if (parsed.positional.empty())
  {
    std::fprintf(stderr, "floor_tool calibrate: no INPUT\n\n");
    printHelp(stderr);
    return kExitUsage;
  }

  CalibrationParams params;
  if (parsed.has("--fullest-bin"))
    params.floor_mode = FloorModeChoice::kFullest;
  if (!applyToolParams("calibrate", parsed, params, &error))
  {
    std::fprintf(stderr, "floor_tool calibrate: %s\n", error.c_str());
    return kExitUsage;
  }
  const std::string invalid = params.validate();
  if (!invalid.empty())
  {
    std::fprintf(stderr, "floor_tool calibrate: invalid parameters: %s\n", invalid.c_str());
    return kExitUsage;
  }
  const std::vector<ParamChange> changes = changedParams(params);
  reportChangedParams("calibrate", changes);
  FloorCalibrator calibrator(params);
  if (parsed.has("--gravity"))
  {
    Eigen::Vector3d up_optical;
    if (!parseGravity(parsed.value("--gravity"), up_optical, &error))
    {
      std::fprintf(stderr, "floor_tool calibrate: %s\n", error.c_str());
      return kExitUsage;
    }
    calibrator.setGravity(up_optical);
  }
  int bag_frames = 10;
  if (!parsed.integer("--frames", bag_frames, &error) || bag_frames < 1)
  {
    std::fprintf(stderr, "floor_tool calibrate: %s\n", error.empty() ? "--frames must be at least 1" : error.c_str());
    return kExitUsage;
  }
  for (const std::string& path : parsed.positional)
  {
    if (isBagPath(path))
    {
      BagQuery query;
      if (!bagQueryOf(parsed, bag_frames, query, &error))
      {
        std::fprintf(stderr, "floor_tool calibrate: %s\n", error.c_str());
        return kExitUsage;
      }
      int used = 0;
      std::string topic;
      const bool read = readBagFrames(
          path, query,
          [&](BagFrame& frame)
          {
            std::string why;
            if (!calibrator.addFrame(frame.input.cloud, &why))
              std::fprintf(stderr, "floor_tool calibrate: %s: frame not used: %s\n", frame.input.path.c_str(),
                           why.c_str());
            topic = frame.topic;
            ++used;
            return true;
          },
          &error);
      if (!read)
      {
        std::fprintf(stderr, "floor_tool calibrate: %s\n", error.c_str());
        return kExitUsage;
      }
      if (used < bag_frames)
        std::fprintf(stderr, "floor_tool calibrate: %s: %d frames of '%s' from frame %d (the topic ends there)\n",
                     path.c_str(), used, topic.c_str(), query.first_frame);
      continue;
    }
    if (parsed.has("--frames"))
    {
      std::fprintf(stderr, "floor_tool calibrate: --frames is for .bag inputs, not '%s'\n", path.c_str());
      return kExitUsage;
    }
    ToolInput input;
    if (!loadToolInput(path, parsed, input, &error))
    {
      std::fprintf(stderr, "floor_tool calibrate: %s\n", error.c_str());
      return kExitUsage;
    }
    if (!calibrator.addFrame(input.cloud, &error))
      std::fprintf(stderr, "floor_tool calibrate: %s: frame not used: %s\n", path.c_str(), error.c_str());
  }
  CalibrationDiagnostics diagnostics;
  CalibrationResult result = calibrator.solve(&diagnostics);
  result.stamp_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();

  std::string json = calibrationToJson(result);
  if (!changes.empty())  // what it was made with, for a reproduction
  {
    nlohmann::ordered_json with_params = nlohmann::ordered_json::parse(json);
    with_params["params"] = changedParamsJson(changes);
    json = with_params.dump(2) + "\n";
  }
  if (parsed.has("--json"))
  {
    std::ofstream out(parsed.value("--json"), std::ios::trunc);
    out << json;
    out.close();
    if (!out)
    {
      std::fprintf(stderr, "floor_tool calibrate: cannot write '%s'\n", parsed.value("--json").c_str());
      return kExitUsage;
    }
  }
  else if (!parsed.has("--table4"))
  {
    std::fputs(json.c_str(), stdout);
  }
  if (parsed.has("--table4") && result.floor_points > 0)
    printTable4(result, diagnostics);
  if (!result.ok)
  {
    std::fprintf(stderr, "floor_tool calibrate: refused: %s\n", result.reason.c_str());
    return kExitRefused;
  }
  if (parsed.has("--yaml") && !saveCalibrationYaml(parsed.value("--yaml"), result, &error))
  {
    std::fprintf(stderr, "floor_tool calibrate: %s\n", error.c_str());
    return kExitUsage;
  }
  return 0;
}

const bool registered = registerCommand(
    { "calibrate",
      "INPUT [INPUT...] [--json OUT] [--intrinsics ...] [--depth-scale M] [--gravity X,Y,Z] [--params F] [--set N=V]",
      "floor plane, pitch, roll and height of the camera (thesis appendix B)", runCalibrate });

}  // namespace
}  // namespace tool
}  // namespace floor_features
