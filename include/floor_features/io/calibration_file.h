// Persistence of a calibration: versioned YAML (the nodelet's file) and JSON (floor_tool).
#pragma once

#include "floor_features/calibration/calibration.h"

#include <string>

namespace floor_features
{
constexpr int kCalibrationFileVersion = 1;

/// Writes the result (version, plane, pitch/roll/height, quality, frames, stamp). False and why on failure.
bool saveCalibrationYaml(const std::string& path, const CalibrationResult& result, std::string* error);
/// Reads a file written by saveCalibrationYaml; refuses another version, a missing field or a bad plane.
bool loadCalibrationYaml(const std::string& path, CalibrationResult& result, std::string* error);

/// JSON with at least plane [a,b,c,d], pitch_deg, roll_deg, height_m, rms_mm, inlier_fraction (README, Files,
/// without ROS).
std::string calibrationToJson(const CalibrationResult& result);
/// Reads a calibration JSON (as written above) or YAML, chosen by content. False and why on failure.
bool loadCalibrationFile(const std::string& path, CalibrationResult& result, std::string* error);

}  // namespace floor_features
