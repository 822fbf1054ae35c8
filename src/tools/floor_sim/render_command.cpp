// floor_sim render: one frame of a scene and its ground truth, as files.
#include "commands.h"

#include "floor_features/io/class_map.h"
#include "floor_features/io/frame_files.h"

#include <sys/stat.h>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace floor_features
{
namespace sim_tool
{
namespace
{
void check(bool ok, const std::string& error)
{
  if (!ok)
    throw std::runtime_error(error);
}

/// A grid matrix as map_server reads an image: row 0 = the +y edge, column 0 = the -x edge.
std::vector<std::uint8_t> mapImage(const ClassMatrix& m)
{
  std::vector<std::uint8_t> image;
  int width = 0, height = 0;
  classMapImage(m, false, width, height, image);
  return image;
}

void writePose(const std::string& path, const Scene& scene, const SimulatedFrame& frame)
{
  std::ofstream out(path);
  const CameraIntrinsics& k = frame.intrinsics;
  const Plane p = frame.floor_plane;
  const Plane w = scene.worldFloorPlane();
  out.precision(9);
  out << "# floor_sim: the exact camera of scene '" << scene.name << "'. Plane n.p + d = 0 in the optical frame.\n"
      << "intrinsics: {fx: " << k.fx << ", fy: " << k.fy << ", cx: " << k.cx << ", cy: " << k.cy
      << ", width: " << k.width << ", height: " << k.height << "}\n"
      << "floor_plane: [" << p.normal.x() << ", " << p.normal.y() << ", " << p.normal.z() << ", " << p.d << "]\n"
      << "world_floor_plane: [" << w.normal.x() << ", " << w.normal.y() << ", " << w.normal.z() << ", " << w.d << "]\n"
      << "height_m: " << scene.camera.height_m << "\npitch_deg: " << scene.camera.pitch_rad * 180.0 / M_PI
      << "\nroll_deg: " << scene.camera.roll_rad * 180.0 / M_PI << "\n";
  // The scene's accelerometer for this frame (floor_tool calibrate/classify --gravity X,Y,Z).
  const Eigen::Vector3d& up = frame.imu_up_optical;
  out << "imu_up_optical: [" << up.x() << ", " << up.y() << ", " << up.z() << "]\n";
  for (const auto& [name, t] : { std::make_pair("base_from_camera", frame.base_from_camera),
                                 std::make_pair("world_from_camera", frame.world_from_camera) })
  {
    out << name << ": [";
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        out << t.matrix()(r, c) << (r == 3 && c == 3 ? "]\n" : ", ");
  }
  check(static_cast<bool>(out), "cannot write " + path);
}

int runRender(const std::vector<std::string>& args_in)
{
  std::vector<std::string> args = args_in;
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h"))
  {
    std::printf(
        "floor_sim render SCENE.yaml --out DIR [--ideal] [--seed N] [--frame N]\n"
        "                 [--resolution M] [--length-x M] [--length-y M] [--center-x M] [--center-y M]\n"
        "Writes into DIR, NAME = the scene's name:\n"
        "  NAME_depth.png          16-bit depth [mm], 0 = no return\n"
        "  NAME_cloud.pcd          organized cloud, optical frame [m]\n"
        "  NAME_pixel_truth.png    class id of the surface each pixel sees (8-bit), and _colour.png\n"
        "  NAME_truth.png/.yaml    visible cell truth in base_footprint as a map_server map, and _colour.png\n"
        "  NAME_truth_all.png      cell truth whether visible or not; NAME_visible.png (255 = seen)\n"
        "  NAME_calibration.json   the exact calibration (floor_tool classify --calibration)\n"
        "  NAME_camera.yaml        intrinsics, floor planes, the IMU's \"up\", base_from_camera, world_from_camera\n");
    return 0;
  }
  const SceneOptions options = takeSceneOptions(args);
  const std::string out_dir = takeOption(args, "--out");
  if (out_dir.empty())
    throw std::invalid_argument("missing --out DIR");
  const std::string frame_text = takeOption(args, "--frame");
  const std::uint64_t frame_index =
      frame_text.empty() ? 0 : static_cast<std::uint64_t>(tool_common::parseNumber(frame_text, "--frame"));
  GridGeometry grid;
  for (const auto& [flag, target] :
       { std::make_pair("--resolution", &grid.resolution_m), std::make_pair("--length-x", &grid.length_x_m),
         std::make_pair("--length-y", &grid.length_y_m), std::make_pair("--center-x", &grid.center_m.x()),
         std::make_pair("--center-y", &grid.center_m.y()) })
  {
    const std::string v = takeOption(args, flag);
    if (!v.empty())
      *target = tool_common::parseNumber(v, flag);
  }
  if (!args.empty())
    throw std::invalid_argument("unexpected argument '" + args[0] + "'");
  const std::string grid_error = grid.validate();
  if (!grid_error.empty())
    throw std::invalid_argument("grid: " + grid_error);

  const Scene scene = loadScene(options);
  ::mkdir(out_dir.c_str(), 0755);
  struct stat st;
  check(::stat(out_dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode), "cannot create directory " + out_dir);

  const auto t0 = std::chrono::steady_clock::now();
  SimulatedFrame frame;
  renderFrame(scene, frame, frame_index);
  const auto t1 = std::chrono::steady_clock::now();
  const GroundTruthGrid truth = groundTruthGrid(scene, grid, frame);
  const auto t2 = std::chrono::steady_clock::now();

  const std::string base = out_dir + "/" + scene.name;
  std::string error;
  check(writeDepthPng16(base + "_depth.png", frame.depth, &error), error);
  check(writePcdCloud(base + "_cloud.pcd", frame.cloud, &error), error);
  const int w = frame.intrinsics.width;
  const int h = frame.intrinsics.height;
  check(writePngGray8(base + "_pixel_truth.png", w, h, frame.pixel_class.data(), &error), error);
  check(writePngRgb8(base + "_pixel_truth_colour.png", w, h, classColours(frame.pixel_class).data(), &error), error);

  // The map image is rows() wide (x) and cols() high (y).
  const int mw = grid.rows();
  const int mh = grid.cols();
  // _truth.yaml + _truth.png + _truth_colour.png: what a perfect classifier would answer.
  check(writeClassMap(base + "_truth.yaml", truth.visible_classes, grid, "base_footprint", &error), error);
  check(writePngGray8(base + "_truth_all.png", mw, mh, mapImage(truth.classes).data(), &error), error);
  std::vector<std::uint8_t> visible = mapImage(truth.visible);
  for (std::uint8_t& v : visible)
    v = v ? 255 : 0;
  check(writePngGray8(base + "_visible.png", mw, mh, visible.data(), &error), error);
  writePose(base + "_camera.yaml", scene, frame);

  std::ofstream json(base + "_calibration.json");
  json << exactCalibrationJson(scene);
  check(static_cast<bool>(json), "cannot write " + base + "_calibration.json");

  std::array<int, kNumFloorClasses> counts {};
  for (int c = 0; c < truth.visible_classes.cols(); ++c)
    for (int r = 0; r < truth.visible_classes.rows(); ++r)
      ++counts[truth.visible_classes(r, c)];
  const double ms_render = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double ms_truth = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::printf("%s: %dx%d, %.1f %% returns, render %.1f ms, truth %.1f ms\n", scene.name.c_str(), w, h,
              100.0 * frame.validCount() / frame.loss.size(), ms_render, ms_truth);
  std::printf("visible cells:");
  for (int i = 0; i < kNumFloorClasses; ++i)
    std::printf(" %s %d", floorClassName(static_cast<FloorClass>(i)), counts[i]);
  std::printf("\nwrote %s_*\n", base.c_str());
  return 0;
}

const bool registered = registerCommand(
    { "render", "SCENE.yaml --out DIR [--ideal] [--seed N] [--frame N] [grid options]",
      "render one frame: 16-bit depth .png, .pcd, pixel and grid truth PNGs, exact calibration", &runRender });

}  // namespace
}  // namespace sim_tool
}  // namespace floor_features
