// A drive written to files for floor_tool fuse (README, Files, without ROS): SEQUENCE.csv, one 16-bit
// depth PNG per frame, the exact calibration and intrinsics, and the ground truth to score a fused map against.
#include "floor_features/calibration/calibration.h"
#include "floor_features/common/validation.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/io/class_map.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/sim/simulator.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace floor_features
{
namespace
{
std::string frameName(int index, const char* suffix)
{
  char name[64];
  std::snprintf(name, sizeof(name), "frame_%04d_%s", index, suffix);
  return name;
}

/// A CSV row `name,stamp,x,y,yaw`; %.9g keeps poses exact to well below a millimetre and a microradian.
void writeRow(std::ofstream& out, const std::string& name, double stamp_s, const PlanarPose& pose)
{
  char row[256];
  std::snprintf(row, sizeof(row), "%s,%.9g,%.9g,%.9g,%.9g\n", name.c_str(), stamp_s, pose.x_m, pose.y_m, pose.yaw_rad);
  out << row;
}

/// The grid in odom that covers the whole path (every pose the recording passes) plus `margin_m` around it.
GridGeometry pathGrid(const Scene& scene, double seconds, double resolution_m, double margin_m)
{
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();
  Eigen::Vector2d hi = Eigen::Vector2d::Zero();
  constexpr double kStepS = 0.05;
  for (double t = 0.0; t <= seconds + kStepS; t += kStepS)
  {
    const PlanarPose p = trueOdometry(scene, std::min(t, seconds));
    lo = lo.cwiseMin(Eigen::Vector2d(p.x_m, p.y_m));
    hi = hi.cwiseMax(Eigen::Vector2d(p.x_m, p.y_m));
  }
  GridGeometry grid;
  grid.resolution_m = resolution_m;
  // Whole cells from a corner on the resolution's lattice, so the cells of two drives' truths line up.
  const Eigen::Vector2d corner = ((lo.array() - margin_m) / resolution_m).floor() * resolution_m;
  const Eigen::Vector2d far = ((hi.array() + margin_m) / resolution_m).ceil() * resolution_m;
  grid.length_x_m = far.x() - corner.x();
  grid.length_y_m = far.y() - corner.y();
  grid.center_m = 0.5 * (corner + far);
  return grid;
}

}  // namespace

std::string exactCalibrationJson(const Scene& scene)
{
  CalibrationResult calibration;
  calibration.ok = true;
  calibration.plane = scene.floorPlane();
  calibration.pitch_rad = pitchFromPlane(calibration.plane);
  calibration.roll_rad = rollFromPlane(calibration.plane);
  calibration.height_m = calibration.plane.d;
  calibration.inlier_fraction = 1.0;
  calibration.frames = 1;
  return calibrationToJson(calibration);
}

int DriveRecordingOptions::frameCount(const Scene& scene) const
{
  const double length_s = seconds < 0.0 ? trajectoryDuration(scene) : seconds;
  // 1e-9: a duration that is a whole number of frame periods ends on a frame despite rounding.
  return static_cast<int>(std::floor(length_s * rate_hz + 1e-9)) + 1;
}

std::string DriveRecordingOptions::validate() const
{
  Reasons why;
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0))
    why.add() << "rate must be within 0..1000 Hz";
  if (!(seconds < 0.0 || seconds <= 3600.0))
    why.add() << "seconds must be at most an hour";
  why.within(odom_truth_resolution_m, kMinCellM, kMaxCellM, "the odom truth's resolution", "m");
  if (!(odom_truth_margin_m >= 0.0 && odom_truth_margin_m <= 20.0))
    why.add() << "the odom truth's margin must be within 0..20 m";
  const std::string grid = frame_truth_grid.validate();
  if (!grid.empty())
    why.add() << "frame truth grid: " << grid;
  return why.str();
}

bool writeDriveSequence(const Scene& scene, const DriveRecordingOptions& options, const std::string& dir,
                        std::string* error, int* frames)
{
  std::string why = options.validate();
  const auto fail = [&](const std::string& message)
  {
    if (error)
      *error = message;
    return false;
  };
  if (!why.empty())
    return fail(why);
  const int count = options.frameCount(scene);
  if (count > 100000)
    return fail("more than 100000 frames");
  std::error_code mkdir_error;
  std::filesystem::create_directories(dir, mkdir_error);
  if (mkdir_error)
    return fail("cannot create '" + dir + "': " + mkdir_error.message());
  const std::string prefix = dir + "/";

  std::ofstream sequence(prefix + "SEQUENCE.csv");
  std::ofstream truth_poses(prefix + "TRUTH.csv");
  sequence << "file,stamp,x,y,yaw\n";
  truth_poses << "frame,stamp,x,y,yaw\n";
  SimulatedFrame frame;
  Scene at;
  for (int i = 0; i < count; ++i)
  {
    const double t_s = i / options.rate_hz;
    if (!sceneAt(scene, t_s, at, &why))
      return fail(why);
    renderFrame(at, frame, static_cast<std::uint64_t>(i));
    const std::string depth_name = frameName(i, "depth.png");
    if (!writeDepthPng16(prefix + depth_name, frame.depth, &why))
      return fail(why);
    if (options.frame_truth && !writeClassMap(prefix + frameName(i, "truth.yaml"),
                                              groundTruthGrid(at, options.frame_truth_grid, frame).visible_classes,
                                              options.frame_truth_grid, "base_footprint", &why))
      return fail(why);
    writeRow(sequence, depth_name, t_s, reportedOdometry(scene, t_s));
    writeRow(truth_poses, depth_name, t_s, trueOdometry(scene, t_s));
  }
  if (!sequence || !truth_poses)
    return fail("cannot write SEQUENCE.csv or TRUTH.csv in " + dir);

  // Every cell's class in odom at the last frame (where the moving objects end up): the truth is taken from
  // straight above odom's lattice, so the robot is put at the odom origin, level, for it.
  const double last_s = (count - 1) / options.rate_hz;
  if (!sceneAt(scene, last_s, at, &why))
    return fail(why);
  at.world_from_base = worldFromOdom(scene);
  const GridGeometry odom_grid = pathGrid(scene, last_s, options.odom_truth_resolution_m, options.odom_truth_margin_m);
  SimulatedFrame no_frame;  // no pixels: only `classes` is written
  no_frame.intrinsics.width = 0;
  no_frame.intrinsics.height = 0;
  if (!writeClassMap(prefix + "truth_odom.yaml", groundTruthGrid(at, odom_grid, no_frame).classes, odom_grid, "odom",
                     &why))
    return fail(why);

  std::ofstream calibration(prefix + "calibration.json");
  calibration << exactCalibrationJson(scene);
  const CameraIntrinsics& k = scene.camera.intrinsics;
  std::ofstream intrinsics(prefix + "intrinsics.txt");
  intrinsics.precision(12);
  intrinsics << k.fx << "," << k.fy << "," << k.cx << "," << k.cy << "\n";
  if (!calibration || !intrinsics)
    return fail("cannot write calibration.json or intrinsics.txt in " + dir);
  if (frames)
    *frames = count;
  if (error)
    error->clear();
  return true;
}

}  // namespace floor_features
