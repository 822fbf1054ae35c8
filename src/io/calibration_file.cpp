// Calibration files: versioned YAML (yaml-cpp) for the nodelet, JSON for floor_tool and people.
#include "floor_features/io/calibration_file.h"
#include "floor_features/common/angles.h"

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace floor_features
{
namespace
{
constexpr double kMaxPlausibleCameraHeightM = 10.0;
}  // namespace

namespace
{

void setError(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
}

// Fills `result` from a parsed document (YAML, or JSON, which is YAML too; its mm/deg keys are understood).
bool fromNode(const YAML::Node& root, CalibrationResult& result, std::string* error)
{
  try
  {
    if (!root.IsMap())
    {
      setError(error, "not a calibration file (no mapping at the top)");
      return false;
    }
    if (!root["version"])
    {
      setError(error, "calibration file without 'version'");
      return false;
    }
    const int version = root["version"].as<int>();
    if (version != kCalibrationFileVersion)
    {
      setError(error, "calibration file version " + std::to_string(version) + " is not the supported version " +
                          std::to_string(kCalibrationFileVersion));
      return false;
    }
    const YAML::Node plane = root["plane"];
    if (!plane || !plane.IsSequence() || plane.size() != 4)
    {
      setError(error, "calibration file needs 'plane' as [a, b, c, d]");
      return false;
    }
    const double a = plane[0].as<double>(), b = plane[1].as<double>(), c = plane[2].as<double>(),
                 d = plane[3].as<double>();
    const double norm = std::sqrt(a * a + b * b + c * c);
    if (!std::isfinite(norm) || std::fabs(norm - 1.0) > 1e-3 || !(std::isfinite(d) && d > 0.0))
    {
      setError(error, "calibration plane must have a unit normal toward the camera and d = height > 0");
      return false;
    }
    // A file is trusted as much as a fresh calibration: no camera is mounted 10 m up (the calibration's
    // own plausibility limits are parameters; this only refuses what no parameters could make sense of).
    if (d > kMaxPlausibleCameraHeightM)
    {
      setError(error, "calibration plane puts the camera " + std::to_string(d) + " m above the floor (more than " +
                          std::to_string(kMaxPlausibleCameraHeightM) + " m)");
      return false;
    }
    CalibrationResult loaded;
    loaded.plane.normal = Eigen::Vector3d(a, b, c) / norm;
    loaded.plane.d = d;
    loaded.ok = root["ok"] ? root["ok"].as<bool>() : true;
    loaded.reason = root["reason"] ? root["reason"].as<std::string>() : std::string();
    // Derived angles are recomputed from the plane, so a hand-edited file cannot disagree with itself.
    loaded.pitch_rad = pitchFromPlane(loaded.plane);
    loaded.roll_rad = rollFromPlane(loaded.plane);
    loaded.height_m = loaded.plane.d;
    auto optional = [&root](const char* key, double fallback)
    {
      const YAML::Node node = root[key];
      return node && !node.IsNull() ? node.as<double>() : fallback;
    };
    loaded.rms_m = root["rms_m"] ? optional("rms_m", 0.0) : optional("rms_mm", 0.0) / 1000.0;
    loaded.inlier_fraction = optional("inlier_fraction", 0.0);
    // Counts: a negative, huge or NaN value cannot be converted to an integer (undefined behaviour, found by
    // fuzz/calibration_reader_fuzzer.cpp), so it makes the file bad instead.
    auto count = [&optional](const char* key)
    {
      const double value = optional(key, 0.0);
      if (!(value >= 0.0 && value <= 1e9))
        throw YAML::Exception(YAML::Mark::null_mark(), std::string("'") + key + "' is not a count");
      return value;
    };
    loaded.floor_points = static_cast<std::size_t>(count("floor_points"));
    loaded.roi_points = static_cast<std::size_t>(count("roi_points"));
    loaded.frames = static_cast<int>(count("frames"));
    loaded.angle_estimate_rad = root["angle_estimate_rad"] ? optional("angle_estimate_rad", 0.0)
                                                           : optional("angle_estimate_deg", 0.0) * kDegToRad;
    loaded.height_estimate_m = optional("height_estimate_m", 0.0);
    loaded.stamp_s = optional("stamp_s", 0.0);
    // With gravity (a calibration without it, or a file from before the keys, has neither): the angle between the
    // floor fit and gravity.
    if (root["gravity_angle_rad"] || root["gravity_angle_deg"])
    {
      loaded.gravity_used = true;
      loaded.gravity_angle_rad = root["gravity_angle_rad"] ? optional("gravity_angle_rad", 0.0)
                                                           : optional("gravity_angle_deg", 0.0) * kDegToRad;
      const YAML::Node fit = root["floor_fit_plane"];
      if (fit && fit.IsSequence() && fit.size() == 4)
      {
        std::string why;
        loaded.floor_fit_plane = Plane::fromCoefficients(fit[0].as<double>(), fit[1].as<double>(), fit[2].as<double>(),
                                                         fit[3].as<double>(), &why);
        if (!why.empty())
          throw YAML::Exception(YAML::Mark::null_mark(), "'floor_fit_plane': " + why);
      }
    }
    // The noise measured on the floor; files without it keep the Kinect v1 default (DepthNoiseModel).
    const YAML::Node noise = root["noise"];
    if (noise && noise.IsMap())
    {
      DepthNoiseModel& model = loaded.noise;
      auto value = [&noise](const char* key, double fallback)
      {
        const YAML::Node node = noise[key];
        return node && !node.IsNull() ? node.as<double>() : fallback;
      };
      model.a_m = value("a_m", model.a_m);
      model.b_per_m = value("b_per_m", model.b_per_m);
      model.quantisation_per_m = value("quantisation_per_m", 0.0);
      model.min_range_m = value("min_range_m", 0.0);
      model.max_range_m = value("max_range_m", 0.0);
      const double samples = value("samples", 0.0);
      model.correlation_px = value("correlation_px", 0.0);  // older files: not measured
      if (!(model.a_m >= 0.0 && model.a_m < 1.0) || !(model.b_per_m >= 0.0 && model.b_per_m < 1.0) ||
          !(model.quantisation_per_m >= 0.0 && model.quantisation_per_m < 1.0) || !(samples >= 0.0 && samples <= 1e12))
        throw YAML::Exception(YAML::Mark::null_mark(), "'noise' needs a_m, b_per_m, quantisation_per_m in [0, 1)");
      if (!model.correlationValid())
        throw YAML::Exception(YAML::Mark::null_mark(), "'noise': correlation_px must be 0 (not measured) or 1 .. 32");
      model.samples = static_cast<std::size_t>(samples);
      model.measured = true;
    }
    result = loaded;
    return true;
  }
  catch (const YAML::Exception& e)
  {
    setError(error, std::string("bad calibration file: ") + e.what());
    return false;
  }
}

}  // namespace

bool saveCalibrationYaml(const std::string& path, const CalibrationResult& result, std::string* error)
{
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::Comment(
      "floor_features calibration: plane n.p + d = 0 in the camera optical frame, n toward the "
      "camera, d = camera height [m]; angles [rad]");
  out << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << kCalibrationFileVersion;
  out << YAML::Key << "ok" << YAML::Value << result.ok;
  if (!result.reason.empty())
    out << YAML::Key << "reason" << YAML::Value << result.reason;
  out << YAML::Key << "plane" << YAML::Value << YAML::Flow << YAML::BeginSeq << result.plane.normal.x()
      << result.plane.normal.y() << result.plane.normal.z() << result.plane.d << YAML::EndSeq;
  out << YAML::Key << "pitch_rad" << YAML::Value << result.pitch_rad;
  out << YAML::Key << "roll_rad" << YAML::Value << result.roll_rad;
  out << YAML::Key << "height_m" << YAML::Value << result.height_m;
  out << YAML::Key << "rms_m" << YAML::Value << result.rms_m;
  out << YAML::Key << "inlier_fraction" << YAML::Value << result.inlier_fraction;
  out << YAML::Key << "floor_points" << YAML::Value << result.floor_points;
  out << YAML::Key << "roi_points" << YAML::Value << result.roi_points;
  out << YAML::Key << "frames" << YAML::Value << result.frames;
  out << YAML::Key << "angle_estimate_rad" << YAML::Value << result.angle_estimate_rad;
  out << YAML::Key << "height_estimate_m" << YAML::Value << result.height_estimate_m;
  out << YAML::Key << "stamp_s" << YAML::Value << result.stamp_s;
  if (result.gravity_used)
  {
    out << YAML::Key << "gravity_angle_rad" << YAML::Comment("floor fit vs gravity; the plane is normal to gravity");
    out << YAML::Value << result.gravity_angle_rad;
    const Plane& fit = result.floor_fit_plane;
    out << YAML::Key << "floor_fit_plane" << YAML::Value << YAML::Flow << YAML::BeginSeq << fit.normal.x()
        << fit.normal.y() << fit.normal.z() << fit.d << YAML::EndSeq;
  }
  if (result.noise.measured)
  {
    const DepthNoiseModel& noise = result.noise;
    out << YAML::Key << "noise" << YAML::Comment("sigma_z(z) = a_m + b_per_m * z^2 [m], measured on the floor");
    out << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "a_m" << YAML::Value << noise.a_m;
    out << YAML::Key << "b_per_m" << YAML::Value << noise.b_per_m;
    out << YAML::Key << "quantisation_per_m" << YAML::Value << noise.quantisation_per_m;
    out << YAML::Key << "min_range_m" << YAML::Value << noise.min_range_m;
    out << YAML::Key << "max_range_m" << YAML::Value << noise.max_range_m;
    out << YAML::Key << "samples" << YAML::Value << noise.samples;
    out << YAML::Key << "correlation_px" << YAML::Value << noise.correlation_px
        << YAML::Comment("patch of pixels whose depth errors are correlated");
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  if (!out.good())
  {
    setError(error, std::string("cannot format the calibration: ") + out.GetLastError());
    return false;
  }
  // The default place (~/.ros/floor_features/) may not exist yet on a new robot.
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code mkdir_error;
  if (!parent.empty())
    std::filesystem::create_directories(parent, mkdir_error);
  if (mkdir_error)
  {
    setError(error, "cannot create '" + parent.string() + "': " + mkdir_error.message());
    return false;
  }
  std::ofstream file(path, std::ios::trunc);
  file << out.c_str() << "\n";
  file.close();
  if (!file)
  {
    setError(error, "cannot write '" + path + "'");
    return false;
  }
  if (error)
    error->clear();
  return true;
}

bool loadCalibrationYaml(const std::string& path, CalibrationResult& result, std::string* error)
{
  try
  {
    const YAML::Node root = YAML::LoadFile(path);
    if (!fromNode(root, result, error))
    {
      if (error)
        *error = "'" + path + "': " + *error;
      return false;
    }
  }
  catch (const YAML::Exception& e)
  {
    setError(error, "cannot read '" + path + "': " + e.what());
    return false;
  }
  if (error)
    error->clear();
  return true;
}

std::string calibrationToJson(const CalibrationResult& result)
{
  // Non-finite numbers are written as null (nlohmann's choice), which reads back as "not set".
  nlohmann::ordered_json json;
  json["version"] = kCalibrationFileVersion;
  json["ok"] = result.ok;
  if (!result.reason.empty())
    json["reason"] = result.reason;
  json["plane"] = { result.plane.normal.x(), result.plane.normal.y(), result.plane.normal.z(), result.plane.d };
  json["pitch_deg"] = result.pitch_rad * kRadToDeg;
  json["roll_deg"] = result.roll_rad * kRadToDeg;
  json["height_m"] = result.height_m;
  json["rms_mm"] = result.rms_m * 1000.0;
  json["inlier_fraction"] = result.inlier_fraction;
  json["floor_points"] = result.floor_points;
  json["roi_points"] = result.roi_points;
  json["frames"] = result.frames;
  json["angle_estimate_deg"] = result.angle_estimate_rad * kRadToDeg;
  json["height_estimate_m"] = result.height_estimate_m;
  if (result.noise.measured)  // sigma_z(z) = a_m + b_per_m * z^2 [m], measured on the floor
    json["noise"] = { { "a_m", result.noise.a_m },
                      { "b_per_m", result.noise.b_per_m },
                      { "quantisation_per_m", result.noise.quantisation_per_m },
                      { "min_range_m", result.noise.min_range_m },
                      { "max_range_m", result.noise.max_range_m },
                      { "samples", result.noise.samples },
                      { "correlation_px", result.noise.correlation_px } };
  if (result.nearest_floor_m > 0.0)
  {
    json["nearest_floor_m"] = result.nearest_floor_m;
    json["below_fraction"] = result.below_fraction;
  }
  if (result.gravity_used)  // the plane is normal to gravity; the floor as fitted, and the angle between them
  {
    const Plane& fit = result.floor_fit_plane;
    json["gravity_angle_deg"] = result.gravity_angle_rad * kRadToDeg;
    json["floor_fit_plane"] = { fit.normal.x(), fit.normal.y(), fit.normal.z(), fit.d };
  }
  json["stamp_s"] = result.stamp_s;
  return json.dump(2) + "\n";
}

bool loadCalibrationFile(const std::string& path, CalibrationResult& result, std::string* error)
{
  // JSON is (flow) YAML: one parser reads both; the JSON keys in degrees and mm are understood above.
  return loadCalibrationYaml(path, result, error);
}

}  // namespace floor_features
