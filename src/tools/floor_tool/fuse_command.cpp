// floor_tool fuse: a drive's frames fused into the floor map in odom.
//   fuse SEQUENCE.csv --calibration CALIB.json --map OUT.yaml [--snapshots DIR]
// SEQUENCE.csv: a header line "file,stamp,x,y,yaw", then one frame a line: an INPUT as classify reads it (path
// relative to the CSV), its stamp [s] and the pose of base_footprint in odom [m, m, rad]. The map at the last
// pose is written as a map_server map in odom (origin = the map's (min x, min y) corner).
#include "classify_job.h"
#include "commands.h"

#include "floor_features/io/class_map.h"
#include "floor_features/mapper/floor_map.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
struct SequenceRow
{
  std::string file;  // resolved against the CSV's folder
  double stamp_s = 0.0;
  Pose2D pose;
  int line = 0;
};

std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ','))
  {
    const std::size_t b = cell.find_first_not_of(" \t\r");
    const std::size_t e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  return cells;
}

bool parseNumber(const std::string& text, double& out)
{
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(out);
}

/// Reads SEQUENCE.csv: the header names the columns (file, stamp, x, y, yaw, in any order; others ignored).
bool readSequence(const std::string& path, std::vector<SequenceRow>& rows, std::string* error)
{
  std::ifstream in(path);
  if (!in)
  {
    *error = "cannot read sequence '" + path + "'";
    return false;
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  std::string line;
  if (!std::getline(in, line))
  {
    *error = path + " is empty: it needs the header file,stamp,x,y,yaw";
    return false;
  }
  const std::vector<std::string> header = splitCsv(line);
  const char* const names[5] = { "file", "stamp", "x", "y", "yaw" };
  int column[5];
  for (int k = 0; k < 5; ++k)
  {
    const auto it = std::find(header.begin(), header.end(), names[k]);
    if (it == header.end())
    {
      *error = path + ": the header has no column '" + names[k] + "' (it must name file,stamp,x,y,yaw)";
      return false;
    }
    column[k] = static_cast<int>(it - header.begin());
  }
  int number = 1;
  while (std::getline(in, line))
  {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const std::vector<std::string> cells = splitCsv(line);
    SequenceRow row;
    row.line = number;
    double v[4];
    bool ok = cells.size() >= header.size();
    for (int k = 1; ok && k < 5; ++k)
      ok = parseNumber(cells[static_cast<std::size_t>(column[k])], v[k - 1]);
    if (!ok)
    {
      *error = path + ":" + std::to_string(number) + ": expected a file and four numbers (stamp, x, y, yaw)";
      return false;
    }
    const std::string& file = cells[static_cast<std::size_t>(column[0])];
    row.file = (!file.empty() && file[0] == '/') ? file : folder + file;
    row.stamp_s = v[0];
    row.pose.x_m = v[1];
    row.pose.y_m = v[2];
    row.pose.yaw_rad = v[3];
    rows.push_back(row);
  }
  if (rows.empty())
  {
    *error = path + " lists no frames";
    return false;
  }
  return true;
}

bool makeDirectory(const std::string& dir, std::string* error)
{
  if (::mkdir(dir.c_str(), 0755) == 0 || errno == EEXIST)
    return true;
  *error = "cannot create '" + dir + "': " + std::strerror(errno);
  return false;
}

int runFuse(const std::vector<std::string>& args)
{
  std::vector<OptionSpec> specs = classifyOptions();
  specs.push_back(
      { "--map", true, "OUT.yaml", "write the fused map at the last pose: OUT.yaml + OUT.png + OUT_colour.png" });
  specs.push_back({ "--snapshots", true, "DIR", "also write DIR/frame_NNNN.yaml (+ PNGs) after every frame" });
  ParsedArgs parsed;
  Job job;
  int exit_code = 0;
  if (!prepareJob("fuse", "SEQUENCE.csv --calibration CALIB --map OUT.yaml [--snapshots DIR] [options]", args, specs,
                  false, parsed, job, exit_code, true))
    return exit_code;
  if (parsed.positional.size() != 1)
  {
    std::fprintf(stderr, "floor_tool fuse: exactly one SEQUENCE.csv expected\n");
    return kExitUsage;
  }
  if (!parsed.has("--map"))
  {
    std::fprintf(stderr, "floor_tool fuse: --map OUT.yaml is required\n");
    return kExitUsage;
  }
  std::string error;
  std::vector<SequenceRow> rows;
  if (!readSequence(parsed.positional[0], rows, &error))
  {
    std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
    return kExitFailed;
  }
  const std::string snapshots = parsed.value("--snapshots");
  if (!snapshots.empty() && !makeDirectory(snapshots, &error))
  {
    std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
    return kExitFailed;
  }

  FloorClassifier classifier(job.params);
  FloorMap map(job.map_params);
  const Eigen::Isometry3d base_from_camera = baseFromCamera(job.plane);
  FusedGrid fused;
  std::vector<double> fuse_ms;
  int clears = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const SequenceRow& row = rows[i];
    ToolInput input;
    if (!loadToolInput(row.file, parsed, input, &error))
    {
      std::fprintf(stderr, "floor_tool fuse: %s:%d: %s\n", parsed.positional[0].c_str(), row.line, error.c_str());
      return kExitFailed;
    }
    GridObservation observation = observationOf(classifyInput(classifier, input, base_from_camera));
    observation.camera_xy_m = base_from_camera.translation().head<2>();
    const FuseResult result = map.fuse(observation, row.pose, row.stamp_s);
    fuse_ms.push_back(result.fuse_ms);
    if (result.cleared)
    {
      ++clears;
      std::fprintf(stderr, "floor_tool fuse: frame %zu (line %d): %s\n", i, row.line, result.clear_reason.c_str());
    }
    if (!snapshots.empty())
    {
      char name[48];  // room for any size_t
      std::snprintf(name, sizeof(name), "/frame_%04zu.yaml", i);
      map.snapshot(row.stamp_s, fused);
      if (!writeClassMap(snapshots + name, fused.classes, fused.geometry, "odom", &error))
      {
        std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
        return kExitFailed;
      }
    }
  }
  map.snapshot(rows.back().stamp_s, fused);
  const std::string yaml_path = parsed.value("--map");
  if (!writeClassMap(yaml_path, fused.classes, fused.geometry, "odom", &error))
  {
    std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
    return kExitFailed;
  }
  std::sort(fuse_ms.begin(), fuse_ms.end());
  std::printf("{\n  \"sequence\": \"%s\",\n  \"map\": \"%s\",\n  \"frames\": %zu,\n  \"clears\": %d,\n",
              parsed.positional[0].c_str(), yaml_path.c_str(), rows.size(), clears);
  std::printf("  \"grid\": {\"rows\": %d, \"cols\": %d, \"resolution_m\": %g, \"center_m\": [%.3f, %.3f]},\n",
              fused.geometry.rows(), fused.geometry.cols(), fused.geometry.resolution_m, fused.geometry.center_m.x(),
              fused.geometry.center_m.y());
  std::printf("  \"cells\": {");
  for (int k = 0; k < kNumFloorClasses; ++k)
    std::printf("%s\"%s\": %d", k ? ", " : "", floorClassName(static_cast<FloorClass>(k)), fused.class_counts[k]);
  std::printf("},\n  \"fuse_ms_median\": %.3f\n}\n", fuse_ms[fuse_ms.size() / 2]);
  return 0;
}

const bool registered_fuse = registerCommand(
    { "fuse",
      "SEQUENCE.csv --calibration CALIB.json --map OUT.yaml [--snapshots DIR] [--intrinsics ...] [--params F] "
      "[--set N=V]",
      "fuse a drive's frames (file,stamp,x,y,yaw) into the floor map in odom: map_server map at the last pose",
      runFuse });

}  // namespace
}  // namespace tool
}  // namespace floor_features
