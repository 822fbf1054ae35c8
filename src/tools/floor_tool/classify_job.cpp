// floor_tool's shared classifying job: calibration, parameters, the frame (classify_job.h).
#include "classify_job.h"
#include "tool_params.h"

#include "floor_features/io/calibration_file.h"
#include "floor_features/io/param_table.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace floor_features
{
namespace tool
{
namespace
{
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

}  // namespace

std::vector<OptionSpec> classifyOptions()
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

bool prepareJob(const char* command, const char* usage, const std::vector<std::string>& args,
                const std::vector<OptionSpec>& specs, bool load_input, ParsedArgs& parsed, Job& job, int& exit_code,
                bool with_mapper)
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
        "usage: floor_tool %s %s\n\n--params and --set take "
        "floor_classifier's parameters by their ROS names and units (cfg/Classifier.cfg), e.g.\n"
        "--set obstacle_gradient=0.03.\n\noptions:\n%s",
        command, usage, optionsHelp(specs).c_str());
    exit_code = 0;
    return false;
  }
  exit_code = kExitUsage;
  if (load_input && parsed.positional.size() != 1)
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
    if (calibration.gravity_used)
      job.gravity_reference = calibration.plane.normal;
    // The file's noise model (measured by the calibration, or the Kinect v1 default of a file without one):
    // what sensor_profile auto and measured predict the cells' noise from when it is measured.
    job.params.noise.measured_noise = calibration.noise;
    job.noise_source = "the calibration file";
  }
  // --params, then --set, then --resolution (the same as --set resolution=M).
  const bool params_ok = with_mapper ? applyToolParams(command, parsed, job.params, job.map_params, &error)
                                     : applyToolParams(command, parsed, job.params, &error);
  if (!params_ok || !parsed.number("--resolution", job.params.grid.resolution_m, &error))
  {
    std::fprintf(stderr, "floor_tool %s: %s\n", command, error.c_str());
    return false;
  }
  job.map_params.resolution_m = job.params.grid.resolution_m;  // the map's cells are the classifier's
  std::string why = job.params.validate();
  if (why.empty() && with_mapper)
    why = job.map_params.validate();
  if (!why.empty())
  {
    std::fprintf(stderr, "floor_tool %s: invalid parameters: %s\n", command, why.c_str());
    return false;
  }
  reportChangedParams(command, changedParams(job.params));
  if (with_mapper)
    reportChangedParams(command, changedParams(job.map_params));
  if (load_input && !loadToolInput(parsed.positional[0], parsed, job.input, &error))
  {
    std::fprintf(stderr, "floor_tool %s: %s\n", command, error.c_str());
    exit_code = kExitFailed;
    return false;
  }
  // Once the job is ready (fuse reads its frames later: there a bad input's error comes first, without it).
  if (load_input)
    std::fprintf(stderr, "floor_tool %s: noise model %s (%s)\n", command,
                 sensorProfileName(resolvedSensorProfile(job.params.noise)),
                 sensorProfileWhy(job.params.noise, job.noise_source).c_str());
  exit_code = 0;
  return true;
}

nlohmann::ordered_json noiseSummaryJson(const Job& job)
{
  const NoiseParams& noise = job.params.noise;
  const DepthNoiseModel model = resolvePixelNoise(noise, job.input.from_depth_image ? job.input.intrinsics.fx : 0.0);
  nlohmann::ordered_json out;
  out["profile"] = sensorProfileName(resolvedSensorProfile(noise));
  out["sensor_profile"] = sensorProfileName(noise.sensor_profile);
  out["why"] = sensorProfileWhy(noise, job.noise_source);
  out["model"] = { { "a_m", model.a_m },
                   { "b_per_m", model.b_per_m },
                   { "quantisation_per_m", model.quantisation_per_m },
                   { "patch_px", model.correlation_px },
                   { "texture_hole_max_m", model.texture_hole_max_m } };
  return out;
}

OptionSpec gravityOption()
{
  return { "--gravity", true, "X,Y,Z",
           "\"up\" as an accelerometer at rest reads it now (optical frame, any scale): slopes, ramps and cross "
           "slopes against gravity (the grid stays in base_footprint)" };
}

bool gravityTilt(const char* command, const ParsedArgs& parsed, const Job& job, RobotTilt& tilt, bool& given)
{
  given = parsed.has("--gravity");
  if (!given)
    return true;
  Eigen::Vector3d up_optical;
  std::string error;
  if (!parseGravity(parsed.value("--gravity"), up_optical, &error))
  {
    std::fprintf(stderr, "floor_tool %s: %s\n", command, error.c_str());
    return false;
  }
  tilt = robotTilt(baseFromCamera(job.plane), up_optical, job.gravity_reference);
  return true;
}

const ClassifiedGrid& classifyInput(FloorClassifier& classifier, const ToolInput& input,
                                    const Eigen::Isometry3d& base_from_camera, const RobotTilt* tilt)
{
  if (input.from_depth_image)
    return classifier.classify(input.depthView(), input.intrinsics, base_from_camera, tilt);
  return classifier.classify(input.cloud, base_from_camera, tilt);
}

}  // namespace tool
}  // namespace floor_features
