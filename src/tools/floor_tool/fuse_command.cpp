// floor_tool fuse: a drive's frames fused into the floor map in odom.
//   fuse SEQUENCE.csv --calibration CALIB.json --map OUT.yaml [--snapshots DIR]
//   fuse X.bag [--topic T] --calibration CALIB.json --map OUT.yaml [--snapshots DIR]
// SEQUENCE.csv: a header line "file,stamp,x,y,yaw", then one frame a line: an INPUT as classify reads it (path
// relative to the CSV), its stamp [s] and the pose of base_footprint in odom [m, m, rad]. A bag: every frame of
// its depth (or organized cloud) topic, the pose from its /tf at the frame's stamp (a frame without one is skipped
// and counted). The map at the last pose is written as a map_server map in odom (origin = the map's (min x, min y)
// corner).
#include "classify_job.h"
#include "commands.h"
#include "tool_params.h"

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
  specs.push_back({ "--odom-frame", true, "F", "bag INPUT: the fixed frame of its /tf (default odom)" });
  specs.push_back({ "--base-frame", true, "F", "bag INPUT: the robot's frame in its /tf (default base_footprint)" });
  ParsedArgs parsed;
  Job job;
  int exit_code = 0;
  if (!prepareJob("fuse", "SEQUENCE.csv|X.bag --calibration CALIB --map OUT.yaml [--snapshots DIR] [options]", args,
                  specs, false, parsed, job, exit_code, true))
    return exit_code;
  if (parsed.positional.size() != 1)
  {
    std::fprintf(stderr, "floor_tool fuse: exactly one SEQUENCE.csv or X.bag expected\n");
    return kExitUsage;
  }
  if (!parsed.has("--map"))
  {
    std::fprintf(stderr, "floor_tool fuse: --map OUT.yaml is required\n");
    return kExitUsage;
  }
  const std::string& source = parsed.positional[0];
  const bool from_bag = isBagPath(source);
  if (parsed.has("--frame"))
  {
    std::fprintf(stderr, "floor_tool fuse: --frame is for calibrate, classify and benchmark: fuse takes every frame\n");
    return kExitUsage;
  }
  if (!from_bag && (parsed.has("--topic") || parsed.has("--odom-frame") || parsed.has("--base-frame")))
  {
    std::fprintf(stderr, "floor_tool fuse: --topic, --odom-frame and --base-frame are for a .bag, not '%s'\n",
                 source.c_str());
    return kExitUsage;
  }
  std::string error;
  std::vector<SequenceRow> rows;
  BagQuery query;
  if (from_bag)
  {
    if (!bagQueryOf(parsed, -1, query, &error))
    {
      std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
      return kExitUsage;
    }
    query.with_odometry = true;
    query.odom_frame = parsed.value("--odom-frame", query.odom_frame);
    query.base_frame = parsed.value("--base-frame", query.base_frame);
  }
  else if (!readSequence(source, rows, &error))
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
  double last_stamp_s = 0.0;
  // One frame into the map; `where` names it in messages, `index` numbers its snapshot.
  const auto fuseFrame =
      [&](const ToolInput& input, const Pose2D& pose, double stamp_s, std::size_t index, const std::string& where)
  {
    GridObservation observation = observationOf(classifyInput(classifier, input, base_from_camera));
    observation.camera_xy_m = base_from_camera.translation().head<2>();
    const FuseResult result = map.fuse(observation, pose, stamp_s);
    fuse_ms.push_back(result.fuse_ms);
    last_stamp_s = stamp_s;
    if (result.cleared)
    {
      ++clears;
      std::fprintf(stderr, "floor_tool fuse: frame %zu (%s): %s\n", index, where.c_str(), result.clear_reason.c_str());
    }
    if (!snapshots.empty())
    {
      char name[48];  // room for any size_t
      std::snprintf(name, sizeof(name), "/frame_%04zu.yaml", index);
      map.snapshot(stamp_s, fused);
      if (!writeClassMap(snapshots + name, fused.classes, fused.geometry, "odom", &error))
        return false;
    }
    return true;
  };

  int without_pose = 0;
  std::string topic;
  if (from_bag)
  {
    bool written = true;
    const bool read = readBagFrames(
        source, query,
        [&](BagFrame& frame)
        {
          topic = frame.topic;
          if (!frame.has_pose)
          {
            if (without_pose++ == 0)
              std::fprintf(stderr, "floor_tool fuse: %s: skipped, no pose: %s\n", frame.input.path.c_str(),
                           frame.pose_error.c_str());
            return true;
          }
          written = fuseFrame(frame.input, frame.pose, frame.stamp_s, static_cast<std::size_t>(frame.index),
                              frame.input.path);
          return written;
        },
        &error);
    if (!read || !written)
    {
      std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
      return kExitFailed;
    }
    if (without_pose > 0)
      std::fprintf(stderr, "floor_tool fuse: %d frames of '%s' skipped: no %s -> %s in /tf at their stamps\n",
                   without_pose, topic.c_str(), query.odom_frame.c_str(), query.base_frame.c_str());
    if (fuse_ms.empty())
    {
      std::fprintf(stderr, "floor_tool fuse: %s: no frame of '%s' has a pose (%s -> %s in /tf)\n", source.c_str(),
                   topic.c_str(), query.odom_frame.c_str(), query.base_frame.c_str());
      return kExitFailed;
    }
  }
  else
  {
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      const SequenceRow& row = rows[i];
      ToolInput input;
      if (!loadToolInput(row.file, parsed, input, &error))
      {
        std::fprintf(stderr, "floor_tool fuse: %s:%d: %s\n", source.c_str(), row.line, error.c_str());
        return kExitFailed;
      }
      if (!fuseFrame(input, row.pose, row.stamp_s, i, "line " + std::to_string(row.line)))
      {
        std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
        return kExitFailed;
      }
    }
  }
  map.snapshot(last_stamp_s, fused);
  const std::string yaml_path = parsed.value("--map");
  if (!writeClassMap(yaml_path, fused.classes, fused.geometry, "odom", &error))
  {
    std::fprintf(stderr, "floor_tool fuse: %s\n", error.c_str());
    return kExitFailed;
  }
  std::sort(fuse_ms.begin(), fuse_ms.end());
  nlohmann::ordered_json summary;
  summary[from_bag ? "bag" : "sequence"] = source;
  if (from_bag)
  {
    summary["topic"] = topic;
    summary["skipped_no_pose"] = without_pose;
  }
  summary["map"] = yaml_path;
  summary["frames"] = fuse_ms.size();
  summary["clears"] = clears;
  summary["grid"] = { { "rows", fused.geometry.rows() },
                      { "cols", fused.geometry.cols() },
                      { "resolution_m", fused.geometry.resolution_m },
                      { "center_m", { fused.geometry.center_m.x(), fused.geometry.center_m.y() } } };
  summary["cells"] = classCountsJson(fused.class_counts);
  summary["fuse_ms_median"] = fuse_ms[fuse_ms.size() / 2];
  std::printf("%s\n", summary.dump(2).c_str());
  return 0;
}

const bool registered_fuse = registerCommand(
    { "fuse",
      "SEQUENCE.csv|X.bag --calibration CALIB.json --map OUT.yaml [--snapshots DIR] [--intrinsics ...] [--topic T] "
      "[--params F] [--set N=V]",
      "fuse a drive's frames (file,stamp,x,y,yaw, or a bag with /tf) into the floor map in odom: map_server map at "
      "the last pose",
      runFuse });

}  // namespace
}  // namespace tool
}  // namespace floor_features
