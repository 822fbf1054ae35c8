// Calibration files: YAML round trip, versions, refusals of bad files, the JSON fields of README, Files, without ROS.
#include "floor_features/io/calibration_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include <unistd.h>

namespace floor_features
{
namespace
{
std::string tempPath(const std::string& name)
{
  return ::testing::TempDir() + "floor_features_calib_" + std::to_string(::getpid()) + "_" + name;
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::trunc) << text;
}

CalibrationResult sample()
{
  CalibrationResult r;
  r.ok = true;
  r.plane = planeFromPose(0.715, 0.8, 0.1);
  r.pitch_rad = pitchFromPlane(r.plane);
  r.roll_rad = rollFromPlane(r.plane);
  r.height_m = r.plane.d;
  r.rms_m = 0.00212;
  r.inlier_fraction = 0.6;
  r.floor_points = 67017;
  r.roi_points = 112416;
  r.frames = 3;
  r.angle_estimate_rad = 0.81;
  r.height_estimate_m = 0.716;
  r.stamp_s = 1700000000.5;
  return r;
}

TEST(CalibrationIoTest, YamlRoundTrip)
{
  const CalibrationResult r = sample();
  const std::string path = tempPath("rt.yaml");
  std::string error;
  ASSERT_TRUE(saveCalibrationYaml(path, r, &error)) << error;
  CalibrationResult back;
  ASSERT_TRUE(loadCalibrationYaml(path, back, &error)) << error;
  EXPECT_TRUE(back.ok);
  EXPECT_TRUE(back.plane.normal.isApprox(r.plane.normal, 1e-15));
  EXPECT_DOUBLE_EQ(back.plane.d, r.plane.d);
  EXPECT_NEAR(back.pitch_rad, r.pitch_rad, 1e-12);
  EXPECT_NEAR(back.roll_rad, r.roll_rad, 1e-12);
  EXPECT_DOUBLE_EQ(back.rms_m, r.rms_m);
  EXPECT_DOUBLE_EQ(back.inlier_fraction, r.inlier_fraction);
  EXPECT_EQ(back.floor_points, r.floor_points);
  EXPECT_EQ(back.roi_points, r.roi_points);
  EXPECT_EQ(back.frames, 3);
  EXPECT_DOUBLE_EQ(back.angle_estimate_rad, r.angle_estimate_rad);
  EXPECT_DOUBLE_EQ(back.stamp_s, r.stamp_s);
  std::remove(path.c_str());
}

TEST(CalibrationIoTest, RefusesAnImplausibleHeight)
{
  const std::string path = tempPath("far.yaml");
  writeText(path, "version: 1\nplane: [0, -0.766, -0.643, 1.0e300]\n");
  CalibrationResult back;
  std::string error;
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  EXPECT_NE(error.find("above the floor"), std::string::npos) << error;
  std::remove(path.c_str());
}

TEST(CalibrationIoTest, SaveCreatesMissingDirectories)
{
  // The nodelet's default file lives in ~/.ros/floor_features/, which a new robot does not have.
  const std::string dir = tempPath("new_dir");
  const std::string path = dir + "/nested/calibration.yaml";
  std::string error;
  ASSERT_TRUE(saveCalibrationYaml(path, sample(), &error)) << error;
  CalibrationResult back;
  EXPECT_TRUE(loadCalibrationYaml(path, back, &error)) << error;
  std::remove(path.c_str());
  std::remove((dir + "/nested").c_str());
  std::remove(dir.c_str());
  // A parent that is a file cannot become a directory: a reason, not a crash.
  const std::string file = tempPath("plain_file");
  writeText(file, "x");
  EXPECT_FALSE(saveCalibrationYaml(file + "/calibration.yaml", sample(), &error));
  EXPECT_FALSE(error.empty());
  std::remove(file.c_str());
}

TEST(CalibrationIoTest, RefusesOtherVersionsAndBadFiles)
{
  const std::string path = tempPath("bad.yaml");
  CalibrationResult back;
  std::string error;
  writeText(path, "version: 2\nplane: [0, -1, 0, 1]\n");
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  EXPECT_NE(error.find("version"), std::string::npos) << error;
  writeText(path, "plane: [0, -1, 0, 1]\n");
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  writeText(path, "version: 1\n");
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  EXPECT_NE(error.find("plane"), std::string::npos) << error;
  writeText(path, "version: 1\nplane: [0, -2, 0, 1]\n");  // not a unit normal
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  writeText(path, "version: 1\nplane: [0, -1, 0, -1]\n");  // camera below the floor
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  writeText(path, "version: 1\nplane: [0, -1, zero, 1]\n");
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  EXPECT_FALSE(error.empty());
  writeText(path, "{{{{ not yaml");
  EXPECT_FALSE(loadCalibrationYaml(path, back, &error));
  EXPECT_FALSE(loadCalibrationYaml("/nonexistent/calib.yaml", back, &error));
  EXPECT_FALSE(error.empty());
  std::remove(path.c_str());
}

// The noise's correlation (DepthNoiseModel::correlation_px): a file without it is "not measured" (0); values the
// calibration cannot give are refused.
TEST(CalibrationIoTest, NoiseCorrelationIsOptionalAndChecked)
{
  const std::string path = tempPath("correlation.yaml");
  const std::string head = "version: 1\nplane: [0, -1, 0, 1]\nnoise: {a_m: 0.001, b_per_m: 0.002";
  CalibrationResult back;
  std::string error;
  writeText(path, head + "}\n");
  ASSERT_TRUE(loadCalibrationYaml(path, back, &error)) << error;
  EXPECT_TRUE(back.noise.measured);
  EXPECT_EQ(back.noise.correlation_px, 0.0);
  writeText(path, head + ", correlation_px: 7.5}\n");
  ASSERT_TRUE(loadCalibrationYaml(path, back, &error)) << error;
  EXPECT_DOUBLE_EQ(back.noise.correlation_px, 7.5);
  for (const char* bad : { "0.5", "-1", "33", ".nan", "wide" })
  {
    writeText(path, head + ", correlation_px: " + bad + "}\n");
    EXPECT_FALSE(loadCalibrationYaml(path, back, &error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
  std::remove(path.c_str());
}

TEST(CalibrationIoTest, JsonHasTheDesignFieldsAndLoadsBack)
{
  const CalibrationResult r = sample();
  const std::string json = calibrationToJson(r);
  for (const char* key : { "\"plane\"", "\"pitch_deg\"", "\"roll_deg\"", "\"height_m\"", "\"rms_mm\"",
                           "\"inlier_fraction\"", "\"version\"" })
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::string path = tempPath("c.json");
  writeText(path, json);
  CalibrationResult back;
  std::string error;
  ASSERT_TRUE(loadCalibrationFile(path, back, &error)) << error;
  EXPECT_TRUE(back.plane.normal.isApprox(r.plane.normal, 1e-12));
  EXPECT_NEAR(back.plane.d, r.plane.d, 1e-12);
  EXPECT_NEAR(back.rms_m, r.rms_m, 1e-12);                            // from rms_mm
  EXPECT_NEAR(back.angle_estimate_rad, r.angle_estimate_rad, 1e-12);  // from angle_estimate_deg
  std::remove(path.c_str());
}

TEST(CalibrationIoTest, RefusedResultSaysWhyInJson)
{
  CalibrationResult r;
  r.reason = "too few floor points (\"12\" < 2000)";
  const std::string json = calibrationToJson(r);
  EXPECT_NE(json.find("\"ok\": false"), std::string::npos);
  EXPECT_NE(json.find("\\\"12\\\""), std::string::npos) << json;
}

}  // namespace
}  // namespace floor_features
